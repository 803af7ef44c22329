// How the front closes a cell of the principal net (meshing/advancing_front.h, close_holes): with
// its shorter diagonal where that is within h_max; a cell whose diagonals are both longer than h_max,
// with centre_wide_holes, by a fan round one new node, every spoke within [h_min, h_max]; and, where
// its braces go afterwards (braces_any_length), on its corners whatever their distance, unless a
// corner is reflex.
#include "forcegrid/meshing/advancing_front.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "forcegrid/geometry/builtin_surfaces.h"

namespace forcegrid {
namespace {

AdvancingFrontOptions net_options() {
  AdvancingFrontOptions o;
  o.size = {2.0, 1.5, 3.0, {}};
  o.close_holes = true;
  o.max_hole_sides = 8;
  return o;
}

//! The front round a polygon of the plate, its corners counter-clockwise at (10, 10) + corners.
FrontMesh close_polygon(const std::vector<Vec2>& corners, const AdvancingFrontOptions& o) {
  const Face plate = builtin_surface("plate");
  std::vector<Vec2> uv;
  std::vector<Vec3> xyz;
  for (const Vec2& c : corners) uv.push_back(Vec2(10, 10) + c), xyz.push_back(plate.point(uv.back()));
  std::vector<FrontSegment> front;
  for (int k = 0; k < static_cast<int>(uv.size()); ++k) front.push_back({k, (k + 1) % static_cast<int>(uv.size())});
  Progress quiet;
  return advance_front(plate, uv, xyz, front, o, quiet);
}

//! The front round a rectangle of the plate, w by d metres.
FrontMesh close_rectangle(double w, double d, bool centre_wide_holes) {
  AdvancingFrontOptions o = net_options();
  o.centre_wide_holes = centre_wide_holes;
  return close_polygon({{0, 0}, {w, 0}, {w, d}, {0, d}}, o);
}

//! The longest rod of m other than the sides of the polygon of its first `sides` nodes.
double longest_rod(const FrontMesh& m, int sides = 0) {
  double longest = 0;
  for (const auto& t : m.triangles)
    for (int k = 0; k < 3; ++k) {
      const int a = std::min(t[k], t[(k + 1) % 3]), b = std::max(t[k], t[(k + 1) % 3]);
      if (b < sides && (b == a + 1 || (a == 0 && b == sides - 1))) continue;
      longest = std::max(longest, (m.xyz[a] - m.xyz[b]).norm());
    }
  return longest;
}

TEST(AdvancingFront, ACellWhoseDiagonalFitsGetsItsShorterDiagonal) {
  const FrontMesh m = close_rectangle(2.0, 1.8, true);  // diagonal 2.69 m <= h_max = 3 m
  EXPECT_EQ(m.xyz.size(), 4u) << "no node added";
  EXPECT_EQ(m.triangles.size(), 2u);
}

TEST(AdvancingFront, ACellTooWideForABraceIsClosedRoundANodeInside) {
  // 2.6 m x 2.3 m: both diagonals 3.47 m, above h_max; half of them 1.74 m, within [1.5, 3].
  const FrontMesh m = close_rectangle(2.6, 2.3, true);
  ASSERT_EQ(m.xyz.size(), 5u) << "one node inside";
  ASSERT_EQ(m.triangles.size(), 4u) << "a fan round it";
  const Vec3 centre(10 + 1.3, 10 + 1.15, 0);
  EXPECT_NEAR((m.xyz[4] - centre).norm(), 0, 1e-6) << "at the middle of a rectangle";
  double area = 0;
  for (const auto& t : m.triangles) {
    EXPECT_EQ(t[2], 4) << "every triangle has the node inside";
    for (int k = 0; k < 3; ++k) {
      const double rod = (m.xyz[t[k]] - m.xyz[t[(k + 1) % 3]]).norm();
      EXPECT_GE(rod, 1.5);
      EXPECT_LE(rod, 3.0);
    }
    const Vec3 n = (m.xyz[t[1]] - m.xyz[t[0]]).cross(m.xyz[t[2]] - m.xyz[t[0]]);
    EXPECT_GT(n.z(), 0) << "counter-clockwise, as the front makes them";
    area += 0.5 * n.norm();
  }
  EXPECT_NEAR(area, 2.6 * 2.3, 1e-9) << "the cell, no more and no less";
}

}  // namespace
}  // namespace forcegrid

namespace forcegrid {
namespace {

TEST(AdvancingFront, ACellTooWideForABraceStaysWholeWhereItsBracesGo) {
  // brace = "none": the 2.6 m x 2.3 m cell above is closed on its corners (its 3.47 m diagonal is
  // taken out afterwards), not round a node inside nor filled by the front.
  AdvancingFrontOptions o = net_options();
  o.braces_any_length = true;
  const FrontMesh m = close_polygon({{0, 0}, {2.6, 0}, {2.6, 2.3}, {0, 2.3}}, o);
  EXPECT_EQ(m.xyz.size(), 4u) << "no node added";
  EXPECT_EQ(m.triangles.size(), 2u);
  EXPECT_NEAR(longest_rod(m), std::hypot(2.6, 2.3), 1e-9) << "its diagonal, the shorter of two equal ones";
}

TEST(AdvancingFront, ACellWithANodeOnEverySideClosesOnItsEightCorners) {
  // A cell of 2.4 m x 2.2 m whose sides a division or a line ending on them cut in two: eight
  // corners, four of them straight.
  const std::vector<Vec2> corners{{0, 0}, {1.2, 0}, {2.4, 0}, {2.4, 1.1}, {2.4, 2.2}, {1.2, 2.2}, {0, 2.2}, {0, 1.1}};
  AdvancingFrontOptions o = net_options();
  const FrontMesh m = close_polygon(corners, o);
  EXPECT_EQ(m.xyz.size(), 8u) << "no node added";
  EXPECT_EQ(m.triangles.size(), 6u);
  EXPECT_LE(longest_rod(m), 3.0) << "braces within h_max";
}

TEST(AdvancingFront, AHoleWithAReflexCornerIsNotLeftWhole) {
  // An L of 4.4 m x 4.4 m, one corner of 2.2 m x 2.2 m cut out: a reflex corner of 270 degrees,
  // whose braces on its corners would be 3.1 m and longer. Left whole it would be a panel no glass
  // fits; where braces go afterwards it is closed as for braces that stay, by the front.
  const std::vector<Vec2> corners{{0, 0}, {4.4, 0}, {4.4, 2.2}, {2.2, 2.2}, {2.2, 4.4}, {0, 4.4}};
  AdvancingFrontOptions o = net_options();
  const FrontMesh kept = close_polygon(corners, o);
  o.braces_any_length = true;
  const FrontMesh m = close_polygon(corners, o);
  EXPECT_EQ(m.triangles, kept.triangles);
  EXPECT_EQ(m.xyz.size(), kept.xyz.size());
}

TEST(AdvancingFront, EachCellBesideAnotherClosesOnItsOwnCorners) {
  // Two cells of 2.0 m x 1.8 m side by side, the side between them a constraint (front on both of
  // its sides): each cell is the face to the left of its sides, whichever
  // side the front takes first, so each gets one diagonal and no node.
  const Face plate = builtin_surface("plate");
  std::vector<Vec2> uv{{10, 10}, {12, 10}, {14, 10}, {14, 11.8}, {12, 11.8}, {10, 11.8}};
  std::vector<Vec3> xyz;
  for (const Vec2& p : uv) xyz.push_back(plate.point(p));
  std::vector<FrontSegment> front;
  for (int k = 0; k < 6; ++k) front.push_back({k, (k + 1) % 6});
  front.push_back({1, 4, 10.0, 0, true});
  front.push_back({4, 1, 10.0, 0, true});
  Progress quiet;
  const FrontMesh m = advance_front(plate, uv, xyz, front, net_options(), quiet);
  EXPECT_EQ(m.xyz.size(), 6u) << "no node added";
  EXPECT_EQ(m.triangles.size(), 4u);
  EXPECT_LE(longest_rod(m), std::hypot(2.0, 1.8) + 1e-9);
}

}  // namespace
}  // namespace forcegrid
