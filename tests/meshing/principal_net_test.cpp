// The cells of a braced principal net (meshing/principal_net.h, net_cells): clusters of triangles
// joined across braces, outlined by net rods, with no node inside and no reflex corner.
#include "forcegrid/meshing/principal_net.h"

#include <gtest/gtest.h>

namespace forcegrid {
namespace {

//! A flat grid in the plane z = 0 of the given corners and triangles (counter-clockwise), its rods
//! rebuilt: the outline is boundary, the rods inside braces.
Grid flat_grid(const std::vector<Vec2>& corners, const std::vector<std::array<int, 3>>& triangles) {
  Grid g;
  for (const Vec2& c : corners) g.xyz.emplace_back(c.x(), c.y(), 0.0), g.uv.push_back(c);
  g.triangles = triangles;
  rebuild_rods(g);
  return g;
}

TEST(NetCells, ABracedRectangleIsOneCell) {
  const Grid g = flat_grid({{0, 0}, {2, 0}, {2, 1.8}, {0, 1.8}}, {{0, 1, 2}, {0, 2, 3}});
  const NetCells cells = net_cells(g);
  ASSERT_EQ(cells.cells.size(), 1u);
  EXPECT_EQ(cells.cells[0].size(), 4u);
  EXPECT_EQ(cells.other_triangles, 0);
}

TEST(NetCells, AnEightCornerCellWithStraightCornersIsOneCell) {
  // The sides cut in two by nodes on them: corners of 180 degrees, still one cell.
  const Grid g = flat_grid({{0, 0}, {1.2, 0}, {2.4, 0}, {2.4, 1.1}, {2.4, 2.2}, {1.2, 2.2}, {0, 2.2}, {0, 1.1}},
                           {{0, 1, 7}, {1, 2, 3}, {1, 3, 5}, {3, 4, 5}, {5, 6, 7}, {1, 5, 7}});
  const NetCells cells = net_cells(g);
  ASSERT_EQ(cells.cells.size(), 1u);
  EXPECT_EQ(cells.cells[0].size(), 8u);
  EXPECT_EQ(cell_corners(g, cells.cells[0], node_normals(g)), 4) << "a quad with nodes on its sides";
}

TEST(NetCells, AClusterWithAReflexCornerIsNoCell) {
  // An L: its corner at (2, 2) is 270 degrees inside, no panel for flat glass; its triangles count
  // as the front's fill.
  const Grid g =
      flat_grid({{0, 0}, {4, 0}, {4, 2}, {2, 2}, {2, 4}, {0, 4}}, {{0, 1, 2}, {0, 2, 3}, {0, 3, 5}, {3, 4, 5}});
  const NetCells cells = net_cells(g);
  EXPECT_TRUE(cells.cells.empty());
  EXPECT_EQ(cells.other_triangles, 4);
}

}  // namespace
}  // namespace forcegrid
