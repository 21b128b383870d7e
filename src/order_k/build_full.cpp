// SPDX-License-Identifier: GPL-3.0-or-later
// The full build of the order-k structure (OrderK's constructor): the Hilbert order, the
// Delaunay triangulation and its arrays, the pencils of every point (sequential or in chunks
// with a repair pass, see impl.hpp), the Delaunay edge flags and the crossing walks of the
// fixed edges. The hot path (evaluator.hpp and the pencil headers) is compiled here.
#include <tbb/blocked_range.h>
#include <tbb/info.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_invoke.h>
#include <tbb/partitioner.h>

#include <atomic>
#include <bit>
#include <chrono>
#include <cmath>
#include <map>
#include <numeric>

#include "blocks.hpp"
#include "evaluator.hpp"
#include "hilbert_sort.hpp"
#include "impl.hpp"

namespace hodt::detail {

namespace {

// Runs the sequential per-point loop over the chunk [lo, hi): the partners of a are its
// Delaunay neighbours > a, the pairs (a, v) reported by earlier points of the chunk, and those
// its own pencils find. A pair (u, v) whose u lies beyond the chunk goes to `cross` (the repair
// pass of a parallel build evaluates it). `store(a)` takes the evaluator's results of a.
template <class Store>
void run_chunk(const OrderKImpl& I, Evaluator& ev, int lo, int hi, bool keep_dropped,
               std::vector<std::array<int, 2>>& cross, Store&& store) {
  // Partners of a (points b > a with order(a, b) <= K) met before a is processed: every
  // evaluated pencil reports the circles through it holding at most K points, and each such
  // circle through u, v makes v a partner of u. Seen from a, the circles through a holding at
  // most K points are connected by moves along pencils (a, c) (in the plane inverted at a they
  // are the lines of the <= K levels, and a level is a connected chain), so evaluating the
  // pencils of a's partners, starting from its Delaunay neighbours, meets all of them.
  std::vector<std::vector<int>> pending(static_cast<std::size_t>(hi - lo));
  auto add_pending = [&](int u, int v) {  // v becomes a partner of u (a < u < v)
    HODT_EVENT(kEventPending, 1);
    if (u >= hi) {
      cross.push_back({u, v});
      return;
    }
    auto& p = pending[u - lo];
    if (std::find(p.begin(), p.end(), v) == p.end()) p.push_back(v);
  };
  for (int a = lo; a < hi; ++a) {
    {
      HODT_PHASE(kPhaseClosure);
      ev.begin(a);
      for (int q = I.adj_begin[a]; q < I.adj_begin[a + 1]; ++q)
        if (I.adj[q] > a) ev.add_partner(I.adj[q]);
      for (int b : pending[a - lo]) ev.add_partner(b);
      std::vector<int>().swap(pending[a - lo]);
    }
    ev.run(add_pending, keep_dropped);
    HODT_PHASE(kPhaseStore);
    store(a);
  }
}

// Appends a's results to the global arrays (the points come in increasing order).
void store_point(OrderKImpl& I, int a, const Evaluator& ev) {
  for (const auto& r : ev.results) {
    I.from.push_back(a);
    I.to.push_back(r.b);
    I.useful.push_back(r.useful);
    I.third.insert(I.third.end(), ev.pair_third.begin() + static_cast<std::ptrdiff_t>(r.left_begin),
                   ev.pair_third.begin() + static_cast<std::ptrdiff_t>(r.right_end));
    I.tri_begin.push_back(I.third.size() - (r.right_end - r.left_end));
    I.tri_begin.push_back(I.third.size());
  }
  I.edge_begin[a + 1] = I.from.size();
}

}  // namespace

void OrderKImpl::build_delaunay(DT& dt, std::vector<DT::Vertex_handle>& vh,
                                std::vector<DT::Face_handle>& faces, tbb::task_arena& arena) {
  vh.assign(n, {});
  {
    HODT_PHASE(kPhaseInsertion);
    DT::Face_handle hint;
    for (int i = 0; i < n; ++i) {
      vh[i] = dt.insert(CP[i], hint);
      vh[i]->info() = i;
      hint = vh[i]->face();
    }
  }
  HODT_PHASE(kPhaseDelaunayArrays);
  HODT_ASSERT(static_cast<int>(dt.number_of_vertices()) == n);
  // The arrays below are read from the finished triangulation in parallel (circulations only
  // read it). The adjacency: each block of vertices into its own buffer, then into place.
  constexpr int kBlock = 1 << 14;
  const int blocks = (n + kBlock - 1) / kBlock;
  adj_begin.assign(n + 1, 0);
  std::vector<std::vector<int>> block_adj(static_cast<std::size_t>(blocks));
  arena.execute([&] {
    tbb::parallel_for(0, blocks, [&](int b) {
      std::vector<int>& out = block_adj[b];
      out.reserve(6 * kBlock);
      for (int i = b * kBlock; i < std::min(n, (b + 1) * kBlock); ++i) {
        auto c = dt.incident_vertices(vh[i]), done = c;
        const std::size_t before = out.size();
        do {
          if (!dt.is_infinite(c)) out.push_back(c->info());
        } while (++c != done);
        adj_begin[i + 1] = static_cast<int>(out.size() - before);
      }
    });
  });
  std::partial_sum(adj_begin.begin(), adj_begin.end(), adj_begin.begin());
  adj.resize(static_cast<std::size_t>(adj_begin[n]));
  arena.execute([&] {
    tbb::parallel_for(0, blocks, [&](int b) {
      std::copy(block_adj[b].begin(), block_adj[b].end(), adj.begin() + adj_begin[b * kBlock]);
      std::vector<int>().swap(block_adj[b]);
    });
  });
  // The same triangulation for users, in input indices (hodt::delaunay's layout); the faces in
  // the triangulation's order, which only a sequential iteration gives.
  DelaunayTriangulation& D = delaunay_out;
  faces.clear();
  faces.reserve(dt.number_of_faces());
  for (auto f = dt.finite_faces_begin(); f != dt.finite_faces_end(); ++f) {
    f->info() = static_cast<int>(faces.size());
    faces.push_back(f);
  }
  D.triangles.resize(faces.size());
  D.adjacency_begin.assign(n + 1, 0);
  for (int i = 0; i < n; ++i) {
    const int v = to_internal[i];
    D.adjacency_begin[i + 1] = D.adjacency_begin[i] + (adj_begin[v + 1] - adj_begin[v]);
  }
  D.adjacency.resize(adj.size());
  arena.execute([&] {
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, faces.size(), 1 << 14),
                      [&](const tbb::blocked_range<std::size_t>& r) {
                        for (std::size_t t = r.begin(); t != r.end(); ++t) {
                          const DT::Face_handle f = faces[t];
                          D.triangles[t] = {to_input[f->vertex(0)->info()],
                                            to_input[f->vertex(1)->info()],
                                            to_input[f->vertex(2)->info()]};
                        }
                      });
    tbb::parallel_for(tbb::blocked_range<int>(0, n, 1 << 14),
                      [&](const tbb::blocked_range<int>& r) {
                        for (int i = r.begin(); i != r.end(); ++i) {
                          const int v = to_internal[i];
                          std::transform(adj.begin() + adj_begin[v], adj.begin() + adj_begin[v + 1],
                                         D.adjacency.begin() + D.adjacency_begin[i],
                                         [&](int w) { return to_input[w]; });
                        }
                      });
  });
  D.hull.clear();
  auto c = dt.incident_vertices(dt.infinite_vertex()), done = c;
  do {
    D.hull.push_back(to_input[c->info()]);
  } while (++c != done);
  // incident_vertices of the infinite vertex turns clockwise as seen from the hull's inside.
  std::reverse(D.hull.begin(), D.hull.end());
}

// The Delaunay edges: is_dt, and the half-edge arrays dt_twin and dt_edge, each triangle's
// sides in parallel (an edge is looked up from its first half-edge, which sets both).
void OrderKImpl::mark_delaunay_edges(const DT& dt, const std::vector<DT::Face_handle>& faces,
                                     tbb::task_arena& arena) {
  HODT_PHASE(kPhaseDelaunayMarks);
  is_dt.assign(from.size(), 0);
  const std::size_t H = 3 * faces.size();
  dt_twin.resize(H);
  dt_edge.resize(H);
  HODT_ASSERT(from.size() <= UINT32_MAX);
  arena.execute([&] {
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, faces.size(), 1 << 12),
                      [&](const tbb::blocked_range<std::size_t>& r) {
                        for (std::size_t t = r.begin(); t != r.end(); ++t)
                          for (int i = 0; i < 3; ++i) {
                            // The side triangles[t][i] -> [i + 1] is opposite vertex i + 2.
                            const DT::Face_handle f = faces[t], g = f->neighbor((i + 2) % 3);
                            dt_twin[3 * t + i] =
                                dt.is_infinite(g) ? -1 : 3 * g->info() + (g->index(f) + 1) % 3;
                          }
                      });
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, faces.size(), 1 << 12),
                      [&](const tbb::blocked_range<std::size_t>& r) {
                        for (std::size_t t = r.begin(); t != r.end(); ++t)
                          for (int i = 0; i < 3; ++i) {
                            const std::size_t h = 3 * t + i;
                            const int g = dt_twin[h];
                            if (g >= 0 && static_cast<std::size_t>(g) < h) continue;
                            const auto e = find_internal(faces[t]->vertex(i)->info(),
                                                         faces[t]->vertex((i + 1) % 3)->info());
                            HODT_ASSERT(e.has_value());
                            HODT_ASSERT(useful[*e] == 0);
                            is_dt[*e] = 1;
                            dt_edge[h] = static_cast<std::uint32_t>(*e);
                            if (g >= 0) dt_edge[g] = static_cast<std::uint32_t>(*e);
                          }
                      });
  });
}

// The walks run in parallel: each only lowers entries of `cross` to its useful order, an atomic
// minimum, so the result does not depend on their order.
void OrderKImpl::mark_crossings(const DT& dt, const std::vector<DT::Vertex_handle>& vh,
                                tbb::task_arena& arena) {
  HODT_PHASE(kPhaseCrossings);
  cross.resize(from.size());
  arena.execute([&] {
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, from.size(), 1 << 14),
                      [&](const tbb::blocked_range<std::size_t>& r) {
                        // A non-Delaunay edge is crossed by a Delaunay edge.
                        for (std::size_t e = r.begin(); e != r.end(); ++e)
                          cross[e] = is_dt[e] ? kNone : 0;
                      });
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, from.size(), 1 << 12),
                      [&](const tbb::blocked_range<std::size_t>& r) {
                        for (std::size_t e = r.begin(); e != r.end(); ++e)
                          if (!is_dt[e] && useful[e] != kNone) walk_crossings(dt, vh, e);
                      });
  });
}

// Walks the Delaunay triangulation along the useful non-Delaunay edge e and lowers the `cross`
// of every Delaunay edge it crosses to e's useful order (dt_edge names them: after
// mark_delaunay_edges).
void OrderKImpl::walk_crossings(const DT& dt, const std::vector<DT::Vertex_handle>& vh,
                                std::size_t e) {
  const int a = from[e], b = to[e];
  const Order uo = useful[e];
  // The face around a whose angle at a contains the direction to b.
  auto fc = dt.incident_faces(vh[a]), done = fc;
  DT::Face_handle f;
  int u = -1, w = -1;
  do {
    if (!dt.is_infinite(fc)) {
      const int i = fc->index(vh[a]);
      const int fu = fc->vertex(DT::ccw(i))->info(), fw = fc->vertex(DT::cw(i))->info();
      if (orient(a, fu, b) > 0 && orient(a, fw, b) < 0) {
        f = fc;
        u = fu;
        w = fw;
        break;
      }
    }
  } while (++fc != done);
  HODT_ASSERT(u >= 0);
  // Walk: the segment a->b crosses edge (u, w), u right of a->b, w left: the side of f
  // opposite its vertex j, f's half-edge (j + 1) % 3 (whose edge dt_edge has), g beyond it.
  int j = f->index(vh[a]);
  DT::Face_handle g = f->neighbor(j);
  for (int guard = 0;; ++guard) {
    HODT_ASSERT(guard <= n);
    const std::uint32_t ce = dt_edge[3 * static_cast<std::size_t>(f->info()) + (j + 1) % 3];
    HODT_ASSERT(find_internal(u, w) == ce);
    std::atomic_ref<Order> c(cross[ce]);
    Order cur = c.load(std::memory_order_relaxed);
    while (uo < cur && !c.compare_exchange_weak(cur, uo, std::memory_order_relaxed)) {
    }
    const int z = g->vertex(g->index(f))->info();
    if (z == b) break;
    const int oz = orient(a, b, z);
    HODT_ASSERT(oz != 0);
    if (oz > 0) {  // crosses (u, z) next
      j = g->index(vh[w]);
      w = z;
    } else {  // crosses (z, w) next
      j = g->index(vh[u]);
      u = z;
    }
    f = g;
    g = f->neighbor(j);
  }
}

void OrderKImpl::set_integer_coordinates() {
  exact_int = false;
  IP.clear();
  // q: the least exponent of a coordinate's lowest set bit (every coordinate is then an integer
  // multiple of 2^q); frexp gives the exact 53-bit significand, also of a subnormal.
  int q = std::numeric_limits<int>::max();
  double m = 0;
  for (const Point2& p : P)
    for (const double v : {p.x, p.y}) {
      if (!std::isfinite(v)) return;
      m = std::max(m, std::fabs(v));
      if (v == 0) continue;
      int ex = 0;
      const double f = std::frexp(std::fabs(v), &ex);  // v = f 2^ex, f in [0.5, 1)
      const auto sig = static_cast<std::uint64_t>(std::ldexp(f, 53));
      q = std::min(q, ex - 53 + std::countr_zero(sig));
    }
  if (q == std::numeric_limits<int>::max()) return;
  // every quotient below 2^24 in magnitude (ldexp is exact: the quotients are integers)
  if (!(std::ldexp(m, -q) < 0x1p24)) return;
  IP.resize(P.size());
  for (std::size_t i = 0; i < P.size(); ++i)
    IP[i] = {static_cast<std::int32_t>(std::ldexp(P[i].x, -q)),
             static_cast<std::int32_t>(std::ldexp(P[i].y, -q))};
  exact_int = true;
}

void OrderKImpl::build(const std::vector<Point2>& points, int K, unsigned threads,
                       bool restricted_build) {
  HODT_PHASE(kPhaseOther);
  const auto t0 = std::chrono::steady_clock::now();
  n = static_cast<int>(points.size());
  HODT_ASSERT(n >= 3);
  max_k = std::clamp(K, 0, std::max(0, n - 3));
  K = max_k;
  input_points = points;

  const unsigned T =
      threads == 0 ? static_cast<unsigned>(std::max(1, tbb::info::default_concurrency())) : threads;
  tbb::task_arena arena(arena_threads(T));

  // Renumber along a Hilbert curve for locality.
  to_input.resize(n);
  {
    HODT_PHASE(kPhaseHilbert);
    std::vector<HilbertItem> items(n);
    for (int i = 0; i < n; ++i) items[i] = {points[i].x, points[i].y, i};
    arena.execute([&] { hilbert_sort(items); });
    to_internal.resize(n);
    P.resize(n);
    CP.resize(n);
    const double s = unit_scale(points);
    for (int i = 0; i < n; ++i) {
      to_input[i] = items[i].i;
      to_internal[items[i].i] = i;
      P[i] = {items[i].x * s, items[i].y * s};
      CP[i] = CPoint(P[i].x, P[i].y);
    }
    set_integer_coordinates();
  }

  DT dt;
  std::vector<DT::Vertex_handle> vh;
  std::vector<DT::Face_handle> faces;
  build_delaunay(dt, vh, faces, arena);
  const auto t1 = std::chrono::steady_clock::now();
  stats.delaunay_seconds = std::chrono::duration<double>(t1 - t0).count();

  edge_begin.assign(n + 1, 0);
  tri_begin.assign(1, 0);
  if (restricted_build) {
    // No crossings to walk: the CGAL triangulation is not needed any more (the evaluations
    // use the adjacency arrays).
    dt.clear();
    std::vector<DT::Vertex_handle>().swap(vh);
    std::vector<DT::Face_handle>().swap(faces);
    if (poly->on_delaunay) poly->on_delaunay(delaunay_out);
    HODT_PHASE(kPhaseRestricted);
    build_restricted(K, T);
  } else {
    // Typical sizes on random points (bench/RESULTS.md), so that the arrays grow in place
    // instead of being copied; beyond K = 16 let them grow.
    const std::size_t k = static_cast<std::size_t>(std::min(K, 16));
    const std::size_t ne = static_cast<std::size_t>(n) * (3 + 2 * k);
    from.reserve(ne);
    to.reserve(ne);
    useful.reserve(ne);
    tri_begin.reserve(2 * ne + 1);
    third.reserve(static_cast<std::size_t>(n) * (6 + 11 * k));

    const int chunks = static_cast<int>(std::min<unsigned>(T, static_cast<unsigned>(n)));
    if (chunks <= 1) {
      Evaluator ev(*this, K);
      std::vector<std::array<int, 2>> cross;  // stays empty: the chunk is every point
      run_chunk(*this, ev, 0, n, false, cross, [&](int a) { store_point(*this, a, ev); });
    } else {
      build_parallel(K, T, chunks);
    }

    mark_delaunay_edges(dt, faces, arena);
    mark_crossings(dt, vh, arena);
  }

  const auto t2 = std::chrono::steady_clock::now();
  stats.points = static_cast<std::size_t>(n);
  stats.candidate_edges = from.size();
  // What only the build reads goes (the queries read none of it): 69 MB at 10^6 points.
  HODT_PHASE(kPhaseFree);
  std::vector<std::uint8_t>().swap(is_dt);
  std::vector<int>().swap(adj_begin);
  std::vector<int>().swap(adj);
  std::vector<CPoint>().swap(CP);
  std::vector<Point2>().swap(P);
  std::vector<std::array<std::int32_t, 2>>().swap(IP);
  // Memory in use (reserved but untouched capacity is not resident, so sizes, not capacities).
  stats.bytes = input_points.size() * sizeof(Point2) + P.size() * sizeof(Point2) +
                CP.size() * sizeof(CPoint) + (to_input.size() + to_internal.size()) * sizeof(int) +
                (adj_begin.size() + adj.size()) * sizeof(int) +
                edge_begin.size() * sizeof(std::size_t) + (from.size() + to.size()) * sizeof(int) +
                (useful.size() + cross.size()) * sizeof(Order) + is_dt.size() +
                tri_begin.size() * sizeof(std::size_t) + third.size() * sizeof(ThirdPoint) +
                delaunay_out.triangles.size() * sizeof(std::array<int, 3>) +
                (delaunay_out.adjacency_begin.size() + delaunay_out.adjacency.size() +
                 delaunay_out.hull.size()) *
                    sizeof(int) +
                dt_twin.size() * sizeof(int) + dt_edge.size() * sizeof(std::uint32_t);
  stats.build_seconds = std::chrono::duration<double>(t2 - t0).count();
  // CGAL's triangulation last (as its destructor would, but within the phase).
  dt.clear();
}

// The pair evaluations on `threads` threads (see the header comment, "Parallel build"):
// contiguous chunks of the Hilbert order run the sequential loop independently, then a
// sequential repair pass evaluates the pairs that crossed chunks, then the results are merged
// into the global arrays in point order.
void OrderKImpl::build_parallel(int K, unsigned threads, int chunks) {
  std::vector<int> chunk_lo(static_cast<std::size_t>(chunks) + 1);
  for (int c = 0; c <= chunks; ++c)
    chunk_lo[c] = static_cast<int>(static_cast<long long>(n) * c / chunks);
  std::vector<ChunkOut> outs(static_cast<std::size_t>(chunks));
  std::vector<std::vector<std::array<int, 2>>> cross(static_cast<std::size_t>(chunks));
  // The extra chunks of more threads than the process may use run one after another.
  tbb::task_arena arena(arena_threads(threads));
  arena.execute([&] {
    tbb::parallel_for(
        tbb::blocked_range<int>(0, chunks, 1),
        [&](const tbb::blocked_range<int>& range) {
          for (int c = range.begin(); c != range.end(); ++c) {
            Evaluator ev(*this, K);
            const int lo = chunk_lo[c], hi = chunk_lo[c + 1];
            if (c == 0) {
              // The first chunk's points get no pair from elsewhere: final, stored in place.
              run_chunk(*this, ev, lo, hi, false, cross[c],
                        [&](int a) { store_point(*this, a, ev); });
              continue;
            }
            ChunkOut& out = outs[c];
            out.lo = lo;
            out.hi = hi;
            out.edge_end.resize(static_cast<std::size_t>(hi - lo));
            out.dropped_end.resize(static_cast<std::size_t>(hi - lo));
            run_chunk(*this, ev, lo, hi, true, cross[c], [&](int a) {
              for (const auto& r : ev.results) {
                out.to.push_back(r.b);
                out.useful.push_back(r.useful);
                out.sides.push_back({static_cast<std::uint32_t>(r.left_end - r.left_begin),
                                     static_cast<std::uint32_t>(r.right_end - r.left_end)});
                for (std::size_t t = r.left_begin; t < r.right_end; ++t)
                  out.third.push_back(ev.pair_third[t]);
              }
              out.edge_end[a - lo] = out.to.size();
              out.dropped.insert(out.dropped.end(), ev.dropped.begin(), ev.dropped.end());
              out.dropped_end[a - lo] = out.dropped.size();
            });
          }
        },
        tbb::simple_partitioner());
  });

  // Repair, in increasing point order: the pairs (a, v) reported from earlier chunks that a's
  // worker did not evaluate, with the partners and pairs their pencils lead to. A repaired
  // pencil of a reports pairs of later points only, all of them evaluated by their workers
  // already, so they are repaired in turn; the partner set of every point ends as the
  // sequential build's (the same closure of the same seeds).
  std::map<int, std::vector<int>> todo;
  for (const auto& cr : cross)
    for (const auto& [u, v] : cr) todo[u].push_back(v);
  std::vector<std::vector<std::array<int, 2>>>().swap(cross);
  struct Repaired {
    int a;
    std::vector<PairResult> results;
    std::vector<ThirdPoint> third;
  };
  std::vector<Repaired> repaired;  // increasing a
  if (!todo.empty()) {
    HODT_PHASE(kPhaseRepair);
    Evaluator ev(*this, K);
    while (!todo.empty()) {
      const auto it = todo.begin();
      const int a = it->first;
      const std::vector<int> wanted = std::move(it->second);
      todo.erase(it);
      const auto up = std::upper_bound(chunk_lo.begin(), chunk_lo.end(), a);
      const int c = static_cast<int>(up - chunk_lo.begin()) - 1;  // a's chunk
      HODT_ASSERT(c >= 1);
      const ChunkOut& out = outs[c];
      const std::size_t i = static_cast<std::size_t>(a - out.lo);
      ev.begin(a);
      for (std::size_t e = i ? out.edge_end[i - 1] : 0; e < out.edge_end[i]; ++e)
        ev.skip_partner(out.to[e]);
      for (std::size_t e = i ? out.dropped_end[i - 1] : 0; e < out.dropped_end[i]; ++e)
        ev.skip_partner(out.dropped[e]);
      for (int v : wanted) ev.add_partner(v);
      if (!ev.has_partners()) continue;
      ev.run([&](int u, int v) { todo[u].push_back(v); }, false);
      if (!ev.results.empty()) repaired.push_back({a, ev.results, ev.pair_third});
    }
  }

  // Merge: the points of the chunks after the first, in pieces of consecutive points, each
  // piece in parallel into its own range of the global arrays: its points' worker edges and
  // repaired edges by increasing b. A first parallel pass counts each piece's third points.
  HODT_PHASE(kPhaseMerge);
  for (int c = 1; c < chunks; ++c) {
    std::vector<std::size_t>().swap(outs[c].dropped_end);
    std::vector<int>().swap(outs[c].dropped);
  }
  struct Piece {
    int c, lo, hi;
    std::size_t we, we_end;                 // worker edges (ChunkOut::to)
    std::size_t rp, rp_end;                 // repaired points
    std::size_t worker_thirds = 0, wt = 0;  // worker third points: count, first (ChunkOut::third)
    std::size_t edges = 0, thirds = 0, e = 0, h = 0;  // sizes, then first global positions
  };
  constexpr int kPiece = 1 << 12;
  std::vector<Piece> pieces;
  for (int c = 1; c < chunks; ++c) {
    const ChunkOut& out = outs[c];
    for (int lo = out.lo; lo < out.hi; lo += kPiece) {
      const int hi = std::min(out.hi, lo + kPiece);
      const auto first_repaired = [&](int a) {
        return static_cast<std::size_t>(
            std::lower_bound(repaired.begin(), repaired.end(), a,
                             [](const Repaired& r, int v) { return r.a < v; }) -
            repaired.begin());
      };
      pieces.push_back({c, lo, hi, lo > out.lo ? out.edge_end[lo - out.lo - 1] : 0,
                        out.edge_end[hi - out.lo - 1], first_repaired(lo), first_repaired(hi)});
    }
  }
  arena.execute([&] {
    tbb::parallel_for(std::size_t{0}, pieces.size(), [&](std::size_t i) {
      Piece& p = pieces[i];
      const ChunkOut& out = outs[p.c];
      p.edges = p.we_end - p.we;
      for (std::size_t we = p.we; we < p.we_end; ++we) {
        const auto sd = out.sides[we];
        p.worker_thirds += sd[0] + sd[1];
      }
      p.thirds = p.worker_thirds;
      for (std::size_t r = p.rp; r < p.rp_end; ++r) {
        p.edges += repaired[r].results.size();
        p.thirds += repaired[r].third.size();
      }
    });
  });
  std::size_t ne = from.size(), nt = third.size(), wt = 0;
  for (std::size_t i = 0; i < pieces.size(); ++i) {
    Piece& p = pieces[i];
    if (i == 0 || pieces[i - 1].c != p.c) wt = 0;
    p.wt = wt;
    wt += p.worker_thirds;
    p.e = ne;
    p.h = nt;
    ne += p.edges;
    nt += p.thirds;
  }
  from.resize(ne);
  to.resize(ne);
  useful.resize(ne);
  tri_begin.resize(2 * ne + 1);
  third.resize(nt);
  for (int c = 1; c < chunks; ++c) {
    outs[c].to.start_reads();
    outs[c].useful.start_reads();
    outs[c].sides.start_reads();
    outs[c].third.start_reads();
  }
  arena.execute([&] {
    tbb::parallel_for(std::size_t{0}, pieces.size(), [&](std::size_t i) {
      const Piece& p = pieces[i];
      ChunkOut& out = outs[p.c];
      std::size_t e = p.e, h = p.h, we = p.we, wt = p.wt, next = p.rp;
      for (int a = p.lo; a < p.hi; ++a) {
        const std::size_t end = out.edge_end[a - out.lo];
        const Repaired* rp = next < p.rp_end && repaired[next].a == a ? &repaired[next++] : nullptr;
        const std::size_t nr = rp ? rp->results.size() : 0;
        for (std::size_t j = 0; we < end || j < nr; ++e) {
          from[e] = a;
          if (j == nr || (we < end && out.to[we] < rp->results[j].b)) {
            to[e] = out.to[we];
            useful[e] = out.useful[we];
            const auto sd = out.sides[we];
            out.third.copy(wt, third.data() + h, sd[0] + sd[1]);
            wt += sd[0] + sd[1];
            tri_begin[2 * e + 1] = h + sd[0];
            h += sd[0] + sd[1];
            ++we;
          } else {
            const PairResult& r = rp->results[j++];
            to[e] = r.b;
            useful[e] = r.useful;
            std::copy(rp->third.begin() + static_cast<std::ptrdiff_t>(r.left_begin),
                      rp->third.begin() + static_cast<std::ptrdiff_t>(r.right_end),
                      third.begin() + static_cast<std::ptrdiff_t>(h));
            tri_begin[2 * e + 1] = h + (r.left_end - r.left_begin);
            h += r.right_end - r.left_begin;
          }
          tri_begin[2 * e + 2] = h;
        }
        edge_begin[a + 1] = e;
      }
      HODT_ASSERT(e == p.e + p.edges && h == p.h + p.thirds && we == p.we_end &&
                  wt == p.wt + p.worker_thirds);
      out.to.done(p.we, p.we_end - p.we);
      out.useful.done(p.we, p.we_end - p.we);
      out.sides.done(p.we, p.we_end - p.we);
      out.third.done(p.wt, p.worker_thirds);
    });
  });
  for (int c = 1; c < chunks; ++c) outs[c].release();
}

}  // namespace hodt::detail
