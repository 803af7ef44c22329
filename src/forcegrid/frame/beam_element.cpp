#include "forcegrid/frame/beam_element.h"

#include <cmath>

namespace forcegrid {

Eigen::Matrix3d member_axes(const Vec3& a, const Vec3& b, const Vec3& y_hint) {
  Vec3 x = (b - a).normalized();
  Vec3 y = y_hint - y_hint.dot(x) * x;
  if (y.norm() < 1e-6 * std::max(1.0, y_hint.norm())) {  // hint along the member: take a global axis
    Vec3 alt = std::abs(x.z()) < 0.9 ? Vec3::UnitZ() : Vec3::UnitX();
    y = alt - alt.dot(x) * x;
  }
  y.normalize();
  Eigen::Matrix3d R;
  R.row(0) = x;
  R.row(1) = y;
  R.row(2) = x.cross(y);
  return R;
}

Mat12 beam_stiffness_local(const Section& s, const BeamMaterial& m, double L) {
  Mat12 k = Mat12::Zero();
  const double ea = m.E * s.A / L, gj = m.G * s.J / L;
  k(0, 0) = k(6, 6) = ea;
  k(0, 6) = k(6, 0) = -ea;
  k(3, 3) = k(9, 9) = gj;
  k(3, 9) = k(9, 3) = -gj;
  // Bending in the x-y plane (v, theta_z) with Iz; in the x-z plane (w, theta_y) with Iy.
  auto bend = [&](int v1, int r1, int v2, int r2, double EI, double sign) {
    const double a = 12 * EI / (L * L * L), b = 6 * EI / (L * L) * sign, c = 4 * EI / L, d = 2 * EI / L;
    k(v1, v1) = k(v2, v2) = a;
    k(v1, v2) = k(v2, v1) = -a;
    k(v1, r1) = k(r1, v1) = k(v1, r2) = k(r2, v1) = b;
    k(v2, r1) = k(r1, v2) = k(v2, r2) = k(r2, v2) = -b;
    k(r1, r1) = k(r2, r2) = c;
    k(r1, r2) = k(r2, r1) = d;
  };
  bend(1, 5, 7, 11, m.E * s.Iz, 1.0);
  bend(2, 4, 8, 10, m.E * s.Iy, -1.0);
  return k;
}

Mat12 beam_geometric_stiffness_local(const Section& s, double N, double L) {
  Mat12 g = Mat12::Zero();
  const double p = N / L;
  g(0, 0) = g(6, 6) = p;
  g(0, 6) = g(6, 0) = -p;
  auto bend = [&](int v1, int r1, int v2, int r2, double sign) {
    g(v1, v1) = g(v2, v2) = 1.2 * p;
    g(v1, v2) = g(v2, v1) = -1.2 * p;
    const double b = p * L / 10 * sign;
    g(v1, r1) = g(r1, v1) = g(v1, r2) = g(r2, v1) = b;
    g(v2, r1) = g(r1, v2) = g(v2, r2) = g(r2, v2) = -b;
    g(r1, r1) = g(r2, r2) = p * 2 * L * L / 15;
    g(r1, r2) = g(r2, r1) = -p * L * L / 30;
  };
  bend(1, 5, 7, 11, 1.0);
  bend(2, 4, 8, 10, -1.0);
  const double t = p * (s.Iy + s.Iz) / s.A;  // the polar radius of gyration
  g(3, 3) = g(9, 9) = t;
  g(3, 9) = g(9, 3) = -t;
  return g;
}

Mat12 beam_rotation(const Eigen::Matrix3d& axes) {
  Mat12 T = Mat12::Zero();
  for (int k = 0; k < 4; ++k) T.block<3, 3>(3 * k, 3 * k) = axes;
  return T;
}

Vec12 uniform_load_local(const Vec3& q, double L) {
  Vec12 f = Vec12::Zero();
  f(0) = f(6) = q.x() * L / 2;
  f(1) = f(7) = q.y() * L / 2;
  f(5) = q.y() * L * L / 12;
  f(11) = -q.y() * L * L / 12;
  f(2) = f(8) = q.z() * L / 2;
  f(4) = -q.z() * L * L / 12;
  f(10) = q.z() * L * L / 12;
  return f;
}

}  // namespace forcegrid
