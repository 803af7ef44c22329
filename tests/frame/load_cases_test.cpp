// Load cases and combinations on a frame: the analyses of all combinations from one factorisation
// equal each combination analysed on its own (superposition, 1e-9), and the envelope sizing gives
// each member the section its own governing combination needs.
#include "forcegrid/frame/load_cases.h"

#include <gtest/gtest.h>

#include "forcegrid/frame/sizing.h"
#include "lattice_dome.h"

namespace forcegrid {
namespace {

//! The lattice dome's loads as three cases: every inner node down, a horizontal line load on the
//! members of the half x < 0, and nodal forces on the half x > 0.
LoadSet three_cases(const FrameModel& m) {
  LoadSet s;
  const Eigen::VectorXd none = Eigen::VectorXd::Zero(6 * m.node_count());
  s.cases.push_back({"down", m.load, {}});
  LoadCase side{"side", none, std::vector<Vec3>(m.members.size(), Vec3::Zero())};
  for (size_t i = 0; i < m.members.size(); ++i)
    if (m.xyz[m.members[i].a].x() + m.xyz[m.members[i].b].x() < 0) side.member_load[i] = Vec3(3.0, 1.0, 0.5);
  s.cases.push_back(side);
  LoadCase half{"half", none, {}};
  for (int j = 0; j < m.node_count(); ++j)
    if (m.xyz[j].x() > 0 && !m.fixed[6 * j]) half.nodal.segment<3>(6 * j) = Vec3(0, 2.0, -25.0);
  s.cases.push_back(half);
  s.combinations = {{"A", true, {1.35, 1.5, 0.0}, 1.35},
                    {"B", true, {1.0, 0.0, 1.5}, 1.0},
                    {"C", false, {1.0, 0.6, 0.7}, 1.0},
                    {"empty", true, {0.0, 0.0, 0.0}, 0.0}};
  return s;
}

TEST(LoadCases, EveryCombinationFromOneFactorisationEqualsItsOwnAnalysis) {
  FrameModel m = testing::lattice_dome(30.0);
  for (size_t i = 0; i < m.members.size(); ++i) m.members[i].section = static_cast<int>(i % 5);
  const LoadSet s = three_cases(m);
  const double weight = 77.0;  // steel [kN/m^3]
  const std::vector<FrameSolution> all = solve_combinations(m, s, weight);
  ASSERT_EQ(all.size(), s.combinations.size());
  for (size_t c = 0; c < s.combinations.size(); ++c) {
    FrameModel own = m;
    apply_combination(own, s, static_cast<int>(c), weight);
    const FrameSolution direct = solve_frame(own);
    const double scale = std::max(1e-30, direct.u.cwiseAbs().maxCoeff());
    EXPECT_LE((all[c].u - direct.u).cwiseAbs().maxCoeff(), 1e-9 * scale) << s.combinations[c].name;
    EXPECT_LE((all[c].reactions - direct.reactions).cwiseAbs().maxCoeff(),
              1e-9 * std::max(1e-30, direct.reactions.cwiseAbs().maxCoeff()))
        << s.combinations[c].name;
    double force = 1e-30;
    for (const MemberForces& f : direct.members) force = std::max({force, std::abs(f.N), f.My_max, f.Mz_max});
    for (size_t i = 0; i < m.members.size(); ++i) {
      EXPECT_NEAR(all[c].members[i].N, direct.members[i].N, 1e-9 * force);
      EXPECT_NEAR(all[c].members[i].My_max, direct.members[i].My_max, 1e-9 * force);
      EXPECT_NEAR(all[c].members[i].Mz_max, direct.members[i].Mz_max, 1e-9 * force);
    }
    EXPECT_NEAR(all[c].external_work, direct.external_work, 1e-9 * std::max(1e-30, std::abs(direct.external_work)));
  }
  // The combination of nothing moves nothing.
  EXPECT_EQ(all.back().u.cwiseAbs().maxCoeff(), 0.0);
}

//! Two separate cantilevers, 3 m tall, fixed at their feet, each in one member.
FrameModel two_cantilevers() {
  FrameModel m(4);
  m.xyz = {Vec3(0, 0, 0), Vec3(0, 0, 3), Vec3(5, 0, 0), Vec3(5, 0, 3)};
  m.sections = default_rhs_catalogue();
  m.members = {{0, 1, 0, Vec3::UnitX(), Vec3::Zero()}, {2, 3, 0, Vec3::UnitX(), Vec3::Zero()}};
  for (int d = 0; d < 6; ++d) m.fixed[d] = m.fixed[12 + d] = 1;
  return m;
}

TEST(LoadCases, EachMemberTakesTheSectionItsOwnGoverningCombinationNeeds) {
  // Combination "left" pushes the first cantilever's top sideways, "right" the second's three times
  // as hard: sized for both, each member ends at the section that its own combination alone gives.
  FrameModel m = two_cantilevers();
  LoadSet s;
  const Eigen::VectorXd none = Eigen::VectorXd::Zero(24);
  Eigen::VectorXd left = none, right = none;
  left.segment<3>(6) = Vec3(0, 6.0, -40.0);
  right.segment<3>(18) = Vec3(0, 18.0, -40.0);
  s.cases = {{"left", left, {}}, {"right", right, {}}};
  s.combinations = {{"left", true, {1.5, 0.0}, 1.0}, {"right", true, {0.0, 1.5}, 1.0}};
  SizingOptions so;
  so.member_weight = 77.0;
  auto alone = [&](int c) {
    FrameModel own = m;
    LoadSet one = s;
    one.combinations = {s.combinations[c]};
    size_members(own, so, one);
    return std::array<int, 2>{own.members[0].section, own.members[1].section};
  };
  const std::array<int, 2> by_left = alone(0), by_right = alone(1);
  const SizingResult r = size_members(m, so, s);
  ASSERT_TRUE(r.converged);
  EXPECT_EQ(m.members[0].section, by_left[0]);
  EXPECT_EQ(m.members[1].section, by_right[1]);
  EXPECT_NE(m.sections[by_left[0]].name, m.sections[by_right[1]].name) << "the two need different sections";
  EXPECT_EQ(r.governing[0], 0);
  EXPECT_EQ(r.governing[1], 1);
  for (int i = 0; i < 2; ++i) {
    EXPECT_LE(r.utilisation[i], 1.0);
    // No lighter section of the catalogue carries the member's governing combination.
    const double L = 3.0;
    for (size_t k = 0; k < m.sections.size(); ++k) {
      if (m.sections[k].A >= m.sections[m.members[i].section].A) continue;
      EXPECT_GT(utilisation(m.sections[k], r.combinations[r.governing[i]].members[i], m.material.E, L, so), 1.0)
          << m.sections[k].name;
    }
  }
}

}  // namespace
}  // namespace forcegrid
