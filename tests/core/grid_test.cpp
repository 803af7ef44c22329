#include "forcegrid/core/grid.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace forcegrid {
namespace {

// Two triangles sharing the diagonal of the unit square.
Grid unit_square() {
  Grid g;
  g.xyz = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  g.triangles = {{0, 1, 2}, {0, 2, 3}};
  rebuild_rods(g);
  return g;
}

TEST(Grid, RodsAreTheUniqueEdgesTaggedByTriangleCount) {
  Grid g = unit_square();
  ASSERT_EQ(g.rods.size(), 5u);
  int interior = 0;
  for (size_t i = 0; i < g.rods.size(); ++i) {
    EXPECT_LT(g.rods[i][0], g.rods[i][1]);
    if (g.rod_tags[i] == RodTag::interior) {
      ++interior;
      EXPECT_EQ(g.rods[i], (std::array<int, 2>{0, 2}));
    }
  }
  EXPECT_EQ(interior, 1);
}

TEST(Grid, RebuildKeepsTrajectoryTags) {
  Grid g = unit_square();
  for (size_t i = 0; i < g.rods.size(); ++i)
    if (g.rods[i] == std::array<int, 2>{0, 2}) g.rod_tags[i] = RodTag::trajectory;
  rebuild_rods(g);
  for (size_t i = 0; i < g.rods.size(); ++i)
    if (g.rods[i] == std::array<int, 2>{0, 2}) {
      EXPECT_EQ(g.rod_tags[i], RodTag::trajectory);
    }
}

TEST(Grid, ValenceBoundaryAndArea) {
  Grid g = unit_square();
  EXPECT_EQ(node_valence(g), (std::vector<int>{3, 2, 3, 2}));
  auto b = boundary_nodes(g);
  for (auto f : b) EXPECT_EQ(f, 1);
  EXPECT_DOUBLE_EQ(surface_area(g), 1.0);
}

TEST(Grid, APanelWithNodesOnItsSidesIsCutIntoTrianglesNoneFlat) {
  // A panel of an unbraced principal net on a generated loft (seed 197): 2.4 m x 3 m, a node on
  // each long side where a line meets it, nearly straight there (0.05 degrees). Ear clipping left
  // one of those nodes to its last triangle, flat, whose long side was then a diagonal twice over.
  Grid g;
  g.xyz = {{-11.3840, 2.1429, 0.0},     {-11.6892, -0.2198, 0.0},   {-11.6878, -0.2198, 1.5211},
           {-11.6763, -0.2192, 3.0421}, {-11.3855, 2.1172, 3.0567}, {-11.3870, 2.1408, 1.5284}};
  g.polygons = {{0, 1, 2, 3, 4, 5}};
  rebuild_rods(g);
  const auto triangles = panel_triangles(g);
  ASSERT_EQ(triangles.size(), 4u);
  Vec3 newell = Vec3::Zero();
  for (int k = 0; k < 6; ++k) newell += g.xyz[k].cross(g.xyz[(k + 1) % 6]);
  double area = 0;
  for (const auto& t : triangles) {
    const Vec3 n = (g.xyz[t[1]] - g.xyz[t[0]]).cross(g.xyz[t[2]] - g.xyz[t[0]]);
    EXPECT_GT(n.dot(newell), 0) << "facing as the panel";
    double smallest = M_PI;
    for (int k = 0; k < 3; ++k) {
      const Vec3 u = g.xyz[t[(k + 1) % 3]] - g.xyz[t[k]], w = g.xyz[t[(k + 2) % 3]] - g.xyz[t[k]];
      smallest = std::min(smallest, std::acos(u.normalized().dot(w.normalized())));
    }
    EXPECT_GT(smallest * 180 / M_PI, 20.0) << "no flat triangle";
    area += 0.5 * n.norm();
  }
  EXPECT_NEAR(area, 0.5 * newell.norm(), 1e-3 * area) << "the panel, no more and no less";
}

}  // namespace
}  // namespace forcegrid
