#include "forcegrid/fem/shell_element.h"

#include <gtest/gtest.h>

#include <cmath>

namespace forcegrid {
namespace {

// A general triangle, tilted out of every coordinate plane.
std::array<Vec3, 3> tilted() {
  Eigen::Matrix3d Q = (Eigen::AngleAxisd(0.4, Vec3(1, 2, 3).normalized())).toRotationMatrix();
  return {Q * Vec3(0.1, 0.2, 0), Q * Vec3(1.3, 0.1, 0), Q * Vec3(0.5, 0.9, 0)};
}

TEST(ShellElement, RigidBodyMotionsStoreNoEnergy) {
  auto x = tilted();
  ShellSection s{2.1e8, 0.3, 0.05, 1e-3};
  Mat18 K = shell_stiffness(x, s);
  for (int mode = 0; mode < 6; ++mode) {
    Vec18 u = Vec18::Zero();
    Vec3 axis = Vec3::Unit(mode % 3);
    for (int i = 0; i < 3; ++i) {
      if (mode < 3)
        u.segment<3>(6 * i) = axis;
      else {
        u.segment<3>(6 * i) = axis.cross(x[i]);
        u.segment<3>(6 * i + 3) = axis;
      }
    }
    EXPECT_LT((K * u).norm(), 1e-9 * K.norm()) << "rigid mode " << mode;
  }
  EXPECT_LT((K - K.transpose()).norm(), 1e-12 * K.norm());
}

TEST(ShellElement, HasExactlySixZeroEnergyModes) {
  Mat18 K = shell_stiffness(tilted(), ShellSection{2.1e8, 0.3, 0.05, 1e-3});
  Eigen::SelfAdjointEigenSolver<Mat18> eig(K);
  int zero = 0;
  for (int i = 0; i < 18; ++i) zero += eig.eigenvalues()(i) < 1e-10 * eig.eigenvalues().maxCoeff();
  EXPECT_EQ(zero, 6);
}

TEST(ShellElement, ReproducesAConstantMembraneState) {
  // u = eps_xx x + (gamma / 2) y, v = eps_yy y + (gamma / 2) x in the element's own plane; rotations
  // the field's (zero) rotation: N = t D (eps_xx, eps_yy, gamma) exactly.
  std::array<Vec3, 3> x = {Vec3(0, 0, 0), Vec3(2, 0, 0), Vec3(0.7, 1.5, 0)};
  ShellSection s{1000.0, 0.25, 0.2, 1e-3};
  const double exx = 1e-3, eyy = -4e-4, gxy = 6e-4;
  Vec18 u = Vec18::Zero();
  for (int i = 0; i < 3; ++i) {
    u(6 * i) = exx * x[i].x() + 0.5 * gxy * x[i].y();
    u(6 * i + 1) = eyy * x[i].y() + 0.5 * gxy * x[i].x();
  }
  ShellResultants r = shell_resultants(x, s, u);
  const double c = s.E * s.thickness / (1 - s.nu * s.nu);
  EXPECT_NEAR(r.N(0), c * (exx + s.nu * eyy), 1e-12);
  EXPECT_NEAR(r.N(1), c * (eyy + s.nu * exx), 1e-12);
  EXPECT_NEAR(r.N(2), c * (1 - s.nu) / 2 * gxy, 1e-12);
  EXPECT_NEAR(r.M.norm(), 0.0, 1e-12);
  // And the element is in equilibrium with its own state: K u gives no net force.
  Vec18 f = shell_stiffness(x, s) * u;
  EXPECT_NEAR((f.segment<3>(0) + f.segment<3>(6) + f.segment<3>(12)).norm(), 0.0, 1e-9);
}

TEST(ShellElement, ReproducesAConstantCurvature) {
  // w = (kx x^2 + ky y^2 + kxy x y) / 2: rx = dw/dy, ry = -dw/dx; M = D (kx, ky, kxy) exactly.
  std::array<Vec3, 3> x = {Vec3(0, 0, 0), Vec3(2, 0, 0), Vec3(0.7, 1.5, 0)};
  ShellSection s{1000.0, 0.3, 0.2, 1e-3};
  const double kx = 0.02, ky = -0.01, kxy = 0.015;
  Vec18 u = Vec18::Zero();
  for (int i = 0; i < 3; ++i) {
    double X = x[i].x(), Y = x[i].y();
    u(6 * i + 2) = 0.5 * (kx * X * X + ky * Y * Y + kxy * X * Y);
    u(6 * i + 3) = ky * Y + 0.5 * kxy * X;
    u(6 * i + 4) = -(kx * X + 0.5 * kxy * Y);
  }
  ShellResultants r = shell_resultants(x, s, u);
  const double D = s.E * std::pow(s.thickness, 3) / (12 * (1 - s.nu * s.nu));
  EXPECT_NEAR(r.M(0), D * (kx + s.nu * ky), 1e-12);
  EXPECT_NEAR(r.M(1), D * (ky + s.nu * kx), 1e-12);
  EXPECT_NEAR(r.M(2), D * (1 - s.nu) / 2 * kxy, 1e-12);
}

}  // namespace
}  // namespace forcegrid
