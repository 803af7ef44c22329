#pragma once
// Guide lines along the surface's principal curvature lines, for planar quads: a quad of a net
// along conjugate directions of a surface is planar to first order, and the principal curvature
// lines are the one conjugate net that is also orthogonal (docs/quadgrid.md, "Planar panels").
#include <array>
#include <vector>

#include "forcegrid/geometry/face.h"
#include "forcegrid/quadgrid/discrete_surface.h"

namespace forcegrid {

//! The curvature tensor of face at uv as a 3D tensor in its tangent plane: k1 t1 t1^T + k2 t2 t2^T
//! (principal curvatures [1/m] and unit directions); zero at a pole. Second derivatives by central
//! differences of the first.
Eigen::Matrix3d curvature_tensor(const Face& face, const Vec2& uv);

//! The two principal curvature lines (of the larger and of the smaller curvature) through the
//! middle of the face, traced over the cut discrete surface, as (u,v) polylines. Throws InvalidInput
//! where the surface is umbilic there (a sphere, a plane: every direction is principal).
std::array<std::vector<Vec2>, 2> curvature_guides(const Face& face, const DiscreteSurface& cut);

}  // namespace forcegrid
