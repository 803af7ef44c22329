#pragma once
// Loads on a shell of flat triangles, lumped to the corners by thirds (core/area_loads.h).
// Units: kN/m^2 for area loads, kN/m for line loads, kN for points.
#include <array>
#include <vector>

#include "forcegrid/fem/shell_model.h"

namespace forcegrid {

//! Self-weight q per unit surface area, acting along -z.
void add_self_weight(ShellModel& m, double q, Eigen::VectorXd& f);
//! Snow q per unit plan area, acting along -z: an element carries q times its plan projection.
void add_snow(ShellModel& m, double q, Eigen::VectorXd& f);
//! Wind: dynamic pressure q blowing toward d; per unit area f = q (n . d) n with n the element's unit
//! normal (the sign of n cancels): pressure on the windward side, suction on the leeward side.
void add_wind(ShellModel& m, double q, const Vec3& d, Eigen::VectorXd& f);
//! Line load along boundary edges (node pairs): vector [kN/m] plus radial [kN/m], horizontal and
//! outward from the vertical axis through axis_point; each edge's share to its two end nodes.
void add_line_load(ShellModel& m, const std::vector<std::array<int, 2>>& edges, const Vec3& vector, double radial,
                   const Vec3& axis_point, Eigen::VectorXd& f);

}  // namespace forcegrid
