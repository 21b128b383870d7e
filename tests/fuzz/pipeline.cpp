// SPDX-License-Identifier: GPL-3.0-or-later
// Fuzz harness: the whole pipeline on small inputs, read -> OrderK -> solve -> validate, through
// hodt::triangulate as `hodt triangulate` runs it. Bytes: the format ('p' .poly, anything else
// a point list), k (the byte mod 6; 5: no order limit), the measure (the byte indexes
// hodt::measures()), then the file. Inputs of more than 40 points (12 for the measures of
// adjacent triangles) are read only. A Found result that does not validate, has a triangle of
// order above k or another value than its triangles' is a finding, and so is a point set
// without a triangulation (its Delaunay triangulation has order 0).
#include <algorithm>
#include <cmath>
#include <sstream>

#include "fuzz.hpp"
#include "hodt/io.hpp"
#include "hodt/measure.hpp"
#include "hodt/triangulate.hpp"
#include "hodt/triangulation.hpp"

namespace {

using namespace hodt;

void run(const Domain& d, int k_byte, const MeasureInfo& m) {
  const int n = static_cast<int>(d.size());
  if (n > (m.kind == MeasureKind::Pair ? 12 : 40)) return;
  if (m.needs_z && !d.has_z()) return;
  const int k = k_byte == 5 ? kNoLimit : k_byte;
  TriangulateOptions opt;
  opt.threads = 1;
  const TriangulateResult r = triangulate(d, k, m.name, opt);
  if (r.status == TriangulateStatus::TooManyComponents) return;
  fuzz::check(r.status != TriangulateStatus::Cancelled, m.name + ": cancelled");
  if (r.status == TriangulateStatus::NoTriangulation) {
    fuzz::check(!d.is_point_set(), m.name + ": no triangulation of a point set");
    fuzz::check(k != kNoLimit, m.name + ": no triangulation without an order limit");
    return;
  }
  try {
    validate_triangulation(d, r.triangulation.triangles);
  } catch (const InputError& e) {
    fuzz::finding(m.name + ": the triangulation is invalid: " + e.what());
  }
  fuzz::check(k == kNoLimit || r.triangulation.max_order <= k,
              m.name + ": a triangle of order " + std::to_string(r.triangulation.max_order) +
                  " > k = " + std::to_string(k));
  const double v = measure_value(m, d, r.triangulation);
  fuzz::check(v == r.value || (std::isnan(v) && std::isnan(r.value)),
              m.name + ": the value is not the triangulation's");
  if (r.bound)
    fuzz::check(r.bound_is_upper ? !(*r.bound < r.value) : !(*r.bound > r.value),
                m.name + ": the bound is on the wrong side of the value");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 3) return 0;
  const bool poly = data[0] == 'p';
  const int k_byte = data[1] % 6;
  const MeasureInfo& m = measures()[data[2] % measures().size()];
  const std::string text(fuzz::bytes(data + 3, size - 3));
  const std::string name = poly ? "/nonexistent/input.poly" : "input.xyz";
  fuzz::guarded(
      [&] {
        std::istringstream in(text);
        const Domain d = read_domain(in, poly ? InputFormat::Poly : InputFormat::Xyz, name);
        run(d, k_byte, m);
      },
      name, text);
  return 0;
}
