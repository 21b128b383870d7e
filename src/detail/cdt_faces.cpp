// SPDX-License-Identifier: GPL-3.0-or-later
// The face flood of cdt_faces.hpp (what CGAL 5.6 later made mark_domain_in_triangulation.h).
#include "cdt_faces.hpp"

#include <vector>

namespace hodt::detail::cdt {

void flood_faces(CDT::Face_handle start, int label, int unset) {
  std::vector<CDT::Face_handle> stack{start};
  start->info() = label;
  while (!stack.empty()) {
    const CDT::Face_handle f = stack.back();
    stack.pop_back();
    for (int i = 0; i < 3; ++i) {
      if (f->is_constrained(i)) continue;
      const CDT::Face_handle g = f->neighbor(i);
      if (g->info() != unset) continue;
      g->info() = label;
      stack.push_back(g);
    }
  }
}

}  // namespace hodt::detail::cdt
