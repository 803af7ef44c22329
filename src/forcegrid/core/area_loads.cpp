#include "forcegrid/core/area_loads.h"

#include <algorithm>
#include <cmath>

namespace forcegrid {
std::vector<Vec3> triangle_forces(const std::vector<Vec3>& xyz, const Triangles& triangles, AreaLoad type, double q,
                                  const Vec3& d) {
  const Vec3 dir = d.normalized();
  std::vector<Vec3> f;
  f.reserve(triangles.size());
  for (const auto& t : triangles) {
    Vec3 n = (xyz[t[1]] - xyz[t[0]]).cross(xyz[t[2]] - xyz[t[0]]);
    double area = 0.5 * n.norm();
    if (!(area > 0)) {
      f.push_back(Vec3::Zero());
      continue;
    }
    n.normalize();
    switch (type) {
      case AreaLoad::self_weight:
        f.emplace_back(0, 0, -q * area);
        break;
      case AreaLoad::snow:
        f.emplace_back(0, 0, -q * area * std::abs(n.z()));
        break;
      case AreaLoad::wind:
        f.push_back(q * n.dot(dir) * n * area);
        break;
    }
  }
  return f;
}

std::vector<Vec3> lump_to_nodes(const Triangles& triangles, const std::vector<Vec3>& per_triangle, size_t n) {
  std::vector<Vec3> f(n, Vec3::Zero());
  for (size_t i = 0; i < triangles.size(); ++i)
    for (int k : triangles[i]) f[k] += per_triangle[i] / 3.0;
  return f;
}

std::vector<Vec3> self_weight_forces(const std::vector<Vec3>& xyz, const Triangles& t, double q) {
  return lump_to_nodes(t, triangle_forces(xyz, t, AreaLoad::self_weight, q), xyz.size());
}

std::vector<Vec3> snow_forces(const std::vector<Vec3>& xyz, const Triangles& t, double q) {
  return lump_to_nodes(t, triangle_forces(xyz, t, AreaLoad::snow, q), xyz.size());
}

std::vector<Vec3> wind_forces(const std::vector<Vec3>& xyz, const Triangles& t, double q, const Vec3& d) {
  return lump_to_nodes(t, triangle_forces(xyz, t, AreaLoad::wind, q, d), xyz.size());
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

Vec3 plan_centroid(const std::vector<Vec3>& xyz, const Triangles& t) {
  Vec3 sum = Vec3::Zero();
  double area = 0;
  for (const auto& tri : t) {
    const Vec3 a = xyz[tri[0]], b = xyz[tri[1]], c = xyz[tri[2]];
    const double plan = 0.5 * std::abs((b - a).x() * (c - a).y() - (b - a).y() * (c - a).x());
    sum += plan * (a + b + c) / 3;
    area += plan;
  }
  if (!(area > 0)) {
    sum = Vec3::Zero();
    for (const Vec3& p : xyz) sum += p;
    area = std::max<double>(1, static_cast<double>(xyz.size()));
  }
  Vec3 c = sum / area;
  c.z() = 0;
  return c;
}

}  // namespace forcegrid
