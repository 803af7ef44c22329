#include "forcegrid/frame/corotational_element.h"

namespace forcegrid::corotational {
namespace {

using Jac = Eigen::Matrix<double, 3, 12>;  //!< a 3-vector's derivatives by the 12 freedoms
using Row = Eigen::Matrix<double, 1, 12>;  //!< a scalar's
using M = Eigen::Matrix3d;

//! Derivatives of an end's relative rotation t = a s(tr D), D = F^T Q, with Q's spin at column
//! `spin`: a column q_j of Q moves by w x q_j, so dD_ij = q_j . dF_i + (q_j x F_i) . w.
void relative_rotation(const M& F, const Jac (&JF)[3], const M& Q, int spin, Vec3* t, Jac* Jt) {
  const M D = F.transpose() * Q;
  auto dD = [&](int i, int j) {
    Row r = Q.col(j).transpose() * JF[i];
    r.segment<3>(spin) += Q.col(j).cross(F.col(i)).transpose();
    return r;
  };
  const Vec3 a(D(2, 1) - D(1, 2), D(0, 2) - D(2, 0), D(1, 0) - D(0, 1));
  Jac Ja;
  Ja.row(0) = dD(2, 1) - dD(1, 2);
  Ja.row(1) = dD(0, 2) - dD(2, 0);
  Ja.row(2) = dD(1, 0) - dD(0, 1);
  const Row dtrace = dD(0, 0) + dD(1, 1) + dD(2, 2);
  const double tr = D.trace(), s = rotation_scale(tr), ds = -4.0 / (3.0 * (1.0 + tr) * (1.0 + tr));
  *t = s * a;
  *Jt = s * Ja + ds * a * dtrace;
}

}  // namespace

EnergyDerivatives energy_derivatives(const Deformation<double>& d, const Stiffness& k) {
  const double L = k.L, N = k.EA * axial_strain(d, L), T = k.GJ / L * (d.tb.x() - d.ta.x());
  const Vec3 &a = d.ta, &b = d.tb;
  return {N,
          Vec3(-T, k.EIy / L * (4 * a.y() + 2 * b.y()) + N * L * (4 * a.y() - b.y()) / 30,
               k.EIz / L * (4 * a.z() + 2 * b.z()) + N * L * (4 * a.z() - b.z()) / 30),
          Vec3(T, k.EIy / L * (2 * a.y() + 4 * b.y()) + N * L * (4 * b.y() - a.y()) / 30,
               k.EIz / L * (2 * a.z() + 4 * b.z()) + N * L * (4 * b.z() - a.z()) / 30)};
}

Vec12 energy_gradient(const Vec3& xa, const Vec3& xb, const M& Qa, const M& Qb, const Stiffness& k) {
  // The co-rotated frame F = [e1 e2 e3] and its derivatives, as in deformation().
  const Vec3 chord = xb - xa;
  const double l = chord.norm();
  const Vec3 e1 = chord / l;
  Jac JF[3];
  const M P1 = (M::Identity() - e1 * e1.transpose()) / l;
  JF[0].setZero();
  JF[0].block<3, 3>(0, 0) = -P1;
  JF[0].block<3, 3>(0, 6) = P1;
  const Vec3 p = 0.5 * (Qa.col(1) + Qb.col(1));
  Jac Jp = Jac::Zero();
  Jp.block<3, 3>(0, 3) = -0.5 * skew<double>(Qa.col(1));
  Jp.block<3, 3>(0, 9) = -0.5 * skew<double>(Qb.col(1));
  const double along = e1.dot(p);
  const Row Jalong = p.transpose() * JF[0] + e1.transpose() * Jp;
  const Vec3 r = p - along * e1;
  const Jac Jr = Jp - e1 * Jalong - along * JF[0];
  const double rn = r.norm();
  const Vec3 e2 = r / rn;
  JF[1] = (M::Identity() - e2 * e2.transpose()) / rn * Jr;
  const Vec3 e3 = e1.cross(e2);
  JF[2] = skew<double>(e1) * JF[1] - skew<double>(e2) * JF[0];
  M F;
  F << e1, e2, e3;

  Deformation<double> d{l - k.L, {}, {}, F};
  Jac Jta, Jtb;
  relative_rotation(F, JF, Qa, 3, &d.ta, &Jta);
  relative_rotation(F, JF, Qb, 9, &d.tb, &Jtb);
  const EnergyDerivatives by = energy_derivatives(d, k);
  Vec12 g = (by.by_ta.transpose() * Jta + by.by_tb.transpose() * Jtb).transpose();
  g.segment<3>(0) -= by.N * e1;
  g.segment<3>(6) += by.N * e1;
  return g;
}

}  // namespace forcegrid::corotational
