#include "forcegrid/meshing/boundary_division.h"

#include <gtest/gtest.h>

#include <cmath>

#include "forcegrid/geometry/builtin_surfaces.h"

namespace forcegrid {
namespace {

TEST(ArcLengthDivision, UniformSizeGivesEqualSegments) {
  std::vector<double> t;
  std::vector<Vec3> x;
  std::vector<double> h;
  for (int i = 0; i <= 1000; ++i) {
    double s = i / 1000.0;
    t.push_back(s);
    x.emplace_back(10.0 * s * s, 0, 0);  // non-uniform parameter: arc length 10 s^2
    h.push_back(2.0);
  }
  auto p = divide_by_arc_length(t, x, h, 5);
  ASSERT_EQ(p.size(), 6u);
  for (int i = 0; i <= 5; ++i) EXPECT_NEAR(10.0 * p[i] * p[i], 2.0 * i, 1e-3);
}

TEST(ArcLengthDivision, SegmentsFollowTheSizeField) {
  // h(x) = 1 + x on [0, 10]: the integral of dx / h is ln(1 + x); equal shares of ln 11.
  std::vector<double> t, h;
  std::vector<Vec3> x;
  for (int i = 0; i <= 20000; ++i) {
    double s = 10.0 * i / 20000.0;
    t.push_back(s);
    x.emplace_back(s, 0, 0);
    h.push_back(1 + s);
  }
  auto p = divide_by_arc_length(t, x, h, 4);
  for (int i = 0; i <= 4; ++i) EXPECT_NEAR(p[i], std::exp(std::log(11.0) * i / 4.0) - 1.0, 1e-3);
}

TEST(BoundaryDivision, PlateEdgesAreDividedIntoTargetLengths) {
  Face f = builtin_surface("plate");
  SizeField size{2.0, 1.5, 3.0, {}};
  BoundaryDivision d = divide_boundary(f, size);
  ASSERT_EQ(d.loops.size(), 1u);
  EXPECT_EQ(d.loops[0].size(), 40u);  // 80 m of boundary in 2 m segments
  const auto& loop = d.loops[0];
  for (size_t i = 0; i < loop.size(); ++i) {
    double l = (d.nodes[loop[(i + 1) % loop.size()]].xyz - d.nodes[loop[i]].xyz).norm();
    EXPECT_NEAR(l, 2.0, 1e-9);
  }
}

TEST(BoundaryDivision, PoleGetsARingOfAboutSixSegments) {
  Face f = builtin_surface("dome");
  BoundaryDivision d = divide_boundary(f, SizeField{2.0, 1.5, 3.0, {}});
  int on_pole = 0;
  for (const auto& n : d.nodes) on_pole += n.on_degenerate;
  // A ring of rods of length h at geodesic distance h around the pole: 2 pi R sin(h / R) / h.
  double expected = 2 * M_PI * 20 * std::sin(2.0 / 20) / 2.0;
  EXPECT_EQ(on_pole, static_cast<int>(std::lround(expected)));
}

}  // namespace
}  // namespace forcegrid
