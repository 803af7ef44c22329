#include "forcegrid/trajectories/tensor_field.h"

#include <map>

namespace forcegrid {

void TensorField::build_neighbours() {
  neighbours.assign(triangles.size(), {-1, -1, -1});
  std::map<std::pair<int, int>, std::pair<int, int>> open;  // edge -> (triangle, local edge)
  for (int t = 0; t < static_cast<int>(triangles.size()); ++t)
    for (int k = 0; k < 3; ++k) {
      int a = triangles[t][k], b = triangles[t][(k + 1) % 3];
      auto key = std::make_pair(std::min(a, b), std::max(a, b));
      auto it = open.find(key);
      if (it == open.end()) {
        open[key] = {t, k};
      } else {
        neighbours[t][k] = it->second.first;
        neighbours[it->second.first][it->second.second] = t;
      }
    }
  // Buckets about the mean edge length wide.
  buckets = Buckets{};
  if (triangles.empty()) return;
  Eigen::AlignedBox3d box;
  for (const Vec3& p : xyz) box.extend(p);
  double edges = 0;
  for (const auto& t : triangles) edges += (xyz[t[0]] - xyz[t[1]]).norm() + (xyz[t[1]] - xyz[t[2]]).norm();
  buckets.cell = std::max(edges / (2.0 * triangles.size()), 1e-9 * (1.0 + box.diagonal().norm()));
  buckets.origin = box.min();
  for (int d = 0; d < 3; ++d) buckets.extent[d] = static_cast<long>(box.diagonal()[d] / buckets.cell) + 1;
  for (int t = 0; t < static_cast<int>(triangles.size()); ++t) {
    Eigen::AlignedBox3d b;
    for (int v : triangles[t]) b.extend(xyz[v]);
    const auto lo = bucket_of(buckets, b.min()), hi = bucket_of(buckets, b.max());
    for (long i = lo[0]; i <= hi[0]; ++i)
      for (long j = lo[1]; j <= hi[1]; ++j)
        for (long k = lo[2]; k <= hi[2]; ++k) buckets.cells[bucket_key({i, j, k})].push_back(t);
  }
}

std::array<long, 3> bucket_of(const TensorField::Buckets& b, const Vec3& p) {
  const Vec3 q = (p - b.origin) / b.cell;
  return {static_cast<long>(std::floor(q.x())), static_cast<long>(std::floor(q.y())),
          static_cast<long>(std::floor(q.z()))};
}

long long bucket_key(const std::array<long, 3>& c) {
  return (static_cast<long long>(c[0] & 0x1FFFFF) << 42) | (static_cast<long long>(c[1] & 0x1FFFFF) << 21) |
         static_cast<long long>(c[2] & 0x1FFFFF);
}

bool principal_direction(const TensorField& f, int t, const Vec3& b, Family family, double tol, Vec3& direction,
                         double* n1, double* n2) {
  const auto& tri = f.triangles[t];
  Eigen::Matrix3d T = b(0) * f.N[tri[0]] + b(1) * f.N[tri[1]] + b(2) * f.N[tri[2]];
  const Vec3 &a = f.xyz[tri[0]], &p = f.xyz[tri[1]], &c = f.xyz[tri[2]];
  Vec3 e1 = (p - a).normalized();
  Vec3 n = (p - a).cross(c - a).normalized();
  Vec3 e2 = n.cross(e1);
  Eigen::Matrix2d A;
  A << e1.dot(T * e1), e1.dot(T * e2), e2.dot(T * e1), e2.dot(T * e2);
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(0.5 * (A + A.transpose()));
  const double lo = eig.eigenvalues()(0), hi = eig.eigenvalues()(1);
  if (n1) *n1 = hi;
  if (n2) *n2 = lo;
  if (!(hi - lo > std::max(tol * std::max(std::abs(hi), std::abs(lo)), f.isotropic_floor))) return false;
  int col = family == Family::n1 ? 1 : family == Family::n2 ? 0 : (std::abs(hi) >= std::abs(lo) ? 1 : 0);
  Eigen::Vector2d v = eig.eigenvectors().col(col);
  direction = (v.x() * e1 + v.y() * e2).normalized();
  return true;
}

}  // namespace forcegrid
