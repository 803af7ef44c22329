// How the front closes a cell of the principal net (meshing/advancing_front.h, close_holes): with
// its shorter diagonal where that is within h_max; a cell whose diagonals are both longer than h_max,
// with centre_wide_holes, by a fan round one new node, every spoke within [h_min, h_max].
#include "forcegrid/meshing/advancing_front.h"

#include <gtest/gtest.h>

#include "forcegrid/geometry/builtin_surfaces.h"

namespace forcegrid {
namespace {

//! The front round a rectangle of the plate, counter-clockwise from (x0, y0), w by d metres.
FrontMesh close_rectangle(double w, double d, bool centre_wide_holes) {
  const Face plate = builtin_surface("plate");
  const double x0 = 10, y0 = 10;
  std::vector<Vec2> uv{{x0, y0}, {x0 + w, y0}, {x0 + w, y0 + d}, {x0, y0 + d}};
  std::vector<Vec3> xyz;
  for (const Vec2& p : uv) xyz.push_back(plate.point(p));
  std::vector<FrontSegment> front;
  for (int k = 0; k < 4; ++k) front.push_back({k, (k + 1) % 4});
  AdvancingFrontOptions o;
  o.size = {2.0, 1.5, 3.0, {}};
  o.close_holes = true;
  o.centre_wide_holes = centre_wide_holes;
  Progress quiet;
  return advance_front(plate, uv, xyz, front, o, quiet);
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
