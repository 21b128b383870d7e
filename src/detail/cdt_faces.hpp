// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Internal: the library's constrained Delaunay triangulation (CGAL, exact predicates, no
// constructions), with the input index on each vertex and an int label on each face, and the
// flood that labels the faces of one face of the constraint graph. Included only by the .cpp
// files that use CGAL (domain.cpp, diagonal_oracle.cpp, domain_regions.cpp).
#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_face_base_with_info_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

namespace hodt::detail::cdt {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Vb = CGAL::Triangulation_vertex_base_with_info_2<int, K>;
using Fbc = CGAL::Constrained_triangulation_face_base_2<K>;
using Fb = CGAL::Triangulation_face_base_with_info_2<int, K, Fbc>;
using Tds = CGAL::Triangulation_data_structure_2<Vb, Fb>;
using CDT = CGAL::Constrained_Delaunay_triangulation_2<K, Tds, CGAL::Exact_predicates_tag>;

/// Gives `label` to `start` and to every face reachable from it across unconstrained edges
/// through faces labelled `unset` (depth first, with an explicit stack). O(faces reached).
void flood_faces(CDT::Face_handle start, int label, int unset);

}  // namespace hodt::detail::cdt
