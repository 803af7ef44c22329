#include "forcegrid/meshing/quality.h"

#include <gtest/gtest.h>

#include <cmath>

namespace forcegrid {
namespace {

TEST(ElementQuality, EquilateralTriangleOfTargetSizeIsOne) {
  const double h = 2.0;
  Vec3 a(0, 0, 0), b(h, 0, 0), c(h / 2, h * std::sqrt(3.0) / 2, 0);
  EXPECT_NEAR(element_quality(a, b, c, h), 1.0, 1e-14);
  EXPECT_NEAR(min_angle(a, b, c), M_PI / 3, 1e-14);
}

TEST(ElementQuality, RightIsoscelesTriangleMatchesEquation6) {
  // Legs h, hypotenuse sqrt(2) h, area h^2 / 2:
  // E = sqrt(3)/36 (2 + sqrt 2)^2 h^2 / (h^2 / 2) + (sqrt 2 + 1/sqrt 2 - 2).
  const double h = 1.7;
  const double expected =
      std::sqrt(3.0) / 18.0 * std::pow(2 + std::sqrt(2.0), 2) + (std::sqrt(2.0) + 1 / std::sqrt(2.0) - 2);
  EXPECT_NEAR(element_quality({0, 0, 0}, {h, 0, 0}, {0, 0, h}, h), expected, 1e-12);
  EXPECT_NEAR(expected, 1.2430, 1e-4);
}

TEST(ElementQuality, DegenerateTriangleIsInfinite) {
  EXPECT_TRUE(std::isinf(element_quality({0, 0, 0}, {1, 0, 0}, {2, 0, 0}, 1.0)));
}

TEST(GridQuality, RegularHexagonalPatch) {
  // Six equilateral triangles of side 2 around one node: valence 6, equal rods.
  Grid g;
  g.xyz.push_back(Vec3::Zero());
  for (int k = 0; k < 6; ++k) g.xyz.emplace_back(2 * std::cos(k * M_PI / 3), 2 * std::sin(k * M_PI / 3), 0);
  for (int k = 0; k < 6; ++k) g.triangles.push_back({0, 1 + k, 1 + (k + 1) % 6});
  rebuild_rods(g);
  GridQuality q = measure_quality(g, {2.0, 1.5, 3.0});
  EXPECT_EQ(q.nodes, 7);
  EXPECT_EQ(q.rods, 12);
  EXPECT_EQ(q.triangles, 6);
  EXPECT_NEAR(q.rod_length.mean, 2.0, 1e-12);
  EXPECT_NEAR(q.rod_length.cv, 0.0, 1e-7);
  EXPECT_DOUBLE_EQ(q.rods_in_range, 1.0);
  EXPECT_NEAR(q.et_mean, 1.0, 1e-12);
  EXPECT_NEAR(q.min_angle_deg, 60.0, 1e-9);
  EXPECT_EQ(q.interior_nodes, 1);
  EXPECT_DOUBLE_EQ(q.irregular_valence_share, 0.0);
  EXPECT_NEAR(q.area_m2, 6 * std::sqrt(3.0), 1e-12);
}

TEST(GridQuality, CountsRodsOutsideTheBand) {
  Grid g;
  g.xyz = {{0, 0, 0}, {1, 0, 0}, {0, 4, 0}};  // rods 1, 4 and sqrt(17): only none in [1.5, 3]
  g.triangles = {{0, 1, 2}};
  rebuild_rods(g);
  GridQuality q = measure_quality(g, {2.0, 1.5, 3.0});
  EXPECT_DOUBLE_EQ(q.rods_in_range, 0.0);
  EXPECT_NEAR(q.rod_length.min, 1.0, 1e-12);
  EXPECT_NEAR(q.rod_length.max, std::sqrt(17.0), 1e-12);
}

}  // namespace
}  // namespace forcegrid
