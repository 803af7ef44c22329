#include "forcegrid/geometry/face.h"

#include <gtest/gtest.h>

#include <cmath>

#include "forcegrid/core/errors.h"
#include "forcegrid/geometry/builtin_surfaces.h"

namespace forcegrid {
namespace {

bool has_edge(const Face& f, bool degenerate, bool seam) {
  for (const auto& loop : f.loops())
    for (const auto& e : loop.edges)
      if ((degenerate && e.degenerate) || (seam && e.seam)) return true;
  return false;
}

TEST(BuiltinSurfaces, DomeMatchesTheSphericalCap) {
  Face f = builtin_surface("dome");
  // Cap of a sphere R = 20 from latitude 30 deg: area 2 pi R (R - R sin 30) = 2 pi 20 10.
  EXPECT_NEAR(f.area(), 2 * M_PI * 20 * 10, 1e-6 * f.area());
  EXPECT_TRUE(has_edge(f, true, false)) << "the pole is a degenerate edge";
  EXPECT_TRUE(has_edge(f, false, true)) << "the meridian at u = 0 is a seam";
  EXPECT_GT(f.periods().x(), 0.0);
  Box3 b = f.bounding_box();
  EXPECT_NEAR(b.max.z(), 10.0, 1e-6);
  EXPECT_NEAR(b.min.z(), 0.0, 1e-6);
}

TEST(BuiltinSurfaces, PlateIsPlanarSquare) {
  Face f = builtin_surface("plate");
  EXPECT_NEAR(f.area(), 400.0, 1e-9);
  ASSERT_EQ(f.loops().size(), 1u);
  EXPECT_EQ(f.loops()[0].edges.size(), 4u);
}

TEST(BuiltinSurfaces, CanopyHasOneHoleOfRadiusFive) {
  Face f = builtin_surface("canopy-hole");
  ASSERT_EQ(f.loops().size(), 2u);
  EXPECT_TRUE(f.loops()[0].outer);
  double hole = 0;
  for (const auto& e : f.loops()[1].edges) hole += e.length;
  // The opening is the cylinder r = 5 cut through a gently curved surface: a little longer than 2 pi 5.
  EXPECT_GT(hole, 2 * M_PI * 5);
  EXPECT_LT(hole, 1.05 * 2 * M_PI * 5);
}

TEST(BuiltinSurfaces, SunValleyHasTheSeedsDimensions) {
  Face f = builtin_surface("sun-valley");
  Box3 b = f.bounding_box();
  EXPECT_NEAR(b.max.z() - b.min.z(), 41.0, 1e-3);
  EXPECT_NEAR(b.max.x() - b.min.x(), 90.0, 0.05);
  EXPECT_NEAR(b.max.y() - b.min.y(), 70.0, 0.05);
  EXPECT_TRUE(has_edge(f, false, true));
  // Bottom ellipse 21 x 15 m: Ramanujan's perimeter.
  double a = 10.5, c = 7.5;
  double ramanujan = M_PI * (3 * (a + c) - std::sqrt((3 * a + c) * (a + 3 * c)));
  bool found = false;
  for (const auto& e : f.loops()[0].edges)
    if (std::abs(e.length - ramanujan) < 1e-3 * ramanujan) found = true;
  EXPECT_TRUE(found) << "no boundary edge has the length of the 21 x 15 m ellipse";
}

TEST(BuiltinSurfaces, UnknownNameIsInvalidInput) {
  EXPECT_THROW(builtin_surface("no-such-surface"), InvalidInput);
  EXPECT_GE(builtin_surfaces().size(), 4u);
}

TEST(Face, LoopsLeaveTheFaceOnTheirLeft) {
  for (const auto& info : builtin_surfaces()) {
    Face f = builtin_surface(info.name);
    for (size_t l = 0; l < f.loops().size(); ++l) {
      double area = 0;  // signed area of the loop in (u,v)
      std::vector<Vec2> pts;
      for (size_t k = 0; k < f.loops()[l].edges.size(); ++k) {
        const auto& e = f.loops()[l].edges[k];
        for (int i = 0; i < 50; ++i)
          pts.push_back(f.edge_uv(int(l), int(k), e.t_start + (e.t_end - e.t_start) * i / 50.0));
      }
      for (size_t i = 0; i < pts.size(); ++i) {
        const Vec2 &p = pts[i], &q = pts[(i + 1) % pts.size()];
        area += 0.5 * (p.x() * q.y() - q.x() * p.y());
      }
      if (l == 0) {
        EXPECT_GT(area, 0) << info.name;
      } else {
        EXPECT_LT(area, 0) << info.name;
      }
    }
  }
}

TEST(Face, EdgeCurvesLieOnTheSurface) {
  for (const auto& info : builtin_surfaces()) {
    Face f = builtin_surface(info.name);
    for (size_t l = 0; l < f.loops().size(); ++l)
      for (size_t k = 0; k < f.loops()[l].edges.size(); ++k) {
        const auto& e = f.loops()[l].edges[k];
        for (int i = 0; i <= 10; ++i) {
          double t = e.t_start + (e.t_end - e.t_start) * i / 10.0;
          Vec3 on_curve = f.edge_point(int(l), int(k), t);
          Vec3 on_surface = f.point(f.edge_uv(int(l), int(k), t));
          EXPECT_LT((on_curve - on_surface).norm(), 1e-4) << info.name << " loop " << l << " edge " << k;
        }
      }
  }
}

TEST(Face, ProjectFindsTheClosestPointAndWrapsAcrossTheSeam) {
  Face f = builtin_surface("dome");
  Vec2 uv(0.3, 0.9);
  Vec3 p = f.point(uv);
  Vec3 off = p + 0.5 * f.normal(uv);  // a point above the surface projects back to p
  Vec2 back = f.project(off, Vec2(0.25, 0.85));
  EXPECT_LT((f.point(back) - p).norm(), 1e-8);
  // Just past the seam from u = 0.01 towards negative u: lands near u = 2 pi.
  Vec3 q = f.point(Vec2(2 * M_PI - 0.02, 0.8));
  Vec2 w = f.project(q, Vec2(0.01, 0.8));
  EXPECT_NEAR(w.x(), 2 * M_PI - 0.02, 1e-6);
  EXPECT_LT((f.point(w) - q).norm(), 1e-8);
}

}  // namespace
}  // namespace forcegrid
