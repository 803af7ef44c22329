#pragma once
// Whether a grid covers its face: its area against the face's, judged against the area a grid of
// flat panels and straight boundary rods differs by on a curved surface with curved edges (the
// chordal deficit), and the gaps it leaves (boundary
// nodes of the grid that lie on no boundary of the face: an uncovered hole, a T-junction along a
// seam).
#include "forcegrid/core/grid.h"
#include "forcegrid/geometry/face.h"

namespace forcegrid {

struct Coverage {
  double grid_area_m2 = 0, face_area_m2 = 0;
  double area_ratio = 1;  //!< grid area / face area
  //! Estimated share of the face's area that flat panels miss on the curved surface and straight
  //! boundary rods beside curved edges: each panel against its four halves, their new corners on
  //! the surface (on the boundary curve for a boundary rod), extrapolated (Richardson, error ~ h^2).
  //! Negative where the rods along a hole's (or a concave edge's) curve cover more than the face.
  double chordal_deficit = 0;
  //! The largest |area_ratio - 1| that is no cause for concern: max(0.005, 3 |chordal_deficit|).
  double area_tolerance = 0.005;
  int gap_nodes = 0;              //!< boundary nodes of the grid farther than tol from the face's boundary
  Vec3 first_gap = Vec3::Zero();  //!< one of them [m]
  bool area_ok() const { return std::abs(area_ratio - 1) <= area_tolerance; }
};

//! grid.uv (if given: #nodes) lets the chordal deficit be estimated; without it the deficit is 0.
//! tol: how far from the face's boundary a boundary node of the grid may lie [m].
Coverage measure_coverage(const Face& face, const Grid& grid, double tol);

}  // namespace forcegrid
