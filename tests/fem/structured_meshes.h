#pragma once
// Structured triangulations of the benchmark geometries, built analytically (independent of the
// mesher): an (n+1) x (m+1) grid of nodes in two parameters, each cell split along alternating
// diagonals. node(i, j) = i * (m + 1) + j.
#include <cmath>
#include <functional>

#include "forcegrid/fem/shell_model.h"

namespace forcegrid::testing {

inline ShellModel grid_model(int n, int m, const std::function<Vec3(double, double)>& point) {
  ShellModel model((n + 1) * (m + 1));
  for (int i = 0; i <= n; ++i)
    for (int j = 0; j <= m; ++j) model.xyz[i * (m + 1) + j] = point(double(i) / n, double(j) / m);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < m; ++j) {
      int a = i * (m + 1) + j, b = a + m + 1, c = b + 1, d = a + 1;
      if ((i + j) % 2 == 0) {
        model.triangles.push_back({a, b, c});
        model.triangles.push_back({a, c, d});
      } else {
        model.triangles.push_back({a, b, d});
        model.triangles.push_back({b, c, d});
      }
    }
  return model;
}

inline int node(int i, int j, int m) { return i * (m + 1) + j; }

//! Pressure p per unit area along direction dir (unit), lumped to the corners by thirds.
inline void add_area_load(ShellModel& model, const Vec3& per_area) {
  for (const auto& t : model.triangles) {
    double area = 0.5 * (model.xyz[t[1]] - model.xyz[t[0]]).cross(model.xyz[t[2]] - model.xyz[t[0]]).norm();
    for (int k : t) model.load.segment<3>(6 * k) += per_area * area / 3.0;
  }
}

}  // namespace forcegrid::testing
