// SPDX-License-Identifier: GPL-3.0-or-later
// Restricted build for a simple polygon (OrderK::for_polygon).
//
// What is evaluated. The polygon solvers (Equation (1) and the DPs of Section 4, all through
// build_chord_graph) start at the root edge (p_0, p_{n-1}) of the polygon's boundary and read, for
// each chord they reach, the empty order-<=k triangles on its inner side; of such a triangle (p_s,
// p_q, p_t) they look up the sides that are not boundary edges (diagonals, the chords they read
// next), and use the triangle only when both are stored. They never look up a boundary edge but the
// root. The restricted build evaluates the closure of that rule: the seeds are the root edge and
// the Delaunay edges of the points that are diagonals (any diagonals would do; these make the
// closure grow from everywhere at once, so that the sweeps below rarely meet a pair for a point
// already swept); evaluating a pair (a, b) gives its empty order-<=K triangles (a, b, x) on its
// inner side (the side away from the root edge, PolygonRestriction::inner_side: the only side a
// solver reads), exactly as the full build (the same Evaluator: same third points, orders and
// sweep order; the other side is searched only as far as their counts need, see search_pencil),
// and each with x strictly between a and b along the cycle (PolygonRestriction::inner_third;
// the others are outside the polygon)
// makes (a, x) and (b, x) candidate pairs, kept when the segment is the root edge or a diagonal
// (the caller's exact test). A pair is stored when it has such a triangle. So every chord a solver
// reads from this root is in the closure (by induction from the root: each is a side of a triangle
// found on the chord before), stored with the full build's third points of its inner side, and
// every diagonal it looks up on the way is stored iff the full build's structure has a triangle on
// its inner side (else the solver cannot use it); the solvers' chord graph is the same as on the
// full build, and so are their answers. A solver given the polygon with another root edge (the
// cycle rotated) rebuilds the structure for it (build_chord_graph). Pairs outside the polygon,
// boundary edges other than the root (a quarter of the polygon pairs at k = 3, read by no solver)
// and diagonals met only from the far side of a chord are never evaluated. The pencils are
// evaluated by the graph search (search_pencil) alone: a polygon point has about two pairs, too few
// to pay for gathering its neighbourhood (evaluate_local; bench/RESULTS.md, session 6, has the
// measurement). The closure is the least set closed under the rule, so it does not depend on
// the order in which pairs are taken: each pair of it is evaluated exactly once (by the one task
// owning its smaller point in that round, which skips the partners evaluated before), and the
// results are merged sorted by (a, b), so the structure is identical for every processing order and
// thread count.
//
// Worklist. Unlike the full build (where a point's pairs are all met from its Delaunay edges by
// the time it is processed, see run_chunk), a pair may be discovered for a point already
// processed, so the build runs in rounds. Round 1 cuts the Hilbert order into one chunk per
// thread; each chunk sweeps its points in order (a pair for a later point of the chunk joins
// that point's list), then sweeps its backlog (pairs for points of the chunk already swept,
// grouped by point) again and again until nothing of the chunk is left. Pairs for points of
// other chunks are late: the next round groups them by their smaller point, cuts the points
// with pairs into at most one group per thread (each group owning a range of points, so a
// pair for any point of its range stays in the group), and so on until no pair is left. A
// round's overhead is a sort of its late pairs and the walk of its points' earlier results
// (their evaluated partners, skipped): proportional to its work, not to n. With one thread,
// round 1 is the only round. A point's results may then come in several batches (one per
// sweep that evaluated something new for it); the merge sorts them by partner.
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/partitioner.h>

#include <numeric>

#include "blocks.hpp"
#include "evaluator.hpp"
#include "impl.hpp"

namespace hodt::detail {

namespace {

struct RRes {  // one stored pair of a batch
  int b;
  Order useful;
  std::uint32_t nl, nr;  // numbers of third points left and right
};
struct REntry {  // one batch: the results of one run of the Evaluator for point a
  int a;
  std::int64_t prev;                 // the previous batch of a (global id), -1: none
  std::size_t res_begin, res_end;    // into RoundOut::res
  std::size_t part_begin, part_end;  // into RoundOut::partners: every partner evaluated
  std::size_t third_begin;           // into RoundOut::third: the first result's
};
struct RoundOut {  // what one chunk of one round produced
  std::vector<REntry> entries;
  std::vector<RRes> res;
  // Third points in blocks: the merge reads those of a round-1 chunk's first sweep (in point
  // order: [0, main_end)) front to back, returning each block to the system once read, so
  // that the merge never holds two copies of them; the others it reads in place.
  Blocks<ThirdPoint> third;
  std::size_t main_end = 0;
  std::vector<int> partners;
  std::vector<std::array<int, 2>> late;  // pairs (u, v), u outside the chunk's range
};
constexpr int kOutShift = 32;
constexpr std::int64_t kEntryMask = (std::int64_t{1} << kOutShift) - 1;

}  // namespace

void OrderKImpl::build_restricted(int K, unsigned threads) {
  PolygonRestriction& R = *poly;
  // The cycle's neighbours in internal indices, turned counter-clockwise: the cycle is
  // counter-clockwise iff it turns left at its lexicographically smallest vertex (an extreme
  // vertex of a simple polygon: never collinear with its two neighbours).
  R.ring.assign(static_cast<std::size_t>(n), {-1, -1});
  R.cycle_pos.assign(static_cast<std::size_t>(n), -1);
  for (std::size_t i = 0; i < polygon_boundary.size(); ++i)
    R.cycle_pos[to_internal[polygon_boundary[i]]] = static_cast<int>(i);
  int low = -1;
  for (int v = 0; v < n; ++v) {
    const int iv = to_input[v];
    if (R.cycle_nb[2 * static_cast<std::size_t>(iv)] < 0) continue;
    R.ring[v] = {to_internal[R.cycle_nb[2 * static_cast<std::size_t>(iv)]],
                 to_internal[R.cycle_nb[2 * static_cast<std::size_t>(iv) + 1]]};
    if (low < 0 || P[v].x < P[low].x || (P[v].x == P[low].x && P[v].y < P[low].y)) low = v;
  }
  HODT_ASSERT(low >= 0);
  const int turn = orient(R.ring[low][0], low, R.ring[low][1]);
  if (turn == 0) throw InputError("OrderK::for_polygon: the boundary is not a simple polygon");
  R.cycle_ccw = turn > 0;
  if (turn < 0)
    for (auto& r : R.ring) std::swap(r[0], r[1]);
  {
    const int r0 = to_internal[polygon_boundary.front()], r1 = to_internal[polygon_boundary.back()];
    R.root = {std::min(r0, r1), std::max(r0, r1)};
  }
  R.convex.assign(static_cast<std::size_t>(n), 0);
  for (int v = 0; v < n; ++v)
    if (R.ring[v][0] >= 0) R.convex[v] = orient(R.ring[v][0], v, R.ring[v][1]) >= 0;
  std::vector<std::int64_t> head(static_cast<std::size_t>(n), -1);  // last batch of each point
  std::vector<std::unique_ptr<RoundOut>> outs;
  std::vector<std::unique_ptr<Evaluator>> pool(std::max(1u, threads));  // one per chunk slot
  const auto entry_of = [&](std::int64_t id) -> std::pair<const RoundOut*, const REntry*> {
    const RoundOut* o = outs[static_cast<std::size_t>(id >> kOutShift)].get();
    return {o, &o->entries[static_cast<std::size_t>(id & kEntryMask)]};
  };

  // One chunk of a round: the points `pts` (sorted, distinct; dense: every point of [lo, hi))
  // with their candidate partners `cand`, to closure within [lo, hi).
  const auto process = [&](Evaluator& ev, std::size_t out_index, int lo, int hi,
                           std::vector<int> pts, CandLists cand, bool dense) {
    RoundOut& out = *outs[out_index];
    std::vector<std::array<int, 2>> backlog;
    for (;;) {
      std::size_t i = 0;
      // (maybe_inside: what offer would reject anyway is not carried; a pair for a listed
      // point is left to offer, which tests each partner once.)
      const auto pend = [&](int u, int v) {
        if (u < lo || u >= hi) {
          if (R.maybe_inside(u, v)) out.late.push_back({u, v});
          return;
        }
        if (u > pts[i]) {  // later in this sweep, when listed
          std::size_t j;
          if (dense) {
            j = static_cast<std::size_t>(u - lo);
          } else {
            const auto it =
                std::lower_bound(pts.begin() + static_cast<std::ptrdiff_t>(i) + 1, pts.end(), u);
            if (it == pts.end() || *it != u) {
              backlog.push_back({u, v});
              return;
            }
            j = static_cast<std::size_t>(it - pts.begin());
          }
          cand.append(j, v);
          return;
        }
        // Most of these were evaluated already (each side of a triangle is reported by the
        // other two): left out here rather than sorted with the backlog.
        for (std::int64_t id = head[u]; id >= 0;) {
          const auto [o, en] = entry_of(id);
          const int* ps = o->partners.data();
          if (std::find(ps + en->part_begin, ps + en->part_end, v) != ps + en->part_end) return;
          id = en->prev;
        }
        if (R.maybe_inside(u, v)) backlog.push_back({u, v});
      };
      for (; i < pts.size(); ++i) {
        const int u = pts[i];
        if (cand.empty(i)) continue;
        ev.begin(u);
        for (std::int64_t id = head[u]; id >= 0;) {
          const auto [o, en] = entry_of(id);
          for (std::size_t p = en->part_begin; p < en->part_end; ++p)
            ev.skip_partner(o->partners[p]);
          id = en->prev;
        }
        cand.take(i, [&ev](int v) { ev.offer(v); });
        if (!ev.has_partners()) continue;
        ev.run(pend, false);
        REntry en{u, head[u], out.res.size(), 0, out.partners.size(), 0, out.third.size()};
        for (const auto& r : ev.results) {
          out.res.push_back({r.b, r.useful, static_cast<std::uint32_t>(r.left_end - r.left_begin),
                             static_cast<std::uint32_t>(r.right_end - r.left_end)});
          for (std::size_t t = r.left_begin; t < r.right_end; ++t)
            out.third.push_back(ev.pair_third[t]);
        }
        en.res_end = out.res.size();
        out.partners.insert(out.partners.end(), ev.partners().begin(), ev.partners().end());
        en.part_end = out.partners.size();
        head[u] = (static_cast<std::int64_t>(out_index) << kOutShift) |
                  static_cast<std::int64_t>(out.entries.size());
        out.entries.push_back(en);
      }
      if (dense) out.main_end = out.third.size();  // the first sweep of a round-1 chunk
      if (backlog.empty()) break;
      // The backlog, grouped by point, is the next sweep.
      std::sort(backlog.begin(), backlog.end());
      backlog.erase(std::unique(backlog.begin(), backlog.end()), backlog.end());
      pts.clear();
      for (const auto& [u, v] : backlog)
        if (pts.empty() || pts.back() != u) pts.push_back(u);
      cand = CandLists(pts.size());
      for (std::size_t j = 0, q = 0; q < backlog.size(); ++q) {
        if (backlog[q][0] != pts[j]) ++j;
        cand.append(j, backlog[q][1]);
      }
      backlog.clear();
      dense = false;
    }
  };

  tbb::task_arena arena(arena_threads(threads));
  const auto evaluator = [&](std::size_t slot) -> Evaluator& {
    if (!pool[slot]) pool[slot] = std::make_unique<Evaluator>(*this, K);
    return *pool[slot];
  };
  // Runs groups [0, G) of a round, group g on pool slot g.
  std::size_t round_base = 0;  // the outputs of the last round: [round_base, outs.size())
  const auto run_round = [&](std::size_t G, const auto& group) {
    const std::size_t base = outs.size();
    round_base = base;
    for (std::size_t g = 0; g < G; ++g) outs.push_back(std::make_unique<RoundOut>());
    if (G == 1) {
      group(std::size_t{0}, base);
      return;
    }
    arena.execute([&] {
      tbb::parallel_for(
          tbb::blocked_range<std::size_t>(0, G, 1),
          [&](const tbb::blocked_range<std::size_t>& range) {
            for (std::size_t g = range.begin(); g != range.end(); ++g) group(g, base + g);
          },
          tbb::simple_partitioner());
    });
  };

  // Round 1: Hilbert chunks, seeded with the root edge and the Delaunay edges (a, b), a < b
  // internally, that are not boundary edges (offer keeps the diagonals among them).
  const std::size_t G1 = std::min<std::size_t>(std::max(1u, threads), static_cast<std::size_t>(n));
  std::vector<int> lo(G1 + 1);  // chunk g of round 1: points [lo[g], lo[g + 1]), output g
  {
    const std::size_t G = G1;
    for (std::size_t g = 0; g <= G; ++g)
      lo[g] = static_cast<int>(static_cast<long long>(n) * static_cast<long long>(g) /
                               static_cast<long long>(G));
    run_round(G, [&](std::size_t g, std::size_t out_index) {
      const int a0 = lo[g], a1 = lo[g + 1];
      std::vector<int> pts(static_cast<std::size_t>(a1 - a0));
      std::iota(pts.begin(), pts.end(), a0);
      CandLists cand(pts.size());
      for (int a = a0; a < a1; ++a) {
        if (a == R.root[0]) cand.append(static_cast<std::size_t>(a - a0), R.root[1]);
        for (int q = adj_begin[a]; q < adj_begin[a + 1]; ++q)
          if (adj[q] > a && !R.boundary_pair(a, adj[q]))
            cand.append(static_cast<std::size_t>(a - a0), adj[q]);
      }
      process(evaluator(g), out_index, a0, a1, std::move(pts), std::move(cand), true);
    });
  }
  stats.rounds = 1;

  // Later rounds: the late pairs, grouped by point, cut into at most one group per thread.
  for (;;) {
    std::vector<std::array<int, 2>> late;
    for (std::size_t o = round_base; o < outs.size(); ++o) {
      auto& l = outs[o]->late;
      late.insert(late.end(), l.begin(), l.end());
      std::vector<std::array<int, 2>>().swap(l);
    }
    if (late.empty()) break;
    ++stats.rounds;
    std::sort(late.begin(), late.end());
    late.erase(std::unique(late.begin(), late.end()), late.end());
    std::vector<int> pts;
    std::vector<std::size_t> pair_begin;  // pairs of pts[i]: [pair_begin[i], pair_begin[i + 1])
    for (std::size_t j = 0; j < late.size(); ++j)
      if (pts.empty() || pts.back() != late[j][0]) {
        pts.push_back(late[j][0]);
        pair_begin.push_back(j);
      }
    pair_begin.push_back(late.size());
    // Small rounds on one thread (the result is the same either way).
    const std::size_t G =
        late.size() < 64 ? 1 : std::min<std::size_t>(std::max(1u, threads), pts.size());
    std::vector<std::size_t> first(G + 1);
    for (std::size_t g = 0; g <= G; ++g) first[g] = pts.size() * g / G;
    run_round(G, [&](std::size_t g, std::size_t out_index) {
      const int lo = g == 0 ? 0 : pts[first[g]];
      const int hi = g + 1 == G ? n : pts[first[g + 1]];
      std::vector<int> gp(pts.begin() + static_cast<std::ptrdiff_t>(first[g]),
                          pts.begin() + static_cast<std::ptrdiff_t>(first[g + 1]));
      CandLists cand(gp.size());
      for (std::size_t i = 0; i < gp.size(); ++i)
        for (std::size_t j = pair_begin[first[g] + i]; j < pair_begin[first[g] + i + 1]; ++j)
          cand.append(i, late[j][1]);
      process(evaluator(g), out_index, lo, hi, std::move(gp), std::move(cand), false);
    });
  }
  pool.clear();
  for (auto& o : outs) std::vector<int>().swap(o->partners);

  // Merge: every point's batches, its pairs sorted by partner, into the global arrays.
  std::vector<std::size_t> third_base(static_cast<std::size_t>(n) + 1, 0);
  for (int a = 0; a < n; ++a) {
    std::size_t ne = 0, nt = 0;
    for (std::int64_t id = head[a]; id >= 0;) {
      const auto [o, en] = entry_of(id);
      ne += en->res_end - en->res_begin;
      for (std::size_t r = en->res_begin; r < en->res_end; ++r) nt += o->res[r].nl + o->res[r].nr;
      id = en->prev;
    }
    edge_begin[a + 1] = edge_begin[a] + ne;
    third_base[a + 1] = third_base[a] + nt;
  }
  const std::size_t ne = edge_begin[n];
  from.resize(ne);
  to.resize(ne);
  useful.resize(ne);
  tri_begin.resize(2 * ne + 1);
  tri_begin[0] = 0;
  third.resize(third_base[n]);
  struct Src {
    int b;
    const RRes* r;
    const RoundOut* o;
    std::size_t t;  // first third point in o->third
    std::size_t h;  // destination in `third`
  };
  // Round-1 chunk g, with the outputs' third points as described at RoundOut.
  const auto fill = [&](std::size_t g) {
    RoundOut& main = *outs[g];
    std::vector<Src> src;
    for (int a = lo[g]; a < lo[g + 1]; ++a) {
      if (head[a] < 0) continue;  // no pair
      // Most points have one batch: its pairs are in partner order, its third points in one
      // piece (of the first sweep: the next unread part of main.third).
      if (const auto [o, en] = entry_of(head[a]); en->prev < 0) {
        std::size_t e = edge_begin[a], h = third_base[a];
        for (std::size_t r = en->res_begin; r < en->res_end; ++r, ++e) {
          const RRes& x = o->res[r];
          from[e] = a;
          to[e] = x.b;
          useful[e] = x.useful;
          tri_begin[2 * e + 1] = h + x.nl;
          h += x.nl + x.nr;
          tri_begin[2 * e + 2] = h;
        }
        HODT_ASSERT(e == edge_begin[a + 1] && h == third_base[a + 1]);
        const std::size_t m = h - third_base[a];
        if (o == &main && en->third_begin < main.main_end) {
          main.third.take(third.data() + third_base[a], m);
        } else {
          for (std::size_t i = 0; i < m; ++i)
            third[third_base[a] + i] = o->third[en->third_begin + i];
        }
        continue;
      }
      src.clear();
      for (std::int64_t id = head[a]; id >= 0;) {
        const auto [o, en] = entry_of(id);
        std::size_t t = en->third_begin;
        for (std::size_t r = en->res_begin; r < en->res_end; ++r) {
          src.push_back({o->res[r].b, &o->res[r], o, t, 0});
          t += o->res[r].nl + o->res[r].nr;
        }
        id = en->prev;
      }
      std::sort(src.begin(), src.end(), [](const Src& p, const Src& q) { return p.b < q.b; });
      std::size_t e = edge_begin[a], h = third_base[a];
      for (std::size_t j = 0; j < src.size(); ++j, ++e) {
        HODT_ASSERT(j == 0 || src[j - 1].b < src[j].b);  // each pair evaluated once
        const RRes& r = *src[j].r;
        from[e] = a;
        to[e] = r.b;
        useful[e] = r.useful;
        tri_begin[2 * e + 1] = h + r.nl;
        src[j].h = h;
        h += r.nl + r.nr;
        tri_begin[2 * e + 2] = h;
      }
      HODT_ASSERT(e == edge_begin[a + 1] && h == third_base[a + 1]);
      // a's batch of the first sweep (at most one, its pairs in partner order) is the next
      // unread part of main.third.
      for (const Src& x : src) {
        const std::size_t m = x.r->nl + x.r->nr;
        if (x.o == &main && x.t < main.main_end) {
          main.third.take(third.data() + x.h, m);
        } else {
          for (std::size_t i = 0; i < m; ++i) third[x.h + i] = x.o->third[x.t + i];
        }
      }
    }
  };
  if (G1 == 1) {
    fill(0);
  } else {
    arena.execute([&] {
      tbb::parallel_for(
          tbb::blocked_range<std::size_t>(0, G1, 1),
          [&](const tbb::blocked_range<std::size_t>& range) {
            for (std::size_t g = range.begin(); g != range.end(); ++g) fill(g);
          },
          tbb::simple_partitioner());
    });
  }
}

}  // namespace hodt::detail
