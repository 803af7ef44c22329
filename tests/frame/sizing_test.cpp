// Fully stressed design: every member that some section can carry ends at u <= 1 with the lightest
// such section; the column curve follows EN 1993-1-1.
#include "forcegrid/frame/sizing.h"

#include <gtest/gtest.h>

#include <cmath>

namespace forcegrid {
namespace {

TEST(Sizing, ColumnCurveMatchesEurocodeValues) {
  // EN 1993-1-1 figure 6.4 values at relative slenderness 1.0: curve c (alpha 0.49) 0.5399,
  // curve b (0.34) 0.5970; at 2.0 curve c 0.1962; chi = 1 up to 0.2.
  Section s = rhs(0.1, 0.1, 0.006);
  SizingOptions o;
  const double E = 2.06e8, i = std::sqrt(s.Iz / s.A), lambda1 = M_PI * std::sqrt(E / o.yield_strength);
  EXPECT_NEAR(column_curve(s, E, 1.0 * lambda1 * i, o), 0.5399, 1e-4);
  EXPECT_NEAR(column_curve(s, E, 2.0 * lambda1 * i, o), 0.1962, 1e-4);
  EXPECT_DOUBLE_EQ(column_curve(s, E, 0.1 * lambda1 * i, o), 1.0);
  o.imperfection = 0.34;
  EXPECT_NEAR(column_curve(s, E, 1.0 * lambda1 * i, o), 0.5970, 1e-4);
}

TEST(Sizing, EveryCarriableMemberEndsAtTheLightestSectionWithUAtMostOne) {
  // A fan of cantilevers of rising load, one beyond every section: sizes spread over the catalogue.
  FrameModel m;
  const int count = 8;
  m.resize(2 * count);
  m.sections = default_rhs_catalogue();
  for (int i = 0; i < count; ++i) {
    m.xyz[2 * i] = Vec3(0, 3.0 * i, 0);
    m.xyz[2 * i + 1] = Vec3(2.5, 3.0 * i, 0.3);
    m.members.push_back({2 * i, 2 * i + 1, 0, Vec3::UnitY(), Vec3::Zero()});
    for (int d = 0; d < 6; ++d) m.fixed[12 * i + d] = 1;
    m.load(6 * (2 * i + 1) + 2) = -(3.0 + 6.5 * i);  // 3 to 48.5 kN at a 2.5 m arm: up to 121 kN m
    m.load(6 * (2 * i + 1) + 0) = -5.0 * i;          // and some compression
  }
  SizingOptions o;
  SizingResult r = size_members(m, o);
  EXPECT_TRUE(r.converged);
  int failing = 0;
  for (int i = 0; i < count; ++i) {
    const double L = (m.xyz[2 * i + 1] - m.xyz[2 * i]).norm();
    const Section& s = m.sections[m.members[i].section];
    if (r.failing[i]) {
      ++failing;
      EXPECT_GT(r.utilisation[i], 1.0);
      continue;
    }
    EXPECT_LE(r.utilisation[i], 1.0) << "member " << i;
    // Lightest: every lighter section of the catalogue fails under the same forces (statically
    // determinate cantilevers: forces do not depend on the section).
    for (const Section& lighter : m.sections) {
      if (lighter.A >= s.A) continue;
      EXPECT_GT(utilisation(lighter, r.solution.members[i], m.material.E, L, o), 1.0) << lighter.name;
    }
  }
  EXPECT_GE(failing, 1);
  EXPECT_LE(failing, 2);
}

}  // namespace
}  // namespace forcegrid
