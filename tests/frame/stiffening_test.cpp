// Stiffening for stability on a shallow lattice dome: after the sizing for strength its critical load
// factor (two elements per rod) is below the target; the stiffening reaches it, sections only grow
// (each covers its strength section in A, Iy and Iz), every member stays within its strength, and
// it grows a minority of the members, not all alike.
#include "forcegrid/frame/stiffening.h"

#include <gtest/gtest.h>

#include <cstdio>

#include "forcegrid/frame/refine.h"
#include "lattice_dome.h"

namespace forcegrid {
namespace {

TEST(Stiffening, RaisesLambdaCrToItsTargetByGrowingTheMembersThatCarryTheModes) {
  FrameModel m = testing::lattice_dome(40.0);
  SizingOptions so;
  const LoadSet loads = own_loads(m);
  SizingResult sizing = size_members(m, so, loads);
  std::vector<int> strength;
  for (const auto& e : m.members) strength.push_back(e.section);
  const double before = refined_buckling(m, 2, 1).factor;
  StiffeningOptions o;
  o.buckling_factor_min = 1.5 * before;
  StiffeningResult r = stiffen_for_buckling(m, sizing, loads, 0, so, {}, {}, o);
  std::printf("[ value    ] lambda_cr %.3f -> %.3f (target %.3f) in %d rounds, %d of %zu members grown\n", before,
              r.buckling.factor, o.buckling_factor_min, r.rounds, r.members_stiffened, m.members.size());
  ASSERT_TRUE(r.met) << r.why;
  EXPECT_GE(r.buckling.factor, o.buckling_factor_min);
  // The analysis agrees: lambda_cr of the stiffened frame found afresh.
  EXPECT_NEAR(refined_buckling(m, 2, 1).factor, r.buckling.factor, 1e-6 * r.buckling.factor);
  for (size_t i = 0; i < m.members.size(); ++i) {
    EXPECT_TRUE(covers(m.sections[m.members[i].section], m.sections[strength[i]])) << "member " << i;
    EXPECT_LE(sizing.utilisation[i], 1.0) << "member " << i;
  }
  EXPECT_GT(r.members_stiffened, 0);
  EXPECT_LT(r.members_stiffened, static_cast<int>(m.members.size()) / 2);
}

TEST(Stiffening, SaysWhyWhenTheCatalogueHasNothingStiffer) {
  FrameModel m = testing::lattice_dome(40.0);
  m.sections = {rhs(0.04, 0.12, 0.006)};  // one section: nothing to grow into
  SizingOptions so;
  const LoadSet loads = own_loads(m);
  SizingResult sizing = size_members(m, so, loads);
  StiffeningOptions o;
  o.buckling_factor_min = 2 * refined_buckling(m, 2, 1).factor;
  StiffeningResult r = stiffen_for_buckling(m, sizing, loads, 0, so, {}, {}, o);
  EXPECT_FALSE(r.met);
  EXPECT_NE(r.why.find("no section in the catalogue"), std::string::npos) << r.why;
  EXPECT_EQ(r.members_stiffened, 0);
}

TEST(Stiffening, StartedFromAKnownStiffeningItEndsAsStartedAfresh) {
  // A stiffening for a higher target may take the last analysis of a stiffening of the same sections
  // as its first round: the sections it then chooses and the lambda_cr it reaches must be those of
  // the same stiffening made from scratch (the same analyses, made once fewer).
  FrameModel m = testing::lattice_dome(40.0);
  SizingOptions so;
  const LoadSet loads = own_loads(m);
  SizingResult sizing = size_members(m, so, loads);
  StiffeningOptions o;
  o.buckling_factor_min = 1.2 * refined_buckling(m, 2, 1).factor;
  const StiffeningResult first = stiffen_for_buckling(m, sizing, loads, 0, so, {}, {}, o);
  ASSERT_TRUE(first.met) << first.why;
  o.buckling_factor_min = 1.3 * first.buckling.factor;
  FrameModel fresh = m, reused = m;
  SizingResult fresh_sizing = sizing, reused_sizing = sizing;
  const StiffeningResult a = stiffen_for_buckling(fresh, fresh_sizing, loads, 0, so, {}, {}, o);
  const StiffeningResult b = stiffen_for_buckling(reused, reused_sizing, loads, 0, so, {}, {}, o, &first);
  std::printf("[ value    ] lambda_cr %.6f afresh, %.6f from the known analysis; %d and %d members grown\n",
              a.buckling.factor, b.buckling.factor, a.members_stiffened, b.members_stiffened);
  ASSERT_TRUE(a.met && b.met);
  EXPECT_GT(a.members_stiffened, 0);
  EXPECT_EQ(b.analyses, a.analyses - 1);
  EXPECT_NEAR(b.buckling.factor, a.buckling.factor, 1e-9 * a.buckling.factor);
  for (size_t i = 0; i < m.members.size(); ++i)
    EXPECT_EQ(reused.members[i].section, fresh.members[i].section) << "member " << i;
}

}  // namespace
}  // namespace forcegrid
