// Linear buckling against Euler: a pin-ended column and a sway portal, within 1 %.
#include "forcegrid/frame/buckling.h"

#include <gtest/gtest.h>

#include <cmath>

#include "lattice_dome.h"

namespace forcegrid {
namespace {

TEST(Buckling, PinEndedColumnBucklesAtEulersLoad) {
  const double L = 4.0, P = 10.0;
  const int n = 8;
  Section s = rhs(0.06, 0.18, 0.006);  // weak axis Iz
  FrameModel m(n + 1);
  for (int i = 0; i <= n; ++i) m.xyz[i] = Vec3(0, 0, L * i / n);
  m.sections = {s};
  for (int i = 0; i < n; ++i) m.members.push_back({i, i + 1, 0, Vec3::UnitX(), Vec3::Zero()});
  for (int d : {0, 1, 2, 5}) m.fixed[d] = 1;    // base: pinned, twist held
  for (int d : {0, 1}) m.fixed[6 * n + d] = 1;  // top: held sideways, free to shorten
  m.load(6 * n + 2) = -P;
  FrameSolution sol = solve_frame(m);
  BucklingResult b = buckling_factor(m, sol);
  ASSERT_TRUE(b.converged);
  const double euler = M_PI * M_PI * m.material.E * std::min(s.Iy, s.Iz) / (L * L);
  std::printf("[ value    ] column: lambda P = %.2f kN, Euler %.2f kN\n", b.factor * P, euler);
  EXPECT_NEAR(b.factor * P / euler, 1.0, 0.01);
}

TEST(Buckling, SwayPortalWithAStiffBeamBucklesLikeAColumnOfEffectiveLengthL) {
  // Columns fixed at the base, a beam a thousand times stiffer: the top cannot rotate but sways;
  // each column then buckles at pi^2 E I / L^2.
  const double H = 5.0, W = 6.0, P = 100.0;
  const int n = 8;
  Section col = rhs(0.1, 0.1, 0.006), beam = col;
  beam.Iy *= 1e3, beam.Iz *= 1e3, beam.A *= 1e3, beam.J *= 1e3;
  FrameModel m(2 * (n + 1) + 7);
  m.sections = {col, beam};
  for (int c = 0; c < 2; ++c)
    for (int i = 0; i <= n; ++i) {
      m.xyz[c * (n + 1) + i] = Vec3(c * W, 0, H * i / n);
      if (i < n) m.members.push_back({c * (n + 1) + i, c * (n + 1) + i + 1, 0, Vec3::UnitY(), Vec3::Zero()});
    }
  const int top0 = n, top1 = 2 * n + 1, base = 2 * (n + 1);
  int prev = top0;
  for (int k = 1; k <= 7; ++k) {  // the beam in 8 parts
    int node = k < 8 ? base + k - 1 : top1;
    m.xyz[node] = Vec3(W * k / 8, 0, H);
    m.members.push_back({prev, node, 1, Vec3::UnitY(), Vec3::Zero()});
    prev = node;
  }
  m.members.push_back({prev, top1, 1, Vec3::UnitY(), Vec3::Zero()});
  for (int d = 0; d < 6; ++d) m.fixed[d] = m.fixed[6 * (n + 1) + d] = 1;
  for (int i = 0; i < m.node_count(); ++i)
    m.fixed[6 * i + 1] = m.fixed[6 * i + 3] = m.fixed[6 * i + 5] = 1;  // in plane
  m.load(6 * top0 + 2) = -P;
  m.load(6 * top1 + 2) = -P;
  FrameSolution sol = solve_frame(m);
  BucklingResult b = buckling_factor(m, sol);
  ASSERT_TRUE(b.converged);
  const double euler = M_PI * M_PI * m.material.E * col.Iy / (H * H);
  std::printf("[ value    ] portal: lambda P = %.2f kN, pi^2 EI / L^2 = %.2f kN\n", b.factor * P, euler);
  EXPECT_NEAR(b.factor * P / euler, 1.0, 0.01);
  // The mode sways: both tops move the same way along x.
  EXPECT_GT(b.mode(6 * top0) * b.mode(6 * top1), 0.0);
}

TEST(Buckling, NoCompressionNoBuckling) {
  FrameModel m(2);
  m.xyz = {{0, 0, 0}, {0, 0, 3}};
  m.sections = {rhs(0.06, 0.18, 0.006)};
  m.members = {{0, 1, 0, Vec3::UnitX(), Vec3::Zero()}};
  for (int d = 0; d < 6; ++d) m.fixed[d] = 1;
  m.load(6 + 2) = 5.0;  // pulled
  BucklingResult b = buckling_factor(m, solve_frame(m));
  EXPECT_TRUE(std::isinf(b.factor));
}

TEST(Buckling, LoadStatesSolvedTogetherGiveWhatEachGivesAlone) {
  // buckling_factors runs the eigenproblems of several load states in lockstep, their triangular
  // solves batched; each must find what it finds alone (to the eigensolver's tolerance), and a
  // state without compression, which asks for no products, must not hold the others up.
  FrameModel m = testing::lattice_dome(10.0);
  const FrameSolution down = solve_frame(m);
  FrameModel tilted = m;
  for (int i = 0; i < m.node_count(); ++i) tilted.load(6 * i) = 0.3 * m.load(6 * i + 2) * (m.xyz[i].x() > 0);
  const FrameSolution side = solve_frame(tilted);
  FrameModel lifted = m;
  lifted.load = -m.load;  // the dome pulled up: every member that carried compression now pulls
  FrameSolution up = solve_frame(lifted);
  for (auto& f : up.members) f.N = std::abs(f.N);
  const std::vector<BucklingResult> together = buckling_factors(m, {&down, &up, &side}, 4);
  ASSERT_EQ(together.size(), 3u);
  EXPECT_TRUE(std::isinf(together[1].factor));
  for (const auto& [state, k] : {std::pair{&down, 0}, std::pair{&side, 2}}) {
    const BucklingResult alone = buckling_factor(m, *state, 4);
    const BucklingResult& b = together[k];
    ASSERT_TRUE(alone.converged && b.converged);
    ASSERT_EQ(b.factors.size(), alone.factors.size());
    for (size_t j = 0; j < b.factors.size(); ++j) EXPECT_NEAR(b.factors[j] / alone.factors[j], 1.0, 1e-9) << j;
  }
  EXPECT_NE(together[0].factor, together[2].factor);
}

}  // namespace
}  // namespace forcegrid
