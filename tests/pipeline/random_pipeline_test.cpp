// Property test of the whole pipeline on a subset of the generated faces: shell analysis,
// trajectories, trajectory-guided grid and the frame's analysis and sizing finish on each, the grid
// keeps every invariant, and the sized frame is in equilibrium with finite forces.
#include <gtest/gtest.h>

#include <cmath>

#include "forcegrid/pipeline/grid_job.h"
#include "meshing/grid_invariants.h"
#include "quadgrid/quad_invariants.h"
#include "support/random_faces.h"

namespace forcegrid {
namespace {

// Every 7th of the mesher's 200 faces (seeds 1, 8, ..., 162): 24 faces, 4 of each of the generator's
// 6 kinds, in 2 shards.
constexpr int kShards = 2, kFacesPerShard = 12, kStride = 7;
// A chord of a trajectory (a quarter of h long) may deviate from the field this much at most: the
// 24 faces give 21 deg at most (a loft of ellipses, where the field turns within an element).
constexpr double kMaxFieldDeviationDeg = 25;

//! A project a user would write for any face: fixed along every boundary loop, self-weight and snow.
Project project_for(const Face& face, double h) {
  Project p;
  p.grid = {h, 0.75 * h, 1.5 * h, {}};
  SupportSpec fixed;
  for (size_t l = 0; l < face.loops().size(); ++l) fixed.select.loops.push_back(static_cast<int>(l));
  fixed.select.describe = "every boundary loop";
  p.supports.push_back(fixed);
  LoadSpec dead, snow;
  dead.name = "dead", dead.type = LoadType::self_weight, dead.value = 1.0;
  snow.name = "snow", snow.type = LoadType::snow, snow.value = 0.8;
  p.loads = {dead, snow};
  // Four trajectories across the face's size or so, not hundreds on a small face.
  const Box3 box = face.bounding_box();
  p.trajectory_spacing = std::max(8 * h, (box.max - box.min).norm() / 4);
  return p;
}

class RandomPipeline : public ::testing::TestWithParam<int> {};

//! Runs check(face, h, project) on each face of a shard (rods of twice the mesher test's length: grids
//! of a few thousand rods, as a roof has), which returns the problems it found; each problem and any
//! exception fails the test, and no face may fail.
template <class Check>
void on_each_face(int shard, Check&& check) {
  int failures = 0;
  for (int k = 0; k < kFacesPerShard; ++k) {
    const std::uint64_t seed = 1 + kStride * (shard * kFacesPerShard + k);
    testing::RandomFace rf = testing::random_face(seed);
    const double h = 2 * rf.size;
    try {
      const std::vector<std::string> problems = check(rf, h, project_for(rf.face, h));
      for (const auto& problem : problems) ADD_FAILURE() << rf.description << ": " << problem;
      failures += !problems.empty();
    } catch (const std::exception& e) {
      ADD_FAILURE() << rf.description << ": threw " << e.what();
      ++failures;
    }
  }
  EXPECT_EQ(failures, 0);
}

TEST_P(RandomPipeline, FinishesWithAValidGridAndAFrameInEquilibrium) {
  on_each_face(GetParam(), [](const testing::RandomFace& rf, double h, const Project& p) {
    Progress quiet;
    GridRun r = grid_project(p, rf.face, quiet);
    const SurfaceMesh& mesh = r.guided.mesh;
    auto problems = testing::check_grid(rf.face, mesh.grid, h);
    FrameRun f = frame_project(p, mesh.grid);
    if (!(std::isfinite(f.sized.max_utilisation) && std::isfinite(f.sized.compliance_knm) &&
          f.sized.compliance_knm > 0))
      problems.push_back("frame figures not finite and positive: compliance " + std::to_string(f.sized.compliance_knm) +
                         ", utilisation " + std::to_string(f.sized.max_utilisation));
    if (f.model.members.size() != mesh.grid.rods.size() || f.sizing.utilisation.size() != mesh.grid.rods.size())
      problems.push_back("not every rod is a sized member");
    // Reactions balance the panels' loads and the steel's weight.
    Vec3 applied = Vec3::Zero(), reactions = Vec3::Zero();
    for (int i = 0; i < f.model.node_count(); ++i) {
      applied += f.model.load.segment<3>(6 * i);
      reactions += f.sizing.solution.reactions.segment<3>(6 * i);
    }
    for (const auto& m : f.model.members) applied += m.load * (f.model.xyz[m.b] - f.model.xyz[m.a]).norm();
    if (!((reactions + applied).norm() <= 1e-8 * applied.norm()))
      problems.push_back("reactions do not balance the loads: " + std::to_string((reactions + applied).norm()) + " kN");
    // Trajectories follow the field and never fold (near a pole the mapping through (u,v) could).
    double turn = 0, deviation = 0;
    for (const SurfaceCurve& c : r.trace.curves) {
      turn = std::max(turn, c.max_turn_deg);
      deviation = std::max(deviation, c.max_field_deviation_deg);
    }
    if (turn > 30) problems.push_back("a trajectory turns by " + std::to_string(turn) + " deg between chords");
    if (deviation > kMaxFieldDeviationDeg)
      problems.push_back("a trajectory deviates from the field by " + std::to_string(deviation) + " deg");
    std::printf(
        "[ value    ] %s, rods %.3g m: %zu rods, %zu chains, %zu FE nodes, lambda_cr %.3g, "
        "trajectories turn %.1f deg and deviate %.1f deg at most\n",
        rf.description.c_str(), h, mesh.grid.rods.size(), r.guided.curve_nodes.size(),
        r.trace.analysis.model.xyz.size(), f.buckling.factor, turn, deviation);
    return problems;
  });
}

// The principal layout on the same faces: the net of both families, filled and braced, keeps every
// invariant wherever its lines run (poles, seams, holes, free edges, isotropic points); unbraced
// (brace = "none", its cells panels) so do its panels. (All 200 generated faces at this size and the
// 50 with a pole at 1.5, 2 and 2.5 times their size gave valid unbraced nets, 2026-12-18.)
TEST_P(RandomPipeline, PrincipalLayoutGivesAValidGrid) {
  on_each_face(GetParam(), [](const testing::RandomFace& rf, double h, Project p) {
    p.layout = GridLayout::principal;
    Progress quiet;
    GridRun r = grid_project(p, rf.face, quiet);
    std::printf("[ value    ] %s principal, rods %.3g m: %zu rods, aligned %.1f %%, min angle %.1f deg\n",
                rf.description.c_str(), h, r.guided.mesh.grid.rods.size(), 100 * r.alignment.aligned_share_10deg,
                r.quality.min_angle_deg);
    std::vector<std::string> problems = testing::check_grid(rf.face, r.guided.mesh.grid, h);
    p.brace = Bracing::none;
    const GridRun none = grid_project(p, rf.face, quiet);
    for (auto& problem : testing::check_quad_grid(rf.face, none.guided.mesh.grid, h))
      problems.push_back("unbraced: " + problem);
    return problems;
  });
}

INSTANTIATE_TEST_SUITE_P(Shards, RandomPipeline, ::testing::Range(0, kShards));

// Surfaces of revolution closed by a pole, which the shards above sample at one size: the principal
// layout at rods of 1.5, 2 and 2.5 times the face's size on the 50 generated faces with a pole among
// seeds 3 to 297 (every 6th seed) failed on 13 of these 14 (a triangle facing against the surface, or a front that
// could not close) while (u,v) alone judged the front near the pole, where one triangle spans a wide
// range of u; on seed 15 at 1.5 the check itself failed (a triangle's centre projected onto the pole,
// which has no normal). The last three, seed 69 at 2 (a front that could not close), 159 at 2.5 (a fold at
// the pole) and 231 at 2.5 (a triangle negative in (u,v)), needed the front's recovery: the patch round a
// stall or a fold taken out and meshed again (docs/meshing.md). All 150 give valid grids now.
TEST(RandomPipeline, PrincipalLayoutStaysValidAtPoles) {
  const std::vector<std::pair<std::uint64_t, double>> cases = {
      {15, 1.5},  {21, 2.0},  {39, 2.5},  {63, 1.5},  {81, 2.5},  {87, 1.5}, {87, 2.0},  {93, 1.5}, {135, 2.0},
      {183, 1.5}, {219, 2.5}, {249, 2.0}, {273, 1.5}, {291, 1.5}, {69, 2.0}, {159, 2.5}, {231, 2.5}};
  for (const auto& [seed, factor] : cases) {
    const testing::RandomFace rf = testing::random_face(seed);
    ASSERT_NE(rf.description.find("with a pole"), std::string::npos) << rf.description;
    const double h = factor * rf.size;
    Project p = project_for(rf.face, h);
    p.layout = GridLayout::principal;
    Progress quiet;
    try {
      GridRun r = grid_project(p, rf.face, quiet);
      for (const auto& problem : testing::check_grid(rf.face, r.guided.mesh.grid, h))
        ADD_FAILURE() << rf.description << ", rods " << h << " m: " << problem;
    } catch (const std::exception& e) {
      ADD_FAILURE() << rf.description << ", rods " << h << " m: threw " << e.what();
    }
  }
}

}  // namespace
}  // namespace forcegrid
