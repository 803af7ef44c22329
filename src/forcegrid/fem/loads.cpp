#include "forcegrid/fem/loads.h"

#include "forcegrid/core/area_loads.h"

namespace forcegrid {
namespace {

void add(const std::vector<Vec3>& nodal, Eigen::VectorXd& f) {
  for (size_t i = 0; i < nodal.size(); ++i) f.segment<3>(6 * i) += nodal[i];
}

}  // namespace

void add_self_weight(ShellModel& m, double q, Eigen::VectorXd& f) { add(self_weight_forces(m.xyz, m.triangles, q), f); }

void add_snow(ShellModel& m, double q, Eigen::VectorXd& f) { add(snow_forces(m.xyz, m.triangles, q), f); }

void add_wind(ShellModel& m, double q, const Vec3& d, Eigen::VectorXd& f) {
  add(wind_forces(m.xyz, m.triangles, q, d), f);
}

void add_line_load(ShellModel& m, const std::vector<std::array<int, 2>>& edges, const Vec3& vector, double radial,
                   const Vec3& axis_point, Eigen::VectorXd& f) {
  add(line_load_forces(m.xyz, edges, vector, radial, axis_point), f);
}

}  // namespace forcegrid
