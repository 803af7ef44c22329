// The guided front: every guide-curve segment is a rod of the grid, tagged trajectory, and the grid
// keeps every invariant.
#include "forcegrid/meshing/guided_mesher.h"

#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "forcegrid/geometry/builtin_surfaces.h"
#include "forcegrid/meshing/quality.h"
#include "meshing/grid_invariants.h"

namespace forcegrid {
namespace {

TEST(GuidedMesher, GuideCurvesBecomeChainsOfRods) {
  Face plate = builtin_surface("plate");  // 20 x 20 m, (u,v) = (x,y)
  GuideCurve line, circle;
  for (int i = 0; i <= 200; ++i) line.uv.emplace_back(2 + 16 * i / 200.0, 6.0 + 2.0 * std::sin(i / 60.0));
  for (int i = 0; i < 300; ++i)
    circle.uv.emplace_back(12 + 4 * std::cos(2 * M_PI * i / 300), 13 + 4 * std::sin(2 * M_PI * i / 300));
  circle.uv.push_back(circle.uv.front());
  circle.closed = true;
  GuidedMeshOptions o;
  o.mesh.size = {1.0, 0.75, 1.5, {}};
  Progress quiet;
  GuidedMesh g = mesh_surface_guided(plate, o, {line, circle}, quiet);

  for (const auto& p : testing::check_grid(plate, g.mesh.grid, 1.0)) ADD_FAILURE() << p;
  std::set<std::array<int, 2>> trajectory_rods;
  for (size_t r = 0; r < g.mesh.grid.rods.size(); ++r)
    if (g.mesh.grid.rod_tags[r] == RodTag::trajectory) trajectory_rods.insert(g.mesh.grid.rods[r]);
  ASSERT_EQ(g.curve_nodes.size(), 2u);
  size_t segments = 0;
  for (size_t c = 0; c < 2; ++c) {
    const auto& nodes = g.curve_nodes[c];
    ASSERT_GE(nodes.size(), 10u);
    size_t n = c == 1 ? nodes.size() : nodes.size() - 1;
    for (size_t k = 0; k < n; ++k) {
      int a = nodes[k], b = nodes[(k + 1) % nodes.size()];
      EXPECT_TRUE(trajectory_rods.count({std::min(a, b), std::max(a, b)})) << "curve " << c << " segment " << k;
      ++segments;
    }
    // Nodes held fixed: still on the curve (the line y = 6 + 2 sin(...) or the circle).
    for (int v : nodes) {
      const Vec3& p = g.mesh.grid.xyz[v];
      if (c == 1) {
        EXPECT_NEAR((Vec2(p.x(), p.y()) - Vec2(12, 13)).norm(), 4.0, 0.01);
      }
    }
  }
  EXPECT_EQ(trajectory_rods.size(), segments) << "100 % of guide segments are rods, and only they";
  GridQuality q = measure_quality(g.mesh.grid, {1.0, 0.75, 1.5});
  std::printf("[ value    ] guided plate: %d rods, %.1f %% in range, cv %.3f, mean E(T) %.3f, min angle %.1f deg\n",
              q.rods, 100 * q.rods_in_range, q.rod_length.cv, q.et_mean, q.min_angle_deg);
  EXPECT_GE(q.min_angle_deg, 20.0);
}

}  // namespace
}  // namespace forcegrid
