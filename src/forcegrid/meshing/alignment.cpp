#include "forcegrid/meshing/alignment.h"

#include <algorithm>
#include <cmath>
#include <unordered_map>

#include "forcegrid/core/errors.h"

namespace forcegrid {
namespace {

//! Uniform buckets of the sample points for nearest-point queries.
class PointBuckets {
 public:
  explicit PointBuckets(const std::vector<Vec3>& points) : points_(points) {
    Eigen::AlignedBox3d box;
    for (const Vec3& p : points) box.extend(p);
    const double diagonal = box.diagonal().norm();
    // Points spread over a surface about diagonal^2 in area: a few per cell.
    cell_ = std::max({1e-9, diagonal * std::sqrt(2.0 / double(points.size())), 1e-6 * diagonal});
    origin_ = box.min();
    for (size_t i = 0; i < points.size(); ++i) cells_[key(index(points[i]))].push_back(static_cast<int>(i));
  }

  int nearest(const Vec3& p) const {
    const auto c = index(p);
    int best = -1;
    double best_d = 1e300;
    for (int r = 0; r <= 8; ++r) {  // rings of cells until the best is closer than the ring
      for (int i = -r; i <= r; ++i)
        for (int j = -r; j <= r; ++j)
          for (int k = -r; k <= r; ++k) {
            if (std::max({std::abs(i), std::abs(j), std::abs(k)}) != r) continue;
            auto it = cells_.find(key({c[0] + i, c[1] + j, c[2] + k}));
            if (it == cells_.end()) continue;
            for (int id : it->second) {
              double d = (points_[id] - p).squaredNorm();
              if (d < best_d) best_d = d, best = id;
            }
          }
      if (best >= 0 && std::sqrt(best_d) <= r * cell_) return best;
    }
    for (size_t id = 0; id < points_.size(); ++id) {
      double d = (points_[id] - p).squaredNorm();
      if (d < best_d) best_d = d, best = static_cast<int>(id);
    }
    return best;
  }

 private:
  std::array<long, 3> index(const Vec3& p) const {
    Vec3 q = (p - origin_) / cell_;
    return {static_cast<long>(std::floor(q.x())), static_cast<long>(std::floor(q.y())),
            static_cast<long>(std::floor(q.z()))};
  }
  static long long key(const std::array<long, 3>& c) {
    return (static_cast<long long>(c[0] & 0x1FFFFF) << 42) | (static_cast<long long>(c[1] & 0x1FFFFF) << 21) |
           static_cast<long long>(c[2] & 0x1FFFFF);
  }
  const std::vector<Vec3>& points_;
  double cell_ = 1;
  Vec3 origin_ = Vec3::Zero();
  std::unordered_map<long long, std::vector<int>> cells_;
};

}  // namespace

AlignmentStats measure_alignment(const Grid& grid, const PrincipalDirections& field) {
  if (field.xyz.empty()) throw InvalidInput("the principal-direction field has no points");
  PointBuckets buckets(field.xyz);
  AlignmentStats s;
  double aligned = 0, aligned_d1 = 0, aligned_d2 = 0, weighted_angle = 0;
  for (const auto& rod : grid.rods) {
    Vec3 a = grid.xyz[rod[0]], b = grid.xyz[rod[1]];
    double length = (b - a).norm();
    if (!(length > 0)) continue;
    int i = buckets.nearest(0.5 * (a + b));
    if (field.isotropic[i]) {
      s.isotropic_length_m += length;
      continue;
    }
    const Vec3 &d1 = field.d1[i], &d2 = field.d2[i];
    Vec3 t = (b - a) / length;
    double c1 = t.dot(d1), c2 = t.dot(d2);
    double angle = std::atan2(std::min(std::abs(c1), std::abs(c2)), std::max(std::abs(c1), std::abs(c2)));
    double deg = angle * 180.0 / M_PI;
    s.measured_length_m += length;
    weighted_angle += deg * length;
    if (deg <= 10.0) {
      aligned += length;
      (std::abs(c1) >= std::abs(c2) ? aligned_d1 : aligned_d2) += length;
    }
  }
  if (s.measured_length_m > 0) {
    s.aligned_share_10deg = aligned / s.measured_length_m;
    s.aligned_share_d1_10deg = aligned_d1 / s.measured_length_m;
    s.aligned_share_d2_10deg = aligned_d2 / s.measured_length_m;
    s.mean_alignment_deg = weighted_angle / s.measured_length_m;
  }
  return s;
}

}  // namespace forcegrid
