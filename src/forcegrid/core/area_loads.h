#pragma once
// Loads on a surface of flat triangles as nodal forces, lumped to the corners by thirds (consistent
// for a uniform pressure on linear triangles); shared by the shell analysis and the frame.
// Units: kN/m^2 for area loads, kN/m for line loads; results in kN.
#include <array>
#include <vector>

#include "forcegrid/core/types.h"

namespace forcegrid {

using Triangles = std::vector<std::array<int, 3>>;

//! The force of an area load on each triangle [kN]: #triangles. type: self_weight (q per unit surface
//! area, -z), snow (q per unit plan area, -z) or wind (q (n . d) n per unit area).
enum class AreaLoad { self_weight, snow, wind };
std::vector<Vec3> triangle_forces(const std::vector<Vec3>& xyz, const Triangles& t, AreaLoad type, double q,
                                  const Vec3& d = Vec3::UnitX());
//! Each triangle's force shared by thirds among its corners: #nodes (n) forces.
std::vector<Vec3> lump_to_nodes(const Triangles& t, const std::vector<Vec3>& per_triangle, size_t n);

//! Self-weight q per unit surface area, along -z. Returns #nodes forces.
std::vector<Vec3> self_weight_forces(const std::vector<Vec3>& xyz, const Triangles& t, double q);
//! Snow q per unit plan area, along -z: a triangle carries q times its plan projection.
std::vector<Vec3> snow_forces(const std::vector<Vec3>& xyz, const Triangles& t, double q);
//! Wind: dynamic pressure q blowing toward d; per unit area f = q (n . d) n with n the triangle's unit
//! normal (the sign of n cancels): pressure on the windward side, suction on the leeward side.
std::vector<Vec3> wind_forces(const std::vector<Vec3>& xyz, const Triangles& t, double q, const Vec3& d);
//! The centroid of the triangles' plan (their projections on z = 0, weighted by plan area), at
//! height 0; the mean of the nodes when the plan has no area.
Vec3 plan_centroid(const std::vector<Vec3>& xyz, const Triangles& t);
//! Line load along edges (node pairs): vector [kN/m] plus radial [kN/m], horizontal and outward from
//! the vertical axis through axis_point; each edge's share to its two end nodes.
std::vector<Vec3> line_load_forces(const std::vector<Vec3>& xyz, const std::vector<std::array<int, 2>>& edges,
                                   const Vec3& vector, double radial, const Vec3& axis_point);

}  // namespace forcegrid
