#include "forcegrid/meshing/quality.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace forcegrid {

double element_quality(const Vec3& a, const Vec3& b, const Vec3& c, double h) {
  const double l[3] = {(b - a).norm(), (c - b).norm(), (a - c).norm()};
  const double area = 0.5 * (b - a).cross(c - a).norm();
  if (!(area > 0.0) || l[0] == 0 || l[1] == 0 || l[2] == 0) return std::numeric_limits<double>::infinity();
  const double perimeter = l[0] + l[1] + l[2];
  double e = std::sqrt(3.0) / 36.0 * perimeter * perimeter / area;
  for (double li : l) e += li / h + h / li - 2.0;
  return e;
}

double min_angle(const Vec3& a, const Vec3& b, const Vec3& c) {
  auto angle = [](const Vec3& p, const Vec3& q, const Vec3& r) {
    Vec3 u = q - p, v = r - p;
    return std::atan2(u.cross(v).norm(), u.dot(v));
  };
  return std::min({angle(a, b, c), angle(b, c, a), angle(c, a, b)});
}

GridQuality measure_quality(const Grid& grid, const QualityOptions& o) {
  GridQuality q;
  q.nodes = grid.node_count();
  q.rods = static_cast<int>(grid.rods.size());
  q.triangles = static_cast<int>(grid.triangles.size());

  if (!grid.rods.empty()) {
    double sum = 0, sum2 = 0, lo = std::numeric_limits<double>::infinity(), hi = 0;
    int in_range = 0;
    for (const auto& r : grid.rods) {
      double l = (grid.xyz[r[1]] - grid.xyz[r[0]]).norm();
      sum += l;
      sum2 += l * l;
      lo = std::min(lo, l);
      hi = std::max(hi, l);
      if (l >= o.h_min && l <= o.h_max) ++in_range;
      q.rods_below_min += l < o.h_min;
      q.rods_above_max += l > o.h_max;
    }
    double n = static_cast<double>(grid.rods.size());
    q.rod_length.mean = sum / n;
    double var = std::max(0.0, sum2 / n - q.rod_length.mean * q.rod_length.mean);
    q.rod_length.cv = std::sqrt(var) / q.rod_length.mean;
    q.rod_length.min = lo;
    q.rod_length.max = hi;
    q.rods_in_range = in_range / n;
  }

  double min_ang = M_PI;
  for (const auto& t : grid.triangles) {
    const Vec3 &a = grid.xyz[t[0]], &b = grid.xyz[t[1]], &c = grid.xyz[t[2]];
    double e = element_quality(a, b, c, o.h);
    q.et_total += e;
    q.et_max = std::max(q.et_max, e);
    min_ang = std::min(min_ang, min_angle(a, b, c));
  }
  if (!grid.triangles.empty()) {
    q.et_mean = q.et_total / grid.triangles.size();
    q.min_angle_deg = min_ang * 180.0 / M_PI;
  }
  q.area_m2 = surface_area(grid);

  std::vector<int> valence = node_valence(grid);
  std::vector<std::uint8_t> on_boundary = boundary_nodes(grid);
  int interior = 0, irregular = 0;
  for (int i = 0; i < q.nodes; ++i) {
    if (on_boundary[i] || valence[i] == 0) continue;
    ++interior;
    ++q.interior_valence[valence[i]];
    if (valence[i] != 6) ++irregular;
  }
  q.interior_nodes = interior;
  q.irregular_valence_share = interior ? double(irregular) / interior : 0.0;
  return q;
}

}  // namespace forcegrid
