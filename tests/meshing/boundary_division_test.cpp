#include "forcegrid/meshing/boundary_division.h"

#include <gtest/gtest.h>

#include <algorithm>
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

TEST(BoundaryDivision, PinsSplitTheirEdgeAndNearbyPinsJoinAVertex) {
  Face f = builtin_surface("plate");
  const BoundaryEdge& e = f.loops()[0].edges[0];
  const double t_mid = e.t_start + 0.37 * (e.t_end - e.t_start);   // 7.4 m along a 20 m edge
  const double t_near = e.t_start + 0.01 * (e.t_end - e.t_start);  // 0.2 m from its first vertex
  BoundaryDivision d = divide_boundary(f, SizeField{2.0, 1.5, 3.0, {}}, {{0, 0, t_mid}, {0, 0, t_near}});
  ASSERT_EQ(d.pin_nodes.size(), 2u);
  const BoundaryNode& mid = d.nodes[d.pin_nodes[0]];
  EXPECT_TRUE(mid.pinned);
  EXPECT_LT((mid.xyz - f.edge_point(0, 0, t_mid)).norm(), 1e-9) << "the pin is a division point";
  EXPECT_TRUE(d.nodes[d.pin_nodes[1]].at_vertex) << "a pin within half a size of a vertex is that vertex";
  // The two stretches of the split edge are divided evenly on their own: 7.4 m in 4, 12.6 m in 6.
  std::vector<double> along;
  for (int i : d.loops[0])
    if (d.nodes[i].edge == 0) along.push_back((d.nodes[i].xyz - f.edge_point(0, 0, e.t_start)).norm());
  ASSERT_EQ(along.size(), 10u);
  for (int k = 0; k <= 4; ++k) EXPECT_NEAR(along[k], 7.4 * k / 4, 1e-6);
  for (int k = 1; k < 6; ++k) EXPECT_NEAR(along[4 + k], 7.4 + 12.6 * k / 6, 1e-6);
}

TEST(BoundaryDivision, APinOnBothSidesOfASeamKeepsThemIdentical) {
  Face f = builtin_surface("sun-valley");
  int a = -1, b = -1;
  const auto& edges = f.loops()[0].edges;
  for (int k = 0; k < static_cast<int>(edges.size()); ++k)
    if (edges[k].seam) (a < 0 ? a : b) = k;
  ASSERT_GE(b, 0) << "the funnel's loop walks its seam twice";
  const double t = edges[a].t_start + 0.41 * (edges[a].t_end - edges[a].t_start);
  BoundaryDivision d = divide_boundary(f, SizeField{2.0, 1.5, 3.0, {}}, {{0, a, t}, {0, b, t}});
  EXPECT_LT((d.nodes[d.pin_nodes[0]].xyz - d.nodes[d.pin_nodes[1]].xyz).norm(), 1e-9);
  std::vector<std::vector<Vec3>> sides(2);
  for (const auto& n : d.nodes)
    if (n.edge == a || n.edge == b) sides[n.edge == b].push_back(n.xyz);
  ASSERT_EQ(sides[0].size(), sides[1].size());
  auto by_z = [](const Vec3& p, const Vec3& q) { return p.z() < q.z(); };
  for (auto& s : sides) std::sort(s.begin(), s.end(), by_z);
  // Each side holds the seam's points but one end (the next edge's vertex): compare the shared ones.
  int same = 0;
  for (const Vec3& p : sides[0])
    for (const Vec3& q : sides[1]) same += (p - q).norm() < 1e-9;
  EXPECT_GE(same, static_cast<int>(sides[0].size()) - 1);
}

}  // namespace
}  // namespace forcegrid
