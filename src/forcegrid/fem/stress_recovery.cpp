#include "forcegrid/fem/stress_recovery.h"

#include <algorithm>
#include <cmath>

namespace forcegrid {
namespace {

Eigen::Matrix3d tensor(const ShellResultants& r) {
  Vec3 e1 = r.frame.row(0), e2 = r.frame.row(1);
  return r.N(0) * e1 * e1.transpose() + r.N(1) * e2 * e2.transpose() +
         r.N(2) * (e1 * e2.transpose() + e2 * e1.transpose());
}

//! Principal values and directions of T in the plane normal to n.
void principal(NodalStress& out, double tol, double floor) {
  Vec3 n = out.normal.normalized();
  Vec3 t1 = (std::abs(n.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY()).cross(n).normalized();
  Vec3 t2 = n.cross(t1);
  Eigen::Matrix2d A;
  A << t1.dot(out.N * t1), t1.dot(out.N * t2), t2.dot(out.N * t1), t2.dot(out.N * t2);
  A = 0.5 * (A + A.transpose()).eval();
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(A);
  out.N1 = eig.eigenvalues()(1);
  out.N2 = eig.eigenvalues()(0);
  Eigen::Vector2d v = eig.eigenvectors().col(1);
  out.d1 = (v.x() * t1 + v.y() * t2).normalized();
  out.d2 = n.cross(out.d1);
  double scale = std::max(std::abs(out.N1), std::abs(out.N2));
  out.isotropic = !(out.N1 - out.N2 > std::max(tol * scale, floor));
}

}  // namespace

std::vector<NodalStress> element_principal(const ShellModel& m, const ShellSolution& s, double tol, double floor) {
  std::vector<NodalStress> out(m.triangles.size());
  for (size_t e = 0; e < m.triangles.size(); ++e) {
    out[e].N = tensor(s.elements[e]);
    out[e].normal = s.elements[e].frame.row(2);
    principal(out[e], tol, floor);
  }
  return out;
}

std::vector<NodalStress> nodal_stress(const ShellModel& m, const ShellSolution& s, double tol, double floor) {
  std::vector<NodalStress> out(m.node_count());
  std::vector<double> weight(m.node_count(), 0.0);
  for (auto& o : out) o.normal = Vec3::Zero();
  for (size_t e = 0; e < m.triangles.size(); ++e) {
    const auto& t = m.triangles[e];
    Vec3 n = (m.xyz[t[1]] - m.xyz[t[0]]).cross(m.xyz[t[2]] - m.xyz[t[0]]);
    double area = 0.5 * n.norm();
    Eigen::Matrix3d T = tensor(s.elements[e]);
    for (int k : t) {
      out[k].N += area * T;
      out[k].normal += 0.5 * n;
      weight[k] += area;
    }
  }
  for (int i = 0; i < m.node_count(); ++i) {
    if (weight[i] > 0) out[i].N /= weight[i];
    if (out[i].normal.norm() == 0) out[i].normal = Vec3::UnitZ();
    principal(out[i], tol, floor);
  }
  return out;
}

}  // namespace forcegrid
