#include "forcegrid/core/grid.h"

#include <gtest/gtest.h>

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

}  // namespace
}  // namespace forcegrid
