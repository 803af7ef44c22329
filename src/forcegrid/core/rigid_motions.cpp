#include "forcegrid/core/rigid_motions.h"

#include <algorithm>
#include <sstream>

namespace forcegrid {

std::vector<std::string> free_rigid_motions(const std::vector<Vec3>& xyz, const std::vector<std::uint8_t>& fixed,
                                            const std::vector<std::pair<int, Vec3>>& skew) {
  const int n = static_cast<int>(xyz.size());
  Vec3 c = Vec3::Zero();
  for (const auto& p : xyz) c += p;
  c /= std::max(n, 1);
  double scale = 0;
  for (const auto& p : xyz) scale = std::max(scale, (p - c).norm());
  scale = std::max(scale, 1e-12);
  // Rows: each restraint applied to the six rigid motions (rotations scaled to unit size).
  std::vector<Eigen::Matrix<double, 1, 6>> rows;
  auto rigid = [&](int node, int dof, int mode) {
    Vec3 r = (xyz[node] - c) / scale;
    Vec3 axis = Vec3::Unit(mode % 3);
    if (mode < 3) return dof < 3 ? axis(dof) : 0.0;
    return dof < 3 ? axis.cross(r)(dof) : axis(dof - 3) / scale;
  };
  for (int i = 0; i < n; ++i)
    for (int d = 0; d < 6; ++d)
      if (fixed[6 * i + d]) {
        Eigen::Matrix<double, 1, 6> row;
        for (int k = 0; k < 6; ++k) row(k) = rigid(i, d, k);
        rows.push_back(row);
      }
  for (const auto& [node, direction] : skew) {
    Eigen::Matrix<double, 1, 6> row;
    for (int k = 0; k < 6; ++k) {
      Vec3 t(rigid(node, 0, k), rigid(node, 1, k), rigid(node, 2, k));
      row(k) = direction.normalized().dot(t);
    }
    rows.push_back(row);
  }
  Eigen::Matrix<double, 6, 6> G = Eigen::Matrix<double, 6, 6>::Zero();
  for (const auto& r : rows) G += r.transpose() * r;
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, 6, 6>> eig(G);
  std::vector<std::string> out;
  const char* names[6] = {"translation along x", "translation along y", "translation along z",
                          "rotation about x",    "rotation about y",    "rotation about z"};
  // A motion restrained a million times more weakly than the best-held one counts as free.
  const double tol = 1e-6 * std::max(1e-300, eig.eigenvalues().maxCoeff());
  for (int k = 0; k < 6; ++k) {
    if (eig.eigenvalues()(k) > tol) continue;
    Eigen::Matrix<double, 6, 1> v = eig.eigenvectors().col(k);
    int best;
    v.cwiseAbs().maxCoeff(&best);
    std::ostringstream s;
    s << names[best];
    if (v.cwiseAbs().maxCoeff() < 0.99 * v.norm()) s << " (combined with other motions)";
    out.push_back(s.str());
  }
  return out;
}

}  // namespace forcegrid
