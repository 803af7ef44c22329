#include "forcegrid/fem/shell_element.h"

#include <cmath>

namespace forcegrid {
namespace {

using Mat9 = Eigen::Matrix<double, 9, 9>;
using Mat3x12 = Eigen::Matrix<double, 3, 12>;
using Mat12x9 = Eigen::Matrix<double, 12, 9>;

//! The triangle in its own plane: corner coordinates (x_i, y_i), area, and the derivatives of the
//! area coordinates dL_i/dx = b_i / 2A, dL_i/dy = c_i / 2A.
struct Plane {
  std::array<Eigen::Vector2d, 3> p;
  double area = 0;
  std::array<double, 3> b{}, c{};
};

Plane flatten(const std::array<Vec3, 3>& x, const Eigen::Matrix3d& R) {
  Plane t;
  for (int i = 0; i < 3; ++i) {
    Vec3 local = R * (x[i] - x[0]);
    t.p[i] = {local.x(), local.y()};
  }
  for (int i = 0; i < 3; ++i) {
    int j = (i + 1) % 3, k = (i + 2) % 3;
    t.b[i] = t.p[j].y() - t.p[k].y();
    t.c[i] = t.p[k].x() - t.p[j].x();
  }
  t.area = 0.5 * (t.b[0] * t.c[1] - t.b[1] * t.c[0]);
  return t;
}

//! Derivatives of the six quadratic shape functions (corners 1-3, mid-sides 12, 23, 31) at area
//! coordinates L: rows d/dx and d/dy.
Eigen::Matrix<double, 2, 6> quadratic_gradients(const Plane& t, const std::array<double, 3>& L) {
  Eigen::Matrix<double, 2, 6> g;
  const double inv = 1.0 / (2.0 * t.area);
  std::array<Eigen::Vector2d, 3> dL;
  for (int i = 0; i < 3; ++i) dL[i] = {t.b[i] * inv, t.c[i] * inv};
  for (int i = 0; i < 3; ++i) g.col(i) = (4.0 * L[i] - 1.0) * dL[i];
  for (int m = 0; m < 3; ++m) {
    int i = m, j = (m + 1) % 3;  // mid-side m between corners i and j
    g.col(3 + m) = 4.0 * (L[i] * dL[j] + L[j] * dL[i]);
  }
  return g;
}

//! Strain of a quadratic vector field (f_x, f_y) at the six nodes (12 values, node by node):
//! (df_x/dx, df_y/dy, df_x/dy + df_y/dx).
Mat3x12 field_strain(const Eigen::Matrix<double, 2, 6>& g) {
  Mat3x12 B = Mat3x12::Zero();
  for (int n = 0; n < 6; ++n) {
    B(0, 2 * n) = g(0, n);
    B(1, 2 * n + 1) = g(1, n);
    B(2, 2 * n) = g(1, n);
    B(2, 2 * n + 1) = g(0, n);
  }
  return B;
}

//! Allman: six-node displacements from corner (u, v, rz); mid-side of edge i-j with length L and
//! outward normal n: (u_i + u_j) / 2 + L / 8 (rz_j - rz_i) n.
Mat12x9 allman_map(const Plane& t) {
  Mat12x9 T = Mat12x9::Zero();
  for (int i = 0; i < 3; ++i) {
    T(2 * i, 3 * i) = 1;
    T(2 * i + 1, 3 * i + 1) = 1;
  }
  for (int m = 0; m < 3; ++m) {
    int i = m, j = (m + 1) % 3;
    Eigen::Vector2d e = t.p[j] - t.p[i];
    Eigen::Vector2d Ln(e.y(), -e.x());  // L times the outward normal of a counter-clockwise triangle
    int r = 2 * (3 + m);
    for (int k : {i, j}) {
      T(r, 3 * k) = 0.5;
      T(r + 1, 3 * k + 1) = 0.5;
    }
    T(r, 3 * j + 2) += Ln.x() / 8;
    T(r, 3 * i + 2) -= Ln.x() / 8;
    T(r + 1, 3 * j + 2) += Ln.y() / 8;
    T(r + 1, 3 * i + 2) -= Ln.y() / 8;
  }
  return T;
}

//! DKT: six-node slope field beta = grad w from corner (w, rx, ry). At corners beta = (-ry, rx)
//! (Kirchhoff); at mid-sides the tangential slope is that of the cubic w along the edge and the
//! normal slope varies linearly.
Mat12x9 dkt_map(const Plane& t) {
  Mat12x9 T = Mat12x9::Zero();
  // Corner slope as a row over the 9 freedoms: beta_x = -ry, beta_y = rx.
  auto corner = [](int i, int comp) {
    Eigen::Matrix<double, 1, 9> row = Eigen::Matrix<double, 1, 9>::Zero();
    if (comp == 0)
      row(3 * i + 2) = -1;
    else
      row(3 * i + 1) = 1;
    return row;
  };
  for (int i = 0; i < 3; ++i) {
    T.row(2 * i) = corner(i, 0);
    T.row(2 * i + 1) = corner(i, 1);
  }
  for (int m = 0; m < 3; ++m) {
    int i = m, j = (m + 1) % 3;
    Eigen::Vector2d e = t.p[j] - t.p[i];
    double L = e.norm();
    Eigen::Vector2d s = e / L, n(s.y(), -s.x());
    Eigen::Matrix<double, 1, 9> bs = Eigen::Matrix<double, 1, 9>::Zero(), bn = bs;
    bs(3 * j) += 1.5 / L;
    bs(3 * i) -= 1.5 / L;
    for (int k : {i, j}) {
      bs -= 0.25 * (s.x() * corner(k, 0) + s.y() * corner(k, 1));
      bn += 0.5 * (n.x() * corner(k, 0) + n.y() * corner(k, 1));
    }
    T.row(2 * (3 + m)) = bs * s.x() + bn * n.x();
    T.row(2 * (3 + m) + 1) = bs * s.y() + bn * n.y();
  }
  return T;
}

Eigen::Matrix3d plane_stress(double E, double nu) {
  Eigen::Matrix3d D;
  D << 1, nu, 0, nu, 1, 0, 0, 0, (1 - nu) / 2;
  return D * (E / (1 - nu * nu));
}

constexpr std::array<std::array<double, 3>, 3> kGauss = {
    {{2. / 3, 1. / 6, 1. / 6}, {1. / 6, 2. / 3, 1. / 6}, {1. / 6, 1. / 6, 2. / 3}}};

// Positions of (u, v, rz) and (w, rx, ry) of node i among the 18 local freedoms.
int membrane_dof(int k) { return 6 * (k / 3) + (k % 3 == 2 ? 5 : k % 3); }
int bending_dof(int k) { return 6 * (k / 3) + 2 + k % 3; }

}  // namespace

Eigen::Matrix3d triangle_frame(const std::array<Vec3, 3>& x) {
  Vec3 e1 = (x[1] - x[0]).normalized();
  Vec3 e3 = (x[1] - x[0]).cross(x[2] - x[0]).normalized();
  Vec3 e2 = e3.cross(e1);
  Eigen::Matrix3d R;
  R.row(0) = e1;
  R.row(1) = e2;
  R.row(2) = e3;
  return R;
}

Mat18 shell_stiffness(const std::array<Vec3, 3>& x, const ShellSection& s) {
  const Eigen::Matrix3d R = triangle_frame(x);
  const Plane t = flatten(x, R);
  const Eigen::Matrix3d Dm = plane_stress(s.E, s.nu) * s.thickness;
  const Eigen::Matrix3d Db = plane_stress(s.E, s.nu) * (s.thickness * s.thickness * s.thickness / 12.0);
  const Mat12x9 Tm = allman_map(t), Tb = dkt_map(t);

  Mat9 Km = Mat9::Zero(), Kb = Mat9::Zero();
  for (const auto& L : kGauss) {
    Mat3x12 B = field_strain(quadratic_gradients(t, L));
    Eigen::Matrix<double, 3, 9> Bm = B * Tm, Bb = B * Tb;
    Km += Bm.transpose() * Dm * Bm * (t.area / 3.0);
    Kb += Bb.transpose() * Db * Bb * (t.area / 3.0);
  }
  // Drilling penalty: each corner rotation against the continuum rotation (dv/dx - du/dy) / 2
  // at the centroid.
  Eigen::Matrix<double, 2, 6> g0 = quadratic_gradients(t, {1. / 3, 1. / 3, 1. / 3});
  Eigen::Matrix<double, 1, 12> curl = Eigen::Matrix<double, 1, 12>::Zero();
  for (int n = 0; n < 6; ++n) {
    curl(2 * n + 1) = 0.5 * g0(0, n);
    curl(2 * n) = -0.5 * g0(1, n);
  }
  Eigen::Matrix<double, 1, 9> omega = curl * Tm;
  const double k = s.drilling_factor * s.E * s.thickness * t.area;
  for (int i = 0; i < 3; ++i) {
    Eigen::Matrix<double, 1, 9> d = -omega;
    d(3 * i + 2) += 1.0;
    Km += (k / 3.0) * d.transpose() * d;
  }

  Mat18 K = Mat18::Zero();
  for (int a = 0; a < 9; ++a)
    for (int b = 0; b < 9; ++b) {
      K(membrane_dof(a), membrane_dof(b)) += Km(a, b);
      K(bending_dof(a), bending_dof(b)) += Kb(a, b);
    }
  // Local = R * global for both translations and rotations of each node.
  Mat18 T = Mat18::Zero();
  for (int blk = 0; blk < 6; ++blk) T.block<3, 3>(3 * blk, 3 * blk) = R;
  return T.transpose() * K * T;
}

ShellResultants shell_resultants(const std::array<Vec3, 3>& x, const ShellSection& s, const Vec18& u) {
  ShellResultants r;
  r.frame = triangle_frame(x);
  const Plane t = flatten(x, r.frame);
  Vec18 local;
  for (int blk = 0; blk < 6; ++blk) local.segment<3>(3 * blk) = r.frame * u.segment<3>(3 * blk);
  Eigen::Matrix<double, 9, 1> qm, qb;
  for (int k = 0; k < 9; ++k) {
    qm(k) = local(membrane_dof(k));
    qb(k) = local(bending_dof(k));
  }
  Mat3x12 B = field_strain(quadratic_gradients(t, {1. / 3, 1. / 3, 1. / 3}));
  r.N = plane_stress(s.E, s.nu) * s.thickness * (B * allman_map(t) * qm);
  r.M = plane_stress(s.E, s.nu) * (std::pow(s.thickness, 3) / 12.0) * (B * dkt_map(t) * qb);
  return r;
}

}  // namespace forcegrid
