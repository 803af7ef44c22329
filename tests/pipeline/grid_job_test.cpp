// The trajectory-guided grid of the Sun Valley from its project file : rods in the
// band, uniform lengths, good triangles, every trajectory segment a rod, the rods along the
// trajectories aligned with the field, and the grid valid by every invariant.
#include "forcegrid/pipeline/grid_job.h"

#include <gtest/gtest.h>

#include <set>

#include "forcegrid/geometry/builtin_surfaces.h"
#include "forcegrid/io/project_file.h"
#include "forcegrid/pipeline/mesh_job.h"
#include "meshing/grid_invariants.h"

namespace forcegrid {
namespace {

double distance_to_polyline(const Vec3& p, const std::vector<Vec3>& line) {
  double best = 1e300;
  for (size_t i = 1; i < line.size(); ++i)
    best = std::min(best, testing::point_segment_distance(p, line[i - 1], line[i]));
  return best;
}

TEST(GridJob, ARodShorterThanHalfOfHMinIsWarnedOfWithItsPlace) {
  // The 20 m plate in three triangles, one of whose rods is 0.3 m long (h_min 1.5 m): the warning
  // names how many, how short and where (its middle), and both causes it can have.
  const Face plate = builtin_surface("plate");
  Grid g;
  g.uv = {{0, 0}, {20, 0}, {20, 20}, {0, 20}, {0.3, 0}};
  for (const Vec2& p : g.uv) g.xyz.push_back(plate.point(p));
  g.triangles = {{0, 4, 3}, {4, 1, 2}, {4, 2, 3}};
  rebuild_rods(g);
  Progress quiet;
  const Coverage c = check_grid(plate, g, {2.0, 1.5, 3.0}, quiet);
  EXPECT_TRUE(c.area_ok());
  ASSERT_EQ(quiet.warnings().size(), 1u);
  EXPECT_EQ(quiet.warnings()[0],
            "1 rod(s) of the grid are shorter than half of h_min = 1.5 m (the shortest 0.3 m, at (0.150, 0.000, "
            "0.000)): a detail "
            "of the face smaller than the grid, or guide lines that meet closer than it");
}

TEST(GridJob, SunValleyMeetsTheGuidedGridBar) {
  Project p = read_project(std::string(FORCEGRID_SOURCE_DIR) + "/examples/sun_valley.toml");
  Face face = builtin_surface("sun-valley");
  Progress quiet;
  GridRun r = grid_project(p, face, quiet);
  const Grid& g = r.guided.mesh.grid;
  for (const auto& problem : testing::check_grid(face, g, p.grid.h)) ADD_FAILURE() << problem;

  const GridQuality& q = r.quality;
  std::printf(
      "[ value    ] Sun Valley guided: %d rods, %.2f %% in range, cv %.4f, mean E(T) %.4f, min angle %.1f deg, "
      "aligned %.1f %%, mean %.1f deg, %zu chains\n",
      q.rods, 100 * q.rods_in_range, q.rod_length.cv, q.et_mean, q.min_angle_deg, 100 * r.alignment.aligned_share_10deg,
      r.alignment.mean_alignment_deg, r.guided.curve_nodes.size());
  EXPECT_GE(q.rods_in_range, 0.99);
  EXPECT_LE(q.rod_length.cv, 0.08);
  EXPECT_LE(q.et_mean, 1.05);
  EXPECT_GE(q.min_angle_deg, 25.0);

  // 100 % of trajectory segments are rods, tagged trajectory, and no other rod is.
  std::set<std::array<int, 2>> tagged, segments;
  for (size_t i = 0; i < g.rods.size(); ++i)
    if (g.rod_tags[i] == RodTag::trajectory) tagged.insert(g.rods[i]);
  for (const auto& c : r.guided.curve_nodes)
    for (size_t k = 0; k + 1 < c.size(); ++k) segments.insert({std::min(c[k], c[k + 1]), std::max(c[k], c[k + 1])});
  ASSERT_GE(segments.size(), 100u) << "the trajectories guide a good part of the grid";
  EXPECT_EQ(tagged, segments);

  // The chains lie on the traced trajectories (nodes held fixed by the optimisation); an end carried
  // onto the boundary moves there from within 0.6 h of it ...
  const std::vector<std::uint8_t> on_boundary = boundary_nodes(g);
  for (const auto& c : r.guided.curve_nodes)
    for (int v : c) {
      double d = 1e300;
      for (const auto& curve : r.trace.curves) d = std::min(d, distance_to_polyline(g.xyz[v], curve.xyz));
      EXPECT_LT(d, on_boundary[v] ? 0.6 * p.grid.h : 0.02)
          << "chain node " << v << " is " << d << " m off every trajectory";
    }
  // ... so the trajectory rods follow the field: within 10 degrees but for a few kinks.
  Grid along;
  along.xyz = g.xyz;
  along.rods.assign(segments.begin(), segments.end());
  AlignmentStats a = measure_alignment(along, principal_directions(r.trace.analysis));
  EXPECT_GE(a.aligned_share_10deg, 0.95);
  // The optimisation improved E(T).
  EXPECT_LT(r.guided.mesh.optimization.et_total_after, r.guided.mesh.optimization.et_total_before);
}

}  // namespace
}  // namespace forcegrid
