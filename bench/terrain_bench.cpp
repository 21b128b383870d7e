// SPDX-License-Identifier: GPL-3.0-or-later
// The terrain targets of issue 17, each ratio from one process:
//   hodt_bench_terrain select FILE E    reads FILE (a raster, LAS or point list), times the
//       greedy selection (--max-error E) and CGAL's Delaunay triangulation of the chosen
//       points; prints "chosen N select S delaunay D ratio S/D" (CPU seconds), a digest of
//       the chosen indices and the selection's final error.
//   hodt_bench_terrain las N OUT.las    writes a LAS 1.4 file of N points (format 6), then
//       times reading it with hodt's reader (the points, before the Domain's validation).
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <exception>
#include <fstream>
#include <random>
#include <string>

#include "../src/io/terrain_internal.hpp"
#include "bench_util.hpp"
#include "hodt/delaunay.hpp"
#include "hodt/io.hpp"
#include "hodt/select.hpp"

namespace {
// CPU seconds of the process (both timed steps run on one thread): wall time on a loaded
// machine measures the other processes too.
double now() {
  return static_cast<double>(std::clock()) / CLOCKS_PER_SEC;
}
template <class T>
void put(std::string& s, std::size_t at, T v) {
  std::memcpy(&s[at], &v, sizeof v);
}
}  // namespace

int main(int argc, char** argv) {
  try {
    const std::string mode = argc > 1 ? argv[1] : "";
    if (mode == "select" && argc == 4) {
      const hodt::Domain d = hodt::read_domain(argv[2]);
      hodt::SelectionOptions o;
      o.max_error = std::stod(argv[3]);
      const double t0 = now();
      const hodt::Selection s = hodt::select_points(d, o);
      const double t1 = now();
      std::vector<hodt::Point2> pts;
      for (int i : s.chosen) pts.push_back(d.point(i));
      const double t2 = now();
      hodt::time_cgal_delaunay(pts);
      const double t3 = now();
      // FNV-1a of the chosen indices: equal digests, equal selections (before/after a change).
      std::uint64_t digest = 1469598103934665603ULL;
      for (int i : s.chosen) digest = (digest ^ static_cast<std::uint32_t>(i)) * 1099511628211ULL;
      std::printf(
          "input %zu chosen %zu select %.3f delaunay %.3f ratio %.2f digest %016llx error "
          "%.17g\n",
          d.size(), s.chosen.size(), t1 - t0, t3 - t2, (t1 - t0) / (t3 - t2),
          static_cast<unsigned long long>(digest), s.max_error_delaunay);
      return 0;
    }
    if (mode == "las" && argc == 4) {
      const std::size_t n = std::stoull(argv[2]);
      const unsigned rec = 30, header = 375;
      std::string h(header, '\0');
      std::memcpy(&h[0], "LASF", 4);
      h[24] = 1, h[25] = 4;
      put<std::uint16_t>(h, 94, header);
      put<std::uint32_t>(h, 96, header);
      h[104] = 6;
      put<std::uint16_t>(h, 105, rec);
      for (int a = 0; a < 3; ++a) put<double>(h, 131 + 8 * a, 0.001);
      put<std::uint64_t>(h, 247, n);
      std::ofstream out(argv[3], std::ios::binary);
      out << h;
      std::mt19937 rng(1);
      std::string r(rec, '\0');
      for (std::size_t i = 0; i < n; ++i) {
        put<std::int32_t>(r, 0, static_cast<std::int32_t>(rng() % 2000000000));
        put<std::int32_t>(r, 4, static_cast<std::int32_t>(rng() % 2000000000));
        put<std::int32_t>(r, 8, static_cast<std::int32_t>(rng() % 100000));
        r[14] = 0x11;
        r[16] = 2;
        out.write(r.data(), rec);
      }
      out.close();
      const double t0 = now();
      const auto p = hodt::detail::read_las(argv[3], {});
      const double t1 = now();
      std::printf("las points %zu read %.3f s\n", p.points.size(), t1 - t0);
      return 0;
    }
    std::fprintf(stderr, "usage: %s select FILE E | las N OUT.las\n", argv[0]);
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "hodt_bench_terrain: %s\n", e.what());
    return 2;
  }
}
