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

  Vec3 ta, tb;
  Jac Jta, Jtb;
  relative_rotation(F, JF, Qa, 3, &ta, &Jta);
  relative_rotation(F, JF, Qb, 9, &tb, &Jtb);

  // The energy's derivatives by the deformational quantities (strain_energy).
  const double L = k.L;
  auto plane = [](double a, double b) { return (2 * a * a - a * b + 2 * b * b) / 30; };
  const double N = k.EA * ((l - L) / L + plane(ta.y(), tb.y()) + plane(ta.z(), tb.z()));
  const double GJt = k.GJ / L * (tb.x() - ta.x());
  const Vec3 ga(-GJt, N * L * (4 * ta.y() - tb.y()) / 30 + k.EIy / L * (4 * ta.y() + 2 * tb.y()),
                N * L * (4 * ta.z() - tb.z()) / 30 + k.EIz / L * (4 * ta.z() + 2 * tb.z()));
  const Vec3 gb(GJt, N * L * (4 * tb.y() - ta.y()) / 30 + k.EIy / L * (2 * ta.y() + 4 * tb.y()),
                N * L * (4 * tb.z() - ta.z()) / 30 + k.EIz / L * (2 * ta.z() + 4 * tb.z()));
  Vec12 g = (ga.transpose() * Jta + gb.transpose() * Jtb).transpose();
  g.segment<3>(0) -= N * e1;
  g.segment<3>(6) += N * e1;
  return g;
}

}  // namespace forcegrid::corotational
