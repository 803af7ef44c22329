#include "forcegrid/fem/loads.h"

namespace forcegrid {
namespace {

//! Calls per_area(area, unit normal) for each element and lumps the returned force by thirds.
template <class F> void lump(const ShellModel& m, Eigen::VectorXd& f, F&& per_element) {
  for (const auto& t : m.triangles) {
    Vec3 n = (m.xyz[t[1]] - m.xyz[t[0]]).cross(m.xyz[t[2]] - m.xyz[t[0]]);
    double area = 0.5 * n.norm();
    if (!(area > 0)) continue;
    Vec3 force = per_element(area, Vec3(n.normalized()));
    for (int k : t) f.segment<3>(6 * k) += force / 3.0;
  }
}

}  // namespace

void add_self_weight(ShellModel& m, double q, Eigen::VectorXd& f) {
  lump(m, f, [&](double area, const Vec3&) { return Vec3(0, 0, -q * area); });
}

void add_snow(ShellModel& m, double q, Eigen::VectorXd& f) {
  lump(m, f, [&](double area, const Vec3& n) { return Vec3(0, 0, -q * area * std::abs(n.z())); });
}

void add_wind(ShellModel& m, double q, const Vec3& d, Eigen::VectorXd& f) {
  const Vec3 dir = d.normalized();
  lump(m, f, [&](double area, const Vec3& n) { return Vec3(q * n.dot(dir) * n * area); });
}

void add_line_load(ShellModel& m, const std::vector<std::array<int, 2>>& edges, const Vec3& vector,
                   double radial, const Vec3& axis_point, Eigen::VectorXd& f) {
  for (const auto& e : edges) {
    const Vec3 &a = m.xyz[e[0]], &b = m.xyz[e[1]];
    double L = (b - a).norm();
    Vec3 mid = 0.5 * (a + b);
    Vec3 out(mid.x() - axis_point.x(), mid.y() - axis_point.y(), 0.0);
    Vec3 per_length = vector + (out.norm() > 0 ? Vec3(radial * out.normalized()) : Vec3::Zero());
    for (int k : e) f.segment<3>(6 * k) += per_length * (0.5 * L);
  }
}

}  // namespace forcegrid
