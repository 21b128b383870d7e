// SPDX-License-Identifier: GPL-3.0-or-later
// hodt generate: seeded random inputs (points, simple polygons, terrains) in the input formats
// of hodt, with every number written so that it reads back exactly.
#include "hodt/generate.hpp"

#include <charconv>
#include <memory>
#include <string>

#include "common.hpp"
#include "output.hpp"
#include "subcommands.hpp"
#include "triangulation_output.hpp"

namespace hodt::cli {

namespace {

constexpr std::uint64_t kMaxN = 100000000;  // 10^8 points: a few GB of text, enough

std::uint64_t parse_count(const std::string& option, const std::string& s) {
  std::uint64_t v = 0;
  const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
  if (s.empty() || r.ec != std::errc() || r.ptr != s.data() + s.size())
    throw UsageError(option + ": expected a non-negative integer, got '" + s + "'");
  return v;
}

struct GenerateCmd {
  std::string kind;
  std::string n;
  std::string seed = "1";
  std::string shape = "delaunay";
  CLI::Option* shape_option = nullptr;
  std::string domain = "square";
  CLI::Option* domain_option = nullptr;
  bool z = false;
  std::string output;

  void add(CLI::App& app) {
    auto* sub = app.add_subcommand("generate", "Random points, polygons or terrains");
    sub->group("Commands");
    sub->add_option("KIND", kind, "points, polygon or terrain")->required()->type_name("");
    sub->add_option("--n", n, "Number of points (vertices), at least 3")
        ->required()
        ->type_name("N");
    sub->add_option("--seed", seed, "Seed of the random numbers (default 1)")->type_name("S");
    shape_option = sub->add_option("--shape", shape,
                                   "Polygons only: delaunay (default) or partition, see below")
                       ->type_name("SHAPE");
    domain_option = sub->add_option("--domain", domain,
                                    "Points only: square (default, the unit square) or disk (the "
                                    "unit disk)")
                        ->type_name("D");
    sub->add_flag("--z", z,
                  "Polygons only: an elevation per vertex (the terrain's noise) as the first "
                  "attribute, for the terrain measures");
    sub->add_option("-o,--output", output, "Write to OUT (whole or not at all), not stdout")
        ->type_name("OUT");
    sub->footer(
        "Writes a random input, the same for the same N and seed on every machine:\n"
        "  points   N distinct points uniform in the unit square, as .xyz ('x y' a line);\n"
        "           with --domain disk uniform in the open unit disk x^2 + y^2 < 1 instead\n"
        "           (rejection from the square [-1, 1)^2, coordinates multiples of 2^-52)\n"
        "  polygon  a random simple polygon (neither convex nor star-shaped in general) on N\n"
        "           such points, counter-clockwise, as .poly (Triangle's format: the vertices\n"
        "           numbered from 0, the N boundary segments, no holes), of the --shape:\n"
        "             delaunay   (default) a union of Delaunay triangles of its vertices,\n"
        "                        peeled at random from the hull of random points (for N\n"
        "                        over 200, N / 16 more points than N: those left inside\n"
        "                        or cut off are dropped): it has an order-0 triangulation,\n"
        "                        hence order-k ones for every k\n"
        "             partition  space partitioning (Auer & Held): spiky, its triangulations\n"
        "                        need triangles of high order (for 60 vertices typically a\n"
        "                        few dozen), so for a small k there is often none (hodt\n"
        "                        triangulate then exits 3 and names the lowest order)\n"
        "  terrain  N such points with an elevation z in [0, 1) from fractal value noise,\n"
        "           as .xyz ('x y z' a line)\n"
        "With --z a polygon's vertices get the terrain's elevations (a terrain polygon for\n"
        "min-local-minima and max-convex-edges).\n"
        "The first line is a comment with the command. Every number is written with the\n"
        "digits that read back to exactly the same double. The format is fixed by KIND (the\n"
        "extension of OUT is not looked at): name the file .xyz or .poly to read it with hodt.\n"
        "A partition polygon's vertices are the N points of 'points' with the same seed, as\n"
        "are (usually) a small Delaunay polygon's.\n\n"
        "Example:\n"
        "  hodt generate polygon --n 60 --seed 7 -o polygon-60.poly\n"
        "  hodt triangulate polygon-60.poly --k 3 --measure min-weight\n"
        "  hodt generate polygon --n 60 --seed 7 --shape partition -o spiky-60.poly\n"
        "  hodt triangulate spiky-60.poly --k inf --measure min-weight\n"
        "  hodt generate terrain --n 100000 --seed 3 -o terrain.xyz\n"
        "  hodt generate polygon --n 1000 --z -o lake.poly\n"
        "  hodt triangulate lake.poly --k 3 --measure min-local-minima --format svg -o pits.svg\n");
    (void)app;
  }

  void run() const {
    if (kind != "points" && kind != "polygon" && kind != "terrain")
      throw UsageError("generate: unknown kind '" + kind +
                       "' (expected points, polygon or terrain)");
    if (shape != "delaunay" && shape != "partition")
      throw UsageError("--shape: unknown shape '" + shape + "' (expected delaunay or partition)");
    if (kind != "polygon" && shape_option != nullptr && shape_option->count() > 0)
      throw UsageError("--shape: only for polygons (KIND polygon), not " + kind);
    if (domain != "square" && domain != "disk")
      throw UsageError("--domain: unknown domain '" + domain + "' (expected square or disk)");
    if (kind != "points" && domain_option != nullptr && domain_option->count() > 0)
      throw UsageError("--domain: only for points (KIND points), not " + kind);
    if (kind != "polygon" && z)
      throw UsageError("--z: only for polygons (KIND polygon); terrains always have z");
    const std::uint64_t count = parse_count("--n", n);
    if (count < 3) throw UsageError("--n: at least 3 points are needed, got " + n);
    if (count > kMaxN) throw UsageError("--n: " + n + " is too large (at most 10^8)");
    const std::uint64_t s = parse_count("--seed", seed);
    check_outputs({output});
    const std::string header = "# hodt generate " + kind + " --n " + std::to_string(count) +
                               " --seed " + std::to_string(s) +
                               (shape == "partition" ? " --shape partition" : "") +
                               (z ? " --z" : "") + (domain == "disk" ? " --domain disk" : "");
    std::string text = header + "\n";
    const auto nn = static_cast<std::size_t>(count);
    if (kind == "points") {
      text.reserve(nn * 42);
      for (const auto& p : domain == "disk" ? random_disk_points(nn, s) : random_points(nn, s))
        text += exact_number(p.x) + " " + exact_number(p.y) + "\n";
    } else if (kind == "terrain") {
      const Terrain t = random_terrain(nn, s);
      text.reserve(nn * 62);
      for (std::size_t i = 0; i < t.points.size(); ++i)
        text += exact_number(t.points[i].x) + " " + exact_number(t.points[i].y) + " " +
                exact_number(t.z[i]) + "\n";
    } else {
      const auto poly =
          shape == "partition" ? random_simple_polygon(nn, s) : random_delaunay_polygon(nn, s);
      text.reserve(nn * 64);
      text += "# vertices: <#vertices> <dimension> <#attributes> <#boundary markers>\n";
      text += std::to_string(poly.size()) + (z ? " 2 1 0\n" : " 2 0 0\n");
      const std::vector<double> elev = z ? terrain_elevations(poly, s) : std::vector<double>{};
      for (std::size_t i = 0; i < poly.size(); ++i)
        text += std::to_string(i) + " " + exact_number(poly[i].x) + " " + exact_number(poly[i].y) +
                (z ? " " + exact_number(elev[i]) : std::string()) + "\n";
      text += "# segments: the boundary, counter-clockwise\n";
      text += std::to_string(poly.size()) + " 0\n";
      for (std::size_t i = 0; i < poly.size(); ++i)
        text += std::to_string(i) + " " + std::to_string(i) + " " +
                std::to_string((i + 1) % poly.size()) + "\n";
      text += "# holes\n0\n";
    }
    write_output(text, output);
  }
};

}  // namespace

void add_generate_command(CLI::App& app) {
  add_command<GenerateCmd>(app, "generate");
}

}  // namespace hodt::cli
