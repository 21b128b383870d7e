// SPDX-License-Identifier: GPL-3.0-or-later
// The long --help texts of the commands that have one of their own (the contract's words:
// docs/cli.md), kept out of the commands' option parsing.
#include "help_text.hpp"

#include <algorithm>

#include "common.hpp"
#include "hodt/measure.hpp"

namespace hodt::cli {

namespace triangulate_help {
const char* const kFormat =
    "json (default), off, ele, svg; gpkg, geojson, shp, fgb, ply, obj, stl, 2dm, "
    "xml (also by the extension of OUT)";
const char* const kMaxError =
    "Terrain: choose the vertices first, by greedy insertion, until every input "
    "point is within E (vertically) of their Delaunay TIN";
const char* const kMaxPoints = "Terrain: choose at most N vertices (with or without --max-error)";
const char* const kMaxComponents =
    "Point sets and polygons with points: the most components inside a region "
    "that is enumerated (default 6); more go to the MILP (auto) or are refused "
    "(enumerate)";
const char* const kRegionSolver =
    "auto (default), enumerate or milp: how a region with components inside is "
    "solved (decomposable measures; see below)";
const char* const kTimeLimit =
    "Seconds for the MILP solves (default 0: none); when reached the answer is "
    "the best found, with \"optimal\":false and its bound";
const char* const kThreads =
    "Threads for the order-k structure and the regions (default 0: all cores; "
    "the result does not depend on it)";
}  // namespace triangulate_help

std::string triangulate_help_footer() {
  std::string table;
  for (const MeasureInfo& m : measures())
    table += "  " + m.name + std::string(std::max<std::size_t>(22 - m.name.size(), 1), ' ') +
             m.description + "\n";
  return std::string() +
         "Computes an optimal order-k triangulation of a simple polygon: among the "
         "triangulations\nwhose triangles each have at most k input points strictly inside "
         "their circumcircle,\none that is best for the measure M (min-: smallest value, max-: "
         "largest). K = inf\nputs no limit on the order (every triangulation of the polygon). "
         "The dynamic programs\nof Silveira & van Kreveld take, after the order-k structure, "
         "O(k^2 n) for the\ndecomposable measures and min-local-minima (Theorems 1, 3), "
         "O(k^3 n) for the measures\nof adjacent triangles (Theorem 4), O(k^2 n D log n) for "
         "min-max-degree (D the\ndegree found); K = inf takes O(n^3) (decomposable) or builds "
         "the structure for\nk = n - 3 for the others (seconds at 1000 vertices).\n\n"
         "Measures (min-/max- say which way is better):\n" +
         table +
         "  Elevations (z) come from the first vertex attribute of a .poly; the SVG of a\n"
         "  measure that needs z marks the local minima (red).\n\n" +
         kFormatsHelp +
         "Domains: a simple polygon (.poly); a polygon with points, segments and holes inside\n"
         "(holes left out; each face of the segments cut by the domain's own fixed order-k\n"
         "edges, as a point set is); a point set (.xyz, .node, ...: its convex hull, cut by its\n"
         "fixed order-k edges). The regions are solved in parallel and joined: one without\n"
         "components inside by the walk DP; one with components by every combination of\n"
         "candidate edges joining them to its boundary (Theorem 5) when there are few, else\n"
         "exactly as a 0/1 program over its empty order-k triangles (COIN-OR CBC; see\n"
         "--region-solver). On the last two, K = inf is k = n - 3 (no triangle has more points\n"
         "inside). Every measure is solved exactly. The regions share the vertices and edges\n"
         "on their sides, which couples them for min-max-degree and min-local-minima (vertices)\n"
         "and for the measures of adjacent triangles (the edges between regions): each region\n"
         "is first solved on a relaxation that bounds the optimum, then improved region by\n"
         "region; when that bound does not prove the answer, all regions are solved together\n"
         "as one 0/1 program (CBC). The JSON has \"optimal\":true; only when --time-limit stops\n"
         "a program it has \"optimal\":false and \"lower_bound\":B (the optimum lies between B\n"
         "and the value), for a maximised measure \"upper_bound\":B (the optimum is at most B).\n\n"
         "Output (--format):\n"
         "  json  (default) {\"k\":K,\"measure\":M,\"value\":V,\"vertices\":[[x,y] or "
         "[x,y,z],...],\n"
         "        \"triangles\":[[a,b,c],...],\"orders\":[...],\"max_order\":m}: triangles\n"
         "        counter-clockwise, orders[i] the order of triangle i; K = inf writes "
         "\"k\":\"inf\"\n"
         "  off   OFF mesh: the vertices 'x y z' (z = 0 without elevations), faces '3 a b c'\n"
         "  ele   Triangle's .ele written to OUT (-o required), with the matching .node beside\n"
         "        it (OUT with the extension .node); both numbered from 0\n"
         "  svg   a picture: triangles shaded by order (order 0 white, higher orders darker),\n"
         "        the boundary heavy, a legend with k, the measure and its value\n"
         "Exit 3 when the polygon has no order-k triangulation; stderr then names the lowest\n"
         "order that has one, and nothing is written.\n\n"
         "Example:\n"
         "  hodt triangulate polygon.poly --k 2 --measure min-weight -o polygon-k2.json\n"
         "  hodt triangulate polygon.poly --k 2 --measure max-min-angle --format svg -o k2.svg\n";
}

}  // namespace hodt::cli
