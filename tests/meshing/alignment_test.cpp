// Alignment of rods with the principal directions, against closed forms on an equilateral lattice.
#include "forcegrid/meshing/alignment.h"

#include <gtest/gtest.h>

#include <cmath>

namespace forcegrid {
namespace {

//! An equilateral triangular lattice in the plane z = 0 whose rods run at theta, theta + 60 and
//! theta + 120 degrees, and a uniform field with d1 = x, d2 = y at every lattice node.
struct Lattice {
  Grid grid;
  PrincipalDirections field;
};

Lattice lattice(double theta_deg, int n = 12) {
  Lattice l;
  const double t = theta_deg * M_PI / 180;
  const Vec3 e1(std::cos(t), std::sin(t), 0), e2(std::cos(t + M_PI / 3), std::sin(t + M_PI / 3), 0);
  for (int i = 0; i <= n; ++i)
    for (int j = 0; j <= n; ++j) l.grid.xyz.push_back(2.0 * (i * e1 + j * e2));
  auto id = [n](int i, int j) { return i * (n + 1) + j; };
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      l.grid.triangles.push_back({id(i, j), id(i + 1, j), id(i, j + 1)});
      l.grid.triangles.push_back({id(i + 1, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  rebuild_rods(l.grid);
  l.field.xyz = l.grid.xyz;
  l.field.d1.assign(l.grid.xyz.size(), Vec3::UnitX());
  l.field.d2.assign(l.grid.xyz.size(), Vec3::UnitY());
  l.field.isotropic.assign(l.grid.xyz.size(), 0);
  return l;
}

//! The rod counts of the three directions differ at the lattice's edges: the exact length-weighted
//! share of rods along the lattice direction at angle_deg.
double share_along(const Grid& g, const Vec3& e1) {
  double along = 0, total = 0;
  for (const auto& r : g.rods) {
    Vec3 d = g.xyz[r[1]] - g.xyz[r[0]];
    total += d.norm();
    if (std::abs(std::abs(d.normalized().dot(e1)) - 1) < 1e-12) along += d.norm();
  }
  return along / total;
}

double share_along(const Grid& g, double angle_deg) {
  const double t = angle_deg * M_PI / 180;
  return share_along(g, Vec3(std::cos(t), std::sin(t), 0));
}

TEST(Alignment, AnEquilateralLatticeAlongTheFieldHasOneThirdAligned) {
  Lattice l = lattice(0.0);
  AlignmentStats s = measure_alignment(l.grid, l.field);
  const double third = share_along(l.grid, 0.0);  // about 1/3 (edges aside)
  EXPECT_NEAR(third, 1.0 / 3.0, 0.02);
  EXPECT_NEAR(s.aligned_share_10deg, third, 1e-12);
  // Rods at 0 (0 deg off), 60 and 120 (30 deg off the y direction).
  EXPECT_NEAR(s.mean_alignment_deg, 30.0 * (1 - third), 1e-9);
}

TEST(Alignment, RotatedLatticesFollowTheClosedForm) {
  // At 5 deg: rods 5, 65 and 125 deg off x are 5, 25 and 35 deg from the nearer axis.
  Lattice a = lattice(5.0);
  AlignmentStats s = measure_alignment(a.grid, a.field);
  const double w5 = share_along(a.grid, 5.0), w65 = share_along(a.grid, 65.0), w125 = share_along(a.grid, 125.0);
  EXPECT_NEAR(w5 + w65 + w125, 1.0, 1e-12);
  EXPECT_NEAR(s.aligned_share_10deg, w5, 1e-12);
  EXPECT_NEAR(s.mean_alignment_deg, 5 * w5 + 25 * w65 + 35 * w125, 1e-9);
  // At 45 deg: 45, 105 and 165 deg are 45, 15 and 15 deg off: nothing within 10 deg.
  Lattice b = lattice(45.0);
  s = measure_alignment(b.grid, b.field);
  const double w45 = share_along(b.grid, 45.0);
  EXPECT_DOUBLE_EQ(s.aligned_share_10deg, 0.0);
  EXPECT_NEAR(s.mean_alignment_deg, 45 * w45 + 15 * (1 - w45), 1e-9);
}

TEST(Alignment, IsotropicSamplesAreLeftOutAndTheNormalComponentIgnored) {
  Lattice l = lattice(0.0, 4);
  for (auto& x : l.grid.xyz) x.z() = 0.3 * x.x();  // tilt the lattice about y ...
  const double along_x = share_along(l.grid, Vec3(1, 0, 0.3).normalized());
  for (auto& d : l.field.d1) d = Vec3(1, 0, 0.3).normalized();  // ... and the field with it
  l.field.xyz = l.grid.xyz;
  AlignmentStats s = measure_alignment(l.grid, l.field);
  EXPECT_NEAR(s.aligned_share_10deg, along_x, 1e-12) << "rods along d1 are aligned wherever the plane is";
  std::fill(l.field.isotropic.begin(), l.field.isotropic.end(), 1);
  s = measure_alignment(l.grid, l.field);
  EXPECT_DOUBLE_EQ(s.measured_length_m, 0.0);
  EXPECT_GT(s.isotropic_length_m, 0.0);
}

}  // namespace
}  // namespace forcegrid
