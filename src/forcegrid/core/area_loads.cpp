#include "forcegrid/core/area_loads.h"

#include <cmath>

namespace forcegrid {
namespace {

//! Calls per_element(area, unit normal) for each triangle and lumps the returned force by thirds.
template <class F>
std::vector<Vec3> lump(const std::vector<Vec3>& xyz, const Triangles& triangles, F&& per_element) {
  std::vector<Vec3> f(xyz.size(), Vec3::Zero());
  for (const auto& t : triangles) {
    Vec3 n = (xyz[t[1]] - xyz[t[0]]).cross(xyz[t[2]] - xyz[t[0]]);
    double area = 0.5 * n.norm();
    if (!(area > 0)) continue;
    Vec3 force = per_element(area, Vec3(n.normalized()));
    for (int k : t) f[k] += force / 3.0;
  }
  return f;
}

}  // namespace

std::vector<Vec3> self_weight_forces(const std::vector<Vec3>& xyz, const Triangles& t, double q) {
  return lump(xyz, t, [&](double area, const Vec3&) { return Vec3(0, 0, -q * area); });
}

std::vector<Vec3> snow_forces(const std::vector<Vec3>& xyz, const Triangles& t, double q) {
  return lump(xyz, t, [&](double area, const Vec3& n) { return Vec3(0, 0, -q * area * std::abs(n.z())); });
}

std::vector<Vec3> wind_forces(const std::vector<Vec3>& xyz, const Triangles& t, double q, const Vec3& d) {
  const Vec3 dir = d.normalized();
  return lump(xyz, t, [&](double area, const Vec3& n) { return Vec3(q * n.dot(dir) * n * area); });
}

std::vector<Vec3> line_load_forces(const std::vector<Vec3>& xyz, const std::vector<std::array<int, 2>>& edges,
                                   const Vec3& vector, double radial, const Vec3& axis_point) {
  std::vector<Vec3> f(xyz.size(), Vec3::Zero());
  for (const auto& e : edges) {
    const Vec3 &a = xyz[e[0]], &b = xyz[e[1]];
    double L = (b - a).norm();
    Vec3 mid = 0.5 * (a + b);
    Vec3 out(mid.x() - axis_point.x(), mid.y() - axis_point.y(), 0.0);
    Vec3 per_length = vector + (out.norm() > 0 ? Vec3(radial * out.normalized()) : Vec3::Zero());
    for (int k : e) f[k] += per_length * (0.5 * L);
  }
  return f;
}

}  // namespace forcegrid
