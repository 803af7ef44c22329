// Shell benchmarks with published reference values (docs/references.md), on structured meshes.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "fem/structured_meshes.h"
#include "forcegrid/core/errors.h"

namespace forcegrid {
namespace {

//! Prints a computed benchmark value beside its reference, for the record.
void report(const char* name, double value, double reference) {
  std::printf("[ value    ] %s: %.6g (reference %.6g, error %+.2f %%)\n", name, value, reference,
              100 * (value - reference) / reference);
}

using testing::add_area_load;
using testing::grid_model;
using testing::node;

double deg(double d) { return d * M_PI / 180.0; }

// Square plate a = 1, t = 0.01, E = 1e6, nu = 0.3, uniform q = 1, 24 x 24 cells.
double plate_centre_deflection(bool clamped) {
  const int n = 24;
  ShellModel m = grid_model(n, n, [](double s, double t) { return Vec3(s, t, 0); });
  m.section = {1e6, 0.3, 0.01, 1e-3};
  add_area_load(m, Vec3(0, 0, -1));
  for (int i = 0; i <= n; ++i)
    for (int j = 0; j <= n; ++j)
      if (i == 0 || j == 0 || i == n || j == n) {
        for (Dof d : {Dof::ux, Dof::uy, Dof::uz}) m.fix(node(i, j, n), d);
        if (clamped)
          for (Dof d : {Dof::rx, Dof::ry}) m.fix(node(i, j, n), d);
      }
  ShellSolution s = solve_shell(m);
  const double D = 1e6 * std::pow(0.01, 3) / (12 * (1 - 0.09));
  double w = -s.u(6 * node(n / 2, n / 2, n) + static_cast<int>(Dof::uz)) * D;  // w D / (q a^4)
  report(clamped ? "clamped plate w D / q a^4" : "simply supported plate w D / q a^4", w, clamped ? 0.00126 : 0.00406);
  return w;
}

TEST(ShellBenchmarks, SimplySupportedSquarePlate) {
  EXPECT_NEAR(plate_centre_deflection(false), 0.00406, 0.01 * 0.00406);
}

TEST(ShellBenchmarks, ClampedSquarePlate) { EXPECT_NEAR(plate_centre_deflection(true), 0.00126, 0.01 * 0.00126); }

// Scordelis-Lo roof: R 25, L 50, t 0.25, E 4.32e8, nu 0, 40 degree half-angle, gravity 90 per unit
// area, rigid diaphragms at the ends; the whole roof, 32 x 32 cells.
TEST(ShellBenchmarks, ScordelisLoRoof) {
  const int n = 32;
  const double R = 25, L = 50;
  ShellModel m = grid_model(n, n, [&](double s, double t) {
    double a = deg(-40 + 80 * t);
    return Vec3(-L / 2 + L * s, R * std::sin(a), R * std::cos(a));
  });
  m.section = {4.32e8, 0.0, 0.25, 1e-3};
  add_area_load(m, Vec3(0, 0, -90));
  for (int j = 0; j <= n; ++j)
    for (int i : {0, n}) {
      m.fix(node(i, j, n), Dof::uy);
      m.fix(node(i, j, n), Dof::uz);
    }
  m.fix(node(n / 2, n / 2, n), Dof::ux);
  ShellSolution s = solve_shell(m);
  double w = -s.u(6 * node(n / 2, 0, n) + static_cast<int>(Dof::uz));
  report("Scordelis-Lo free-edge midside deflection", w, 0.3024);
  EXPECT_NEAR(w, 0.3024, 0.02 * 0.3024);
}

// Pinched hemisphere with an 18 degree hole: R 10, t 0.04, E 6.825e7, nu 0.3; alternating radial
// loads 2 at the equator. A quarter with symmetry planes, 32 x 32 cells; each load on a symmetry
// plane carries half.
TEST(ShellBenchmarks, PinchedHemisphere) {
  const int n = 32;
  const double R = 10;
  ShellModel m = grid_model(n, n, [&](double s, double t) {
    double phi = deg(18 + 72 * s), theta = deg(90 * t);
    return Vec3(R * std::sin(phi) * std::cos(theta), R * std::sin(phi) * std::sin(theta), R * std::cos(phi));
  });
  m.section = {6.825e7, 0.3, 0.04, 1e-3};
  for (int i = 0; i <= n; ++i) {
    for (Dof d : {Dof::uy, Dof::rx, Dof::rz}) m.fix(node(i, 0, n), d);  // plane y = 0
    for (Dof d : {Dof::ux, Dof::ry, Dof::rz}) m.fix(node(i, n, n), d);  // plane x = 0
  }
  m.fix(node(n, n / 2, n), Dof::uz);
  m.load(6 * node(n, 0, n) + static_cast<int>(Dof::ux)) = 1.0;   // outward at (R, 0, 0)
  m.load(6 * node(n, n, n) + static_cast<int>(Dof::uy)) = -1.0;  // inward at (0, R, 0)
  ShellSolution s = solve_shell(m);
  report("pinched hemisphere radial displacement", s.u(6 * node(n, 0, n) + static_cast<int>(Dof::ux)), 0.094);
  EXPECT_NEAR(s.u(6 * node(n, 0, n) + static_cast<int>(Dof::ux)), 0.094, 0.03 * 0.094);
}

// Pinched cylinder: R 300, L 600, t 3, E 3e6, nu 0.3, diaphragm ends, P = 1; an octant, 40 x 40.
TEST(ShellBenchmarks, PinchedCylinder) {
  const int n = 40;
  const double R = 300, L = 600;
  ShellModel m = grid_model(n, n, [&](double s, double t) {
    double psi = deg(90 * t);
    return Vec3(L / 2 * s, R * std::sin(psi), R * std::cos(psi));
  });
  m.section = {3e6, 0.3, 3.0, 1e-3};
  for (int k = 0; k <= n; ++k) {
    for (Dof d : {Dof::ux, Dof::ry, Dof::rz}) m.fix(node(0, k, n), d);  // mid-length plane x = 0
    for (Dof d : {Dof::uy, Dof::rx, Dof::rz}) m.fix(node(k, 0, n), d);  // plane y = 0
    for (Dof d : {Dof::uz, Dof::rx, Dof::ry}) m.fix(node(k, n, n), d);  // plane z = 0
    for (Dof d : {Dof::uy, Dof::uz, Dof::rx}) m.fix(node(n, k, n), d);  // diaphragm
  }
  m.load(6 * node(0, 0, n) + static_cast<int>(Dof::uz)) = -0.25;
  ShellSolution s = solve_shell(m);
  report("pinched cylinder deflection under the load", -s.u(6 * node(0, 0, n) + static_cast<int>(Dof::uz)), 1.8248e-5);
  EXPECT_NEAR(-s.u(6 * node(0, 0, n) + static_cast<int>(Dof::uz)), 1.8248e-5, 0.05 * 1.8248e-5);
}

// Hemispherical dome under self-weight q = 1 on vertical rollers at its base: membrane theory gives
// N_phi = -q R / (1 + cos phi), N_theta = q R (1 / (1 + cos phi) - cos phi). A quarter, 32 x 32.
TEST(ShellBenchmarks, DomeUnderSelfWeightIsAMembrane) {
  const int n = 32;
  const double R = 10;
  ShellModel m = grid_model(n, n, [&](double s, double t) {
    double phi = deg(1e-9 + 90 * s), theta = deg(90 * t);  // row 0 is (numerically) the pole
    return Vec3(R * std::sin(phi) * std::cos(theta), R * std::sin(phi) * std::sin(theta), R * std::cos(phi));
  });
  // Collapse row 0 onto one pole node: triangles with two pole corners vanish.
  for (int j = 1; j <= n; ++j) m.xyz[node(0, j, n)] = m.xyz[node(0, 0, n)];
  std::vector<std::array<int, 3>> kept;
  for (auto t : m.triangles) {
    for (int& v : t)
      if (v <= n) v = 0;
    if (t[0] != t[1] && t[1] != t[2] && t[0] != t[2]) kept.push_back(t);
  }
  m.triangles = kept;
  for (int j = 1; j <= n; ++j)
    for (int d = 0; d < 6; ++d) m.fix(node(0, j, n), Dof(d));  // unused copies of the pole
  m.section = {1e6, 0.0, 0.05, 1e-3};
  add_area_load(m, Vec3(0, 0, -1));
  for (int i = 0; i <= n; ++i) {
    for (Dof d : {Dof::uy, Dof::rx, Dof::rz}) m.fix(node(i, 0, n), d);
    for (Dof d : {Dof::ux, Dof::ry, Dof::rz}) m.fix(node(i, n, n), d);
    m.fix(node(n, i, n), Dof::uz);  // base on vertical rollers
  }
  ShellSolution s = solve_shell(m);
  double worst_n = 0, worst_angle = 0;
  for (size_t e = 0; e < m.triangles.size(); ++e) {
    const auto& t = m.triangles[e];
    Vec3 c = (m.xyz[t[0]] + m.xyz[t[1]] + m.xyz[t[2]]) / 3.0;
    double phi = std::acos(c.z() / c.norm()), theta = std::atan2(c.y(), c.x());
    if (phi < deg(20) || phi > deg(80)) continue;
    const auto& r = s.elements[e];
    Eigen::Matrix2d N;
    N << r.N(0), r.N(2), r.N(2), r.N(1);
    Vec3 e_phi(std::cos(phi) * std::cos(theta), std::cos(phi) * std::sin(theta), -std::sin(phi));
    Vec3 e_theta(-std::sin(theta), std::cos(theta), 0);
    Eigen::Vector2d a(r.frame.row(0).dot(e_phi), r.frame.row(1).dot(e_phi));
    Eigen::Vector2d b(r.frame.row(0).dot(e_theta), r.frame.row(1).dot(e_theta));
    double n_phi = a.dot(N * a) / a.squaredNorm(), n_theta = b.dot(N * b) / b.squaredNorm();
    double ref_phi = -R / (1 + std::cos(phi)), ref_theta = R * (1 / (1 + std::cos(phi)) - std::cos(phi));
    double scale = std::max(std::abs(ref_phi), std::abs(ref_theta));
    worst_n = std::max({worst_n, std::abs(n_phi - ref_phi) / std::abs(ref_phi), std::abs(n_theta - ref_theta) / scale});
    // Principal direction of the more compressive force: along the meridian.
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(N);
    Eigen::Vector2d d = eig.eigenvectors().col(0);  // smallest = N_phi (most compressive)
    double cosang = std::abs(d.dot(a.normalized()));
    worst_angle = std::max(worst_angle, std::acos(std::min(1.0, cosang)) * 180 / M_PI);
  }
  std::printf("[ value    ] dome 20-80 deg: worst N error %.2f %%, worst direction error %.2f deg\n", 100 * worst_n,
              worst_angle);
  EXPECT_LT(worst_n, 0.03);
  EXPECT_LT(worst_angle, 2.0);
}

TEST(ShellBenchmarks, InsufficientSupportsNameTheFreeMotion) {
  ShellModel m = grid_model(2, 2, [](double s, double t) { return Vec3(s, t, 0); });
  for (int j = 0; j <= 2; ++j)
    for (Dof d : {Dof::ux, Dof::uy}) m.fix(node(0, j, 2), d);  // in-plane held along one edge only
  try {
    solve_shell(m);
    FAIL() << "no error";
  } catch (const InvalidInput& e) {
    std::string what = e.what();
    EXPECT_NE(what.find("translation along z"), std::string::npos) << what;
  }
}

}  // namespace
}  // namespace forcegrid
