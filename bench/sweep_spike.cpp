// SPDX-License-Identifier: GPL-3.0-or-later
// Feasibility spike (not part of the library): all pencils of one point a as ONE rotational
// sweep in the plane inverted at a.
//
//   hodt_bench_sweep check N K [SEED [H0]]   sweep triangles == OrderK(points, K).triangles(K)?
//   hodt_bench_sweep checkgrid N K           the same on a sqrt(N) x sqrt(N) integer grid (ties
//                                            are not handled: counts the deferrals only)
//   hodt_bench_sweep bench N K [SEED [H0 [ORDERK]]]   timings (CPU, one thread): the sweep; an
//       instrumented pass (rdtsc shares of its parts, deferral counts); for N <= 2e5 the sweep
//       with the entry-scan results replayed and a gather-only pass; the OrderK build unless
//       ORDERK = 0.
//   H0 > 0: gather H0 Delaunay hops, one more (and redo) while a point of the last hop enters
//   the list; H0 <= 0: closure mode (hops <= -H0 expanded; every list entrant gets its
//   neighbours, sweep redone until none is missing). Default H0 = 4 (K <= 3), 5 (K > 3).
//
// Inversion at a: w' = (w - a) / |w - a|^2. The circle through a, b, c is the line b'c'; w is
// strictly inside it iff w' is strictly beyond that line (away from the origin). With
// f_w(u) = <u, w'> for a unit direction u, f_w(u) = |w'| cos(angle(u) - angle(w - a)): a
// sinusoid. Two points b, c have exactly one direction u with f_b(u) = f_c(u) > 0 (u is the
// direction from a to the centre of circle(a, b, c)); there the points strictly above are the
// points strictly inside the circle. So the order-<=K triangles at a are the swaps of the top
// K + 1 positive points by f while u turns once: a kinetic sorted list of at most K + 1 entries
// whose events are
//   - swap of list[i], list[i+1]: triangle (a, list[i], list[i+1]) of order i;
//   - an outside point overtakes the last entry (list full): triangle of order K;
//   - the last entry's f drops to 0 (exit), an outside point's f rises above 0 (entry, list
//     not full).
// Time is a pseudo-angle of u in [0, 4) (monotone in the angle), the sweep starts at u = (1, 0).
// Emptiness: the points strictly inside the circle are the entries above the event; none may
// be in the closed triangle.
// Locality: the points within h Delaunay hops of a; if a point of hop h ever enters the list the
// sweep is redone with h + 1 (the points of a closed disk through a induce a connected Delaunay
// subgraph containing a, so otherwise the sweep equals the sweep over all points).
//
// Doubles only. Every decision whose double evaluation is within a (generous) forward error
// bound of the other outcome is COUNTED ("deferred" to exact arithmetic); orientations of the
// emptiness test and of collinear-looking pairs are decided exactly by hodt::orientation.
#include <x86intrin.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <limits>
#include <vector>

#include "bench_util.hpp"
#include "hodt/delaunay.hpp"
#include "hodt/generate.hpp"
#include "hodt/order_k.hpp"
#include "hodt/predicates.hpp"

namespace {

using hodt::Point2;
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kEps = 1.1102230246251565e-16;  // 2^-53

inline double pseudo_angle(double x, double y) {  // in [0, 4), monotone in atan2(y, x)
  const double p = y / (std::fabs(x) + std::fabs(y));
  if (x < 0) return 2.0 - p;
  if (y < 0) return 4.0 + p;
  return p;
}

struct Tri {
  int a, b, c, order;
};

struct Stats {
  std::uint64_t points = 0, sweeps = 0, grows = 0, fallbacks = 0;
  std::uint64_t local_pts = 0;  // summed over final sweeps
  std::uint64_t ev_swap = 0, ev_over = 0, ev_exit = 0, ev_entry = 0;
  std::uint64_t scans = 0, scanned = 0, pruned = 0;
  std::uint64_t tris = 0, nonempty = 0;
  // deferrals (double decisions within the error bound)
  std::uint64_t d_next_dep = 0;    // next event: winner vs runner-up sharing a point
  std::uint64_t d_next_indep = 0;  // ... on disjoint pairs (order irrelevant to the output)
  std::uint64_t d_past = 0;        // is a new candidate event before or after the current one
  std::uint64_t d_collinear = 0;   // orientation of (a, p, q) uncertain (decided exactly)
  std::uint64_t d_start = 0;       // initial order at u = (1, 0) / sign of f uncertain
  std::uint64_t d_orient = 0;      // emptiness orientations decided exactly
  // cycles (instrumented run)
  std::uint64_t c_gather = 0, c_init = 0, c_events = 0, c_scan = 0, c_total = 0;
};

class Sweeper {
 public:
  Sweeper(const std::vector<Point2>& P, const hodt::DelaunayTriangulation& dt, int K, int h0,
          bool instrument, bool count)
      : P_(P),
        adjb_(dt.adjacency_begin.data()),
        adj_(dt.adjacency.data()),
        K_(K),
        h0_(h0),
        instr_(instrument),
        count_(count),
        stamp_(P.size(), 0) {}

  Stats st;
  // record: keep every entry-scan result; replay: take them instead of scanning (the events
  // without the entry detection); init_only: gather, order and initial list only.
  enum class Mode { normal, record, replay, init_only } mode = Mode::normal;
  struct Rec {
    double T, ux, uy;
    int w;
  };
  std::vector<Rec> rec;
  std::size_t rec_pos = 0;

  // All order-<=K empty triangles at a (appended to out as (a, b, c) ccw, input-local
  // indices); with only_min, only those whose smallest vertex is a.
  void run(int a, std::vector<Tri>& out, bool only_min) {
    ++st.points;
    std::uint64_t t0 = instr_ ? __rdtsc() : 0;
    start(a);
    int h = 0;
    const int hops = h0_ > 0 ? h0_ : 1 - h0_;  // closure mode: hops <= -h0 expanded
    while (h < hops) {
      grow();
      ++h;
    }
    if (h0_ <= 0)
      for (int j = 0; j < layer_end_[h - 1]; ++j) expanded_[j] = 1;
    if (instr_) st.c_gather += __rdtsc() - t0;
    const std::size_t mark = out.size();
    for (;;) {
      ++st.sweeps;
      if (sweep(a, h, out, only_min) || mode == Mode::init_only) break;
      out.resize(mark);
      if (h >= 14 || id_.size() > 4000) {  // would fall back to the graph search
        ++st.fallbacks;
        break;
      }
      std::uint64_t t1 = instr_ ? __rdtsc() : 0;
      if (h0_ > 0) {
        grow();
        ++h;
      } else {
        // closure: every point that entered the list gets its Delaunay neighbours
        for (int j : pending_) {
          expanded_[j] = 1;
          const int w = id_[j];
          for (int q = adjb_[w]; q < adjb_[w + 1]; ++q)
            if (stamp_[adj_[q]] != tag_) add(adj_[q]);
        }
        pending_.clear();
      }
      ++st.grows;
      if (instr_) st.c_gather += __rdtsc() - t1;
    }
    st.local_pts += id_.size();
    if (instr_) st.c_total += __rdtsc() - t0;
  }

 private:
  const std::vector<Point2>& P_;
  const int* adjb_;
  const int* adj_;
  const int K_, h0_;
  const bool instr_, count_;  // cycle counters; start-state deferral counting
  std::vector<int> stamp_;
  int tag_ = 0;
  std::vector<int> id_;
  std::vector<int> layer_end_;
  std::vector<double> IX_, IY_, S_;  // inverted coordinates, |IX| + |IY|
  std::vector<char> inlist_, expanded_;
  std::vector<double> R2_;
  std::vector<int> pending_;
  std::vector<std::pair<double, int>> ord_;  // local points by decreasing |w'|^2
  int L_[64];
  double pairT_[64], pairE_[64], pairUx_[64], pairUy_[64];

  void add(int w) {
    stamp_[w] = tag_;
    id_.push_back(w);
    const Point2& p = P_[w];
    const Point2& pa = P_[id_[0]];
    const double dx = p.x - pa.x, dy = p.y - pa.y;
    const double inv = 1.0 / (dx * dx + dy * dy);
    IX_.push_back(dx * inv);
    IY_.push_back(dy * inv);
    S_.push_back((std::fabs(dx) + std::fabs(dy)) * inv);
    R2_.push_back(inv);
    inlist_.push_back(0);
    expanded_.push_back(0);
  }
  void start(int a) {
    ++tag_;
    id_.clear();
    IX_.clear();
    IY_.clear();
    S_.clear();
    inlist_.clear();
    expanded_.clear();
    R2_.clear();
    pending_.clear();
    layer_end_.assign(1, 1);
    stamp_[a] = tag_;
    id_.push_back(a);
    IX_.push_back(0);
    IY_.push_back(0);
    S_.push_back(0);
    R2_.push_back(0);
    inlist_.push_back(0);
    expanded_.push_back(1);
  }
  void grow() {
    const int h = static_cast<int>(layer_end_.size()) - 1;
    const int lo = h == 0 ? 0 : layer_end_[h - 1], hi = layer_end_[h];
    for (int j = lo; j < hi; ++j) {
      const int w = id_[j];
      for (int q = adjb_[w]; q < adjb_[w + 1]; ++q)
        if (stamp_[adj_[q]] != tag_) add(adj_[q]);
    }
    layer_end_.push_back(static_cast<int>(id_.size()));
  }

  // Positive crossing of local points p, q (f_p = f_q > 0): its time, or kInf when the pair
  // never crosses at a positive value (a, p, q collinear). Error bound in *err.
  double pair_time(int p, int q, double* err, double* ux = nullptr, double* uy = nullptr) {
    const double px = IX_[p], py = IY_[p], qx = IX_[q], qy = IY_[q];
    const double t1 = px * qy, t2 = py * qx;
    double c = t1 - t2;  // sign = orientation(a, p, q)
    const double ce = 32 * kEps * (std::fabs(t1) + std::fabs(t2));
    if (!(std::fabs(c) > ce)) [[unlikely]] {
      ++st.d_collinear;
      const auto o = hodt::orientation(P_[id_[0]], P_[id_[p]], P_[id_[q]]);
      if (o == hodt::Sign::Zero) return kInf;
      c = o == hodt::Sign::Positive ? 1.0 : -1.0;
    }
    const double dx = px - qx, dy = py - qy;
    const double vx = c > 0 ? -dy : dy, vy = c > 0 ? dx : -dx;
    const double inv = 1.0 / (std::fabs(dx) + std::fabs(dy));
    const double pa = vy * inv;
    const double T = vx < 0 ? 2.0 - pa : (vy < 0 ? 4.0 + pa : pa);
    if (ux) {
      *ux = vx;
      *uy = vy;
    }
    *err = 16 * kEps * (S_[p] + S_[q]) * inv + 16 * kEps;
    return T;
  }
  static double exit_time(double x, double y) { return pseudo_angle(-y, x); }
  static double entry_time(double x, double y) { return pseudo_angle(y, -x); }

  // Exact-when-uncertain orientation sign of (u, v, w), original coordinates.
  int orient(int u, int v, int w) {
    const Point2 &pu = P_[u], &pv = P_[v], &pw = P_[w];
    const double t1 = (pv.x - pu.x) * (pw.y - pu.y), t2 = (pv.y - pu.y) * (pw.x - pu.x);
    const double d = t1 - t2;
    const double e = 3.4e-16 * (std::fabs(t1) + std::fabs(t2));
    if (d > e) return 1;
    if (d < -e) return -1;
    ++st.d_orient;
    return static_cast<int>(hodt::orientation(pu, pv, pw));
  }

  // Triangle event (a, p, q) with the m entries above it strictly inside the circle.
  void report(int a, int p, int q, int m, std::vector<Tri>& out, bool only_min) {
    // ccw order: orientation(a, p, q) = sign cross(p', q')
    int b = id_[p], c = id_[q];
    if (orient(a, b, c) < 0)
      std::swap(b, c);   // (collinear never reaches here: no positive crossing)
    int pb = p, pc = q;  // local indices of b, c
    if (b != id_[p]) std::swap(pb, pc);
    auto side = [&](int u, int w) {  // orientation(a, u, w) from the inverted coordinates
      const double t1 = IX_[u] * IY_[w], t2 = IY_[u] * IX_[w];
      const double d = t1 - t2, e = 32 * kEps * (std::fabs(t1) + std::fabs(t2));
      if (d > e) return 1;
      if (d < -e) return -1;
      return orient(a, id_[u], id_[w]);
    };
    for (int i = 0; i < m; ++i) {
      const int lw = L_[i], w = id_[lw];
      if (side(pb, lw) >= 0 && side(lw, pc) >= 0 && orient(b, c, w) >= 0) {
        ++st.nonempty;
        return;
      }
    }
    ++st.tris;
    if (!only_min || (a < b && a < c)) out.push_back({a, b, c, m});
  }

  // The sweep over the gathered points (h hops). False when a point of hop h enters the list.
  bool sweep(int a, int h, std::vector<Tri>& out, bool only_min) {
    std::uint64_t t0 = instr_ ? __rdtsc() : 0;
    const int M = static_cast<int>(id_.size());
    const int outer = h0_ > 0 ? layer_end_[h - 1] : std::numeric_limits<int>::max();
    bool closed = true;
    // closure mode: an entrant whose neighbours are not all local is recorded (sweep redone)
    auto entrant = [&](int j) {
      if (h0_ <= 0 && !expanded_[j]) {
        expanded_[j] = 2;
        pending_.push_back(j);
        closed = false;
      }
    };
    const int cap = K_ + 1;
    bool ok = true;
    ord_.resize(M - 1);
    for (int j = 1; j < M; ++j) ord_[j - 1] = {R2_[j], j};
    std::sort(ord_.begin(), ord_.end(),
              [](const auto& x, const auto& y) { return x.first > y.first; });
    // Initial list at u = (1, 0): top K + 1 by IX among IX > 0.
    int sz = 0;
    for (int j = 1; j < M; ++j) {
      const double v = IX_[j];
      if (!(v > 0)) continue;
      if (sz == cap && !(v > IX_[L_[sz - 1]])) continue;
      int i = sz < cap ? sz++ : sz - 1;
      while (i > 0 && IX_[L_[i - 1]] < v) {
        L_[i] = L_[i - 1];
        --i;
      }
      L_[i] = j;
    }
    // deferrals of the start: adjacent values (and the (K+1)-th vs the best outside) or signs
    // within the error bound
    for (int i = 0; i < sz; ++i) inlist_[L_[i]] = 1;
    if (count_) {
      double nxt = 0;  // best outside value
      for (int j = 1; j < M; ++j) {
        if (!inlist_[j] && IX_[j] > nxt) nxt = IX_[j];
        if (std::fabs(IX_[j]) <= 8 * kEps * S_[j]) ++st.d_start;
      }
      for (int i = 0; i + 1 < sz; ++i)
        if (IX_[L_[i]] - IX_[L_[i + 1]] <= 8 * kEps * (S_[L_[i]] + S_[L_[i + 1]])) ++st.d_start;
      if (sz == cap && nxt > 0 && IX_[L_[sz - 1]] - nxt <= 16 * kEps * S_[L_[sz - 1]]) ++st.d_start;
    }
    for (int i = 0; i < sz; ++i) {
      if (L_[i] >= outer) ok = false;
      entrant(L_[i]);
    }
    if (instr_) {
      const std::uint64_t t1 = __rdtsc();
      st.c_init += t1 - t0;
      t0 = t1;
    }
    std::uint64_t scan_cycles = 0;
    double T = 0, Terr = 0, curUx = 1, curUy = 0;  // time, its direction (unnormalised)
    double exitT = kInf, exitE = 0, entT = kInf, entE = 0, ent2T = kInf, ent2E = 0;
    int entW = -1;
    double entUx = 0, entUy = 0;
    auto set_pair = [&](int i) {
      double e = 0;
      double t = pair_time(L_[i], L_[i + 1], &e, &pairUx_[i], &pairUy_[i]);
      if (count_ && t < kInf && std::fabs(t - T) <= e + Terr) ++st.d_past;
      if (!(t > T)) t = kInf;
      pairT_[i] = t;
      pairE_[i] = e;
    };
    auto set_exit = [&]() {
      if (sz == 0) {
        exitT = kInf;
        return;
      }
      const int l = L_[sz - 1];
      exitT = exit_time(IX_[l], IY_[l]);
      exitE = 8 * kEps;
      if (std::fabs(exitT - T) <= exitE + Terr) ++st.d_past;
      if (!(exitT > T)) exitT = kInf;
    };
    // Earliest entry from outside: overtaking the last entry (list full) or f rising above 0.
    auto scan = [&]() {
      if (mode == Mode::replay) {  // the recorded result of this scan (no scan cost)
        const Rec& r = rec[rec_pos++];
        entT = r.T;
        entW = r.w;
        entUx = r.ux;
        entUy = r.uy;
        ent2T = kInf;
        entE = ent2E = 0;
        return;
      }
      std::uint64_t s0 = instr_ ? __rdtsc() : 0;
      ++st.scans;
      entT = ent2T = kInf;
      entW = -1;
      int w2 = -1;
      if (sz == cap) {
        const int l = L_[sz - 1];
        const double lx = IX_[l], ly = IY_[l];
        // Pruning: w can overtake l in (T, t] only if |w'|^2 >= min(f_l(T), f_l(t))^2 (f_l is
        // unimodal on its positive arc, which holds (T, t] when l does not exit before t).
        const double fu = curUx * lx + curUy * ly;
        const double fT2 = fu > 0 ? fu * fu / (curUx * curUx + curUy * curUy) : 0.0;
        double B2 = 0;
        int k = 0;
        // Division-free: the candidate directions v are compared by their angle ccw from the
        // current direction u: half h = 0 for (0, pi), 1 for [pi, 2 pi); within a half, v1
        // before v2 iff cross(v1, v2) > 0. The winner's pseudo-angle says whether it falls
        // before the end of the sweep.
        const double ux = curUx, uy = curUy;
        // exit direction of l, and whether it comes before a candidate direction v
        const double ex = -ly, ey = lx;
        const double ceu = ux * ey - uy * ex;
        const int he = ceu > 0 ? 0 : 1;
        auto exitH = [&](double vx, double vy) {
          const double cu = ux * vy - uy * vx;
          const int h = cu > 0 ? 0 : 1;
          return he < h || (he == h && ex * vy - ey * vx > 0);
        };
        int hb = 2, h2 = 2;
        double bx = 0, by = 0, sx = 0, sy = 0;
        for (; k < M - 1; ++k) {
          const int j = ord_[k].second;
          if (ord_[k].first < B2) break;  // decreasing |w'|^2: the rest cannot overtake first
          if (inlist_[j]) continue;
          const double px = IX_[j], py = IY_[j];
          const double t1 = lx * py, t2 = ly * px;
          double c = t1 - t2;  // orientation(a, l, j)
          const double dx = lx - px, dy = ly - py;
          if (!(std::fabs(c) > 32 * kEps * (std::fabs(t1) + std::fabs(t2)))) [[unlikely]] {
            ++st.d_collinear;
            const auto o = hodt::orientation(P_[id_[0]], P_[id_[l]], P_[id_[j]]);
            if (o == hodt::Sign::Zero) continue;
            c = o == hodt::Sign::Positive ? std::fabs(c) + 1e-300 : -std::fabs(c) - 1e-300;
          }
          const bool pos = c > 0;
          const double vx = pos ? -dy : dy, vy = pos ? dx : -dx;
          const double cu = ux * vy - uy * vx;
          // h: 0 ahead within a half turn, 1 beyond, 2 = the current direction (no event)
          const int h = cu > 0 ? 0 : (cu < 0 || ux * vx + uy * vy < 0) ? 1 : 2;
          if (h > h2) continue;
          const bool first = h < hb || (h == hb && bx * vy - by * vx < 0);
          if (first) {
            sx = bx;
            sy = by;
            h2 = hb;
            w2 = entW;
            bx = vx;
            by = vy;
            hb = h;
            entW = j;
            const double fb2 = c * c / (dx * dx + dy * dy);
            B2 = std::min(fT2, fb2) * (1 - 1e-12);
            if (exitH(vx, vy)) B2 = 0;  // l exits before this candidate: no bound
          } else if (h < h2 || (h == h2 && sx * vy - sy * vx < 0)) {
            sx = vx;
            sy = vy;
            h2 = h;
            w2 = j;
          }
        }
        if (entW >= 0) {
          entT = pseudo_angle(bx, by);
          if (hb == 2 || !(entT > T)) entT = kInf;  // no event, or after the end of the sweep
        }
        if (w2 >= 0 && h2 < 2) {
          ent2T = pseudo_angle(sx, sy);
          if (!(ent2T > T)) ent2T = kInf;
        }
        st.scanned += k;
        st.pruned += M - 1 - k;
        auto err = [&](int j) {
          const double dx = lx - IX_[j], dy = ly - IY_[j];
          return 16 * kEps * (S_[l] + S_[j]) / (std::fabs(dx) + std::fabs(dy)) + 16 * kEps;
        };
        if (entW >= 0 && entT < kInf) {
          entUx = bx;
          entUy = by;
          entE = err(entW);
          if (entT - T <= entE + Terr) ++st.d_past;
        }
        if (w2 >= 0) {
          ent2E = err(w2);
          if (ent2T - entT <= entE + ent2E) ++st.d_next_dep;
        }
      } else {
        for (int j = 1; j < M; ++j) {
          if (inlist_[j]) continue;
          const double t = entry_time(IX_[j], IY_[j]);
          if (!(t > T)) continue;
          if (t < ent2T) {
            if (t < entT) {
              ent2T = entT;
              entT = t;
              entW = j;
            } else {
              ent2T = t;
            }
          }
        }
        st.scanned += M - 1 - sz;
        entE = ent2E = 8 * kEps;
        if (entW >= 0) {
          entUx = IY_[entW];
          entUy = -IX_[entW];
        }
        if (entW >= 0 && entT - T <= entE + Terr) ++st.d_past;
        if (ent2T - entT <= entE + ent2E) ++st.d_next_dep;
      }
      if (instr_) scan_cycles += __rdtsc() - s0;
      if (mode == Mode::record) rec.push_back({entT, entUx, entUy, entW});
    };
    if (mode == Mode::init_only) ok = false;
    if (ok) {
      for (int i = 0; i + 1 < sz; ++i) set_pair(i);
      set_exit();
      scan();
    }
    while (ok) {
      // next event: 0..sz-2 pair, -2 exit, -3 entry
      double best = kInf, bestE = 0, second = kInf, secondE = 0;
      int which = -1, whichS = -1;
      auto consider = [&](double t, double e, int w) {
        if (t < second) {
          if (t < best) {
            second = best;
            secondE = bestE;
            whichS = which;
            best = t;
            bestE = e;
            which = w;
          } else {
            second = t;
            secondE = e;
            whichS = w;
          }
        }
      };
      if (count_) {
        for (int i = 0; i + 1 < sz; ++i) consider(pairT_[i], pairE_[i], i);
        consider(exitT, exitE, -2);
        consider(entT, entE, -3);
      } else {  // the winner only
        best = exitT;
        which = -2;
        if (entT < best) {
          best = entT;
          which = -3;
        }
        for (int i = 0; i + 1 < sz; ++i) {
          const double t = pairT_[i];
          which = t < best ? i : which;
          best = t < best ? t : best;
        }
        bestE = which >= 0 ? pairE_[which] : which == -2 ? exitE : entE;
      }
      if (!(best < 4.0)) break;
      if (count_ && second < 4.0 && second - best <= bestE + secondE) {
        // dependent when the two events share a list entry
        auto lo_pos = [&](int w) { return w >= 0 ? w : sz - 1; };
        auto hi_pos = [&](int w) { return w >= 0 ? w + 1 : sz - 1; };
        const bool dep = !(hi_pos(which) < lo_pos(whichS) || hi_pos(whichS) < lo_pos(which));
        if (dep)
          ++st.d_next_dep;
        else
          ++st.d_next_indep;
      }
      T = best;
      Terr = bestE;
      if (which >= 0) {
        curUx = pairUx_[which];
        curUy = pairUy_[which];
      } else if (which == -2) {
        const int l = L_[sz - 1];
        curUx = -IY_[l];
        curUy = IX_[l];
      } else {
        curUx = entUx;
        curUy = entUy;
      }
      if (which >= 0) {
        const int i = which;
        ++st.ev_swap;
        report(a, L_[i], L_[i + 1], i, out, only_min);
        std::swap(L_[i], L_[i + 1]);
        pairT_[i] = kInf;
        if (i > 0) set_pair(i - 1);
        if (i + 2 < sz) set_pair(i + 1);
        if (i + 2 == sz) {
          set_exit();
          scan();
        }
      } else if (which == -2) {
        ++st.ev_exit;
        inlist_[L_[--sz]] = 0;
        set_exit();
        scan();
      } else {
        const int w = entW;
        if (w >= outer) {
          ok = false;
          break;
        }
        entrant(w);
        if (sz == cap) {
          ++st.ev_over;
          report(a, L_[sz - 1], w, sz - 1, out, only_min);
          inlist_[L_[sz - 1]] = 0;
          L_[sz - 1] = w;
        } else {
          ++st.ev_entry;
          L_[sz++] = w;
        }
        inlist_[w] = 1;
        if (sz >= 2) set_pair(sz - 2);
        set_exit();
        scan();
      }
    }
    for (int i = 0; i < sz; ++i) inlist_[L_[i]] = 0;
    if (instr_) {
      const std::uint64_t t1 = __rdtsc();
      st.c_scan += scan_cycles;
      st.c_events += (t1 - t0) - scan_cycles;
    }
    for (int j : pending_) expanded_[j] = 0;
    return ok && closed;
  }
};

// Morton order of the points (locality of the per-point work, as OrderK's Hilbert order).
std::vector<int> morton_order(const std::vector<Point2>& P) {
  double x0 = kInf, y0 = kInf, x1 = -kInf, y1 = -kInf;
  for (const auto& p : P) {
    x0 = std::min(x0, p.x);
    y0 = std::min(y0, p.y);
    x1 = std::max(x1, p.x);
    y1 = std::max(y1, p.y);
  }
  auto spread = [](std::uint64_t v) {
    v &= 0xffffffff;
    v = (v | (v << 16)) & 0x0000ffff0000ffffULL;
    v = (v | (v << 8)) & 0x00ff00ff00ff00ffULL;
    v = (v | (v << 4)) & 0x0f0f0f0f0f0f0f0fULL;
    v = (v | (v << 2)) & 0x3333333333333333ULL;
    v = (v | (v << 1)) & 0x5555555555555555ULL;
    return v;
  };
  std::vector<std::pair<std::uint64_t, int>> key(P.size());
  const double sx = 4294967295.0 / std::max(x1 - x0, 1e-300),
               sy = 4294967295.0 / std::max(y1 - y0, 1e-300);
  for (std::size_t i = 0; i < P.size(); ++i) {
    const auto ix = static_cast<std::uint64_t>((P[i].x - x0) * sx);
    const auto iy = static_cast<std::uint64_t>((P[i].y - y0) * sy);
    key[i] = {spread(ix) | (spread(iy) << 1), static_cast<int>(i)};
  }
  std::sort(key.begin(), key.end());
  std::vector<int> order(P.size());
  for (std::size_t i = 0; i < P.size(); ++i) order[i] = key[i].second;
  return order;
}

double cpu_now() {
  return double(std::clock()) / CLOCKS_PER_SEC;
}

void print_stats(const Stats& s, double sweep_s) {
  const double n = static_cast<double>(s.points);
  std::printf(
      "  per point: %.3f us sweep; sweeps %.4f, grows %.4f, fallbacks %llu, local pts %.1f\n",
      1e6 * sweep_s / n, s.sweeps / n, s.grows / n, static_cast<unsigned long long>(s.fallbacks),
      s.local_pts / n);
  std::printf(
      "  events/pt: swap %.2f, overtake %.2f, exit %.2f, entry %.2f; scans/pt %.2f, "
      "scanned pts/pt %.1f (pruned %.1f); triangles found/pt %.2f, non-empty rejected/pt %.2f\n",
      s.ev_swap / n, s.ev_over / n, s.ev_exit / n, s.ev_entry / n, s.scans / n, s.scanned / n,
      s.pruned / n, s.tris / n, s.nonempty / n);
  std::printf(
      "  deferrals (total): next-event dependent %llu, next-event independent %llu, "
      "past/future %llu, collinear (a,p,q) %llu, start %llu, emptiness orient %llu\n",
      (unsigned long long)s.d_next_dep, (unsigned long long)s.d_next_indep,
      (unsigned long long)s.d_past, (unsigned long long)s.d_collinear,
      (unsigned long long)s.d_start, (unsigned long long)s.d_orient);
  if (s.c_total) {
    const double t = static_cast<double>(s.c_total);
    std::printf(
        "  cycles/pt %.0f: gather+invert %.1f%%, init list %.1f%%, events %.1f%%, "
        "entry scans %.1f%%\n",
        t / n, 100 * s.c_gather / t, 100 * s.c_init / t, 100 * s.c_events / t, 100 * s.c_scan / t);
  }
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 4) {
    std::fprintf(stderr, "usage: %s check|bench N K [SEED [H0 [ORDERK]]]\n", argv[0]);
    return 2;
  }
  // checkgrid: the points of a side x side integer grid (scaled by 1/1024, exact), side =
  // floor(sqrt(N)), to count the deferrals of a degenerate input (ties are not handled)
  const bool grid = std::strcmp(argv[1], "checkgrid") == 0;
  const bool check = grid || std::strcmp(argv[1], "check") == 0;
  long n = std::atol(argv[2]);
  const int K = std::atoi(argv[3]);
  const std::uint64_t seed = argc > 4 ? std::strtoull(argv[4], nullptr, 10) : 1;
  const int h0 = argc > 5 ? std::atoi(argv[5]) : (K <= 3 ? 4 : 5);
  const bool run_orderk = argc > 6 ? std::atoi(argv[6]) != 0 : true;

  std::vector<Point2> input;
  if (grid) {
    const long side = static_cast<long>(std::sqrt(static_cast<double>(n)));
    for (long i = 0; i < side; ++i)
      for (long j = 0; j < side; ++j) input.push_back({i / 1024.0, j / 1024.0});
  } else {
    input = hodt::random_points(static_cast<std::size_t>(n), seed);
  }
  n = static_cast<long>(input.size());
  // CGAL Delaunay reference time (CPU), as hodt_bench_order_k measures it
  const double c0 = cpu_now();
  hodt::time_cgal_delaunay(input);
  const double t_cgal = cpu_now() - c0;

  const std::vector<int> order = morton_order(input);
  std::vector<Point2> P(input.size());
  for (std::size_t i = 0; i < P.size(); ++i) P[i] = input[order[i]];
  const double c1 = cpu_now();
  const hodt::DelaunayTriangulation dt = hodt::delaunay(P);
  const double t_dt = cpu_now() - c1;

  std::vector<Tri> tris;
  tris.reserve(static_cast<std::size_t>(n) * (check ? 3 : 1) * 8);
  Sweeper sw(P, dt, K, h0, false, check);
  const double c2 = cpu_now();
  for (int a = 0; a < static_cast<int>(n); ++a) sw.run(a, tris, !check);
  const double t_sweep = cpu_now() - c2;

  std::printf(
      "n %ld K %d seed %llu h0 %d: CGAL Delaunay %.3f s, hodt::delaunay %.3f s, "
      "sweep %.3f s (%.2f x CGAL)\n",
      n, K, (unsigned long long)seed, h0, t_cgal, t_dt, t_sweep, t_sweep / t_cgal);
  print_stats(sw.st, t_sweep);

  if (!check) {
    // instrumented second pass (cycle breakdown)
    std::vector<Tri> t2;
    t2.reserve(tris.size());
    Sweeper si(P, dt, K, h0, true, true);
    for (int a = 0; a < static_cast<int>(n); ++a) si.run(a, t2, true);
    std::printf("  instrumented pass:\n");
    print_stats(si.st, t_sweep);
    if (n <= 200000) {  // (the recording holds every scan result: ~2 GB at 10^6, K = 5)
      // the same sweep without the entry scans (their results replayed), and gathering only
      Sweeper sr(P, dt, K, h0, false, false);
      sr.mode = Sweeper::Mode::record;
      std::vector<Tri> t3;
      t3.reserve(tris.size());
      for (int a = 0; a < static_cast<int>(n); ++a) sr.run(a, t3, true);
      sr.mode = Sweeper::Mode::replay;
      sr.rec_pos = 0;
      t3.clear();
      const double r0 = cpu_now();
      for (int a = 0; a < static_cast<int>(n); ++a) sr.run(a, t3, true);
      const double t_replay = cpu_now() - r0;
      const bool same = t3.size() == tris.size();
      sr.rec.clear();
      sr.rec.shrink_to_fit();
      Sweeper sg(P, dt, K, h0, false, false);
      sg.mode = Sweeper::Mode::init_only;
      t3.clear();
      const double g0 = cpu_now();
      for (int a = 0; a < static_cast<int>(n); ++a) sg.run(a, t3, true);
      const double t_init = cpu_now() - g0;
      std::printf(
          "  without entry scans (replayed): %.3f s = %.3f us/pt (%.2f x CGAL)%s; "
          "gather + order + initial list only: %.3f s = %.3f us/pt (%.2f x CGAL)\n",
          t_replay, 1e6 * t_replay / n, t_replay / t_cgal, same ? "" : " [DIFFERENT]", t_init,
          1e6 * t_init / n, t_init / t_cgal);
    }
    if (run_orderk) {
      const double c3 = cpu_now();
      hodt::OrderK ok(input, K, 1);
      const double t_ok = cpu_now() - c3;
      std::printf(
          "  OrderK build %.3f s (%.2f x CGAL); sweep / OrderK = %.3f; OrderK "
          "triangles/pt %.2f, sweep triangles/pt %.2f\n",
          t_ok, t_ok / t_cgal, t_sweep / t_ok, double(ok.stats().triangles) / n,
          double(tris.size()) / n);
    }
    return 0;
  }

  // Correctness: sorted triples in input indices, each found from each of its three vertices.
  std::vector<hodt::OrderKTriangle> mine;
  mine.reserve(tris.size());
  for (const auto& t : tris) {
    int v[3] = {order[t.a], order[t.b], order[t.c]};
    std::sort(v, v + 3);
    mine.push_back({v[0], v[1], v[2], t.order});
  }
  std::sort(mine.begin(), mine.end());
  std::size_t not_thrice = 0;
  std::vector<hodt::OrderKTriangle> uniq;
  for (std::size_t i = 0; i < mine.size();) {
    std::size_t j = i;
    while (j < mine.size() && mine[j] == mine[i]) ++j;
    if (j - i != 3) ++not_thrice;
    uniq.push_back(mine[i]);
    i = j;
  }
  const double c3 = cpu_now();
  hodt::OrderK ok(input, K, 1);
  const double t_ok = cpu_now() - c3;
  const std::vector<hodt::OrderKTriangle> ref = ok.triangles(K);
  std::vector<hodt::OrderKTriangle> only_mine, only_ref;
  std::set_difference(uniq.begin(), uniq.end(), ref.begin(), ref.end(),
                      std::back_inserter(only_mine));
  std::set_difference(ref.begin(), ref.end(), uniq.begin(), uniq.end(),
                      std::back_inserter(only_ref));
  std::printf(
      "  check: sweep %zu triangles (%zu not found exactly 3 times), OrderK %zu; only "
      "sweep %zu, only OrderK %zu -> %s (OrderK build %.3f s)\n",
      uniq.size(), not_thrice, ref.size(), only_mine.size(), only_ref.size(),
      only_mine.empty() && only_ref.empty() && not_thrice == 0 ? "MATCH" : "MISMATCH", t_ok);
  for (std::size_t i = 0; i < std::min<std::size_t>(5, only_mine.size()); ++i)
    std::printf("    only sweep: %d %d %d order %d\n", only_mine[i].a, only_mine[i].b,
                only_mine[i].c, only_mine[i].order);
  for (std::size_t i = 0; i < std::min<std::size_t>(5, only_ref.size()); ++i)
    std::printf("    only OrderK: %d %d %d order %d\n", only_ref[i].a, only_ref[i].b, only_ref[i].c,
                only_ref[i].order);
  return only_mine.empty() && only_ref.empty() && not_thrice == 0 ? 0 : 1;
}
