// Trajectories of analytic tensor fields: lines, circles, spacing and every stop condition.
#include "forcegrid/trajectories/trace.h"
#include "forcegrid/trajectories/singular_points.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "fem/structured_meshes.h"
#include "forcegrid/geometry/builtin_surfaces.h"
#include "forcegrid/trajectories/on_surface.h"

namespace forcegrid {
namespace {

// A structured triangulation and a tensor given as a function of position.
TensorField field(int n, int m, const std::function<Vec3(double, double)>& point,
                  const std::function<Eigen::Matrix3d(const Vec3&)>& tensor) {
  ShellModel g = testing::grid_model(n, m, point);
  TensorField f;
  f.xyz = g.xyz;
  f.triangles = g.triangles;
  for (const auto& p : f.xyz) f.N.push_back(tensor(p));
  f.build_neighbours();
  return f;
}

Eigen::Matrix3d along(const Vec3& a, double na, const Vec3& b, double nb) {
  return na * a * a.transpose() + nb * b * b.transpose();
}

TensorField uniform_plane() {
  return field(
      40, 40, [](double s, double t) { return Vec3(20 * s, 20 * t, 0); },
      [](const Vec3&) { return along(Vec3::UnitX(), 2.0, Vec3::UnitY(), 1.0); });
}

TEST(Trace, UniformFieldGivesStraightLinesToTheBoundary) {
  TensorField f = uniform_plane();
  TraceOptions o;
  o.family = Family::n1;
  o.step = 0.2;
  Trajectory c = trace_from(f, Vec3(10, 7.3, 0), o, {});
  EXPECT_NEAR(c.length(), 20.0, 0.01);
  for (const auto& p : c.xyz) EXPECT_NEAR(p.y(), 7.3, 1e-9);
  EXPECT_EQ(c.stop_start, StopReason::boundary);
  EXPECT_EQ(c.stop_end, StopReason::boundary);
  o.family = Family::n2;  // the other family runs along y
  Trajectory d = trace_from(f, Vec3(10, 7.3, 0), o, {});
  for (const auto& p : d.xyz) EXPECT_NEAR(p.x(), 10.0, 1e-9);
}

// Sphere R = 10, latitudes 10-80 deg from the pole, all the way round (seam stitched): a field
// with the larger force along the hoops.
TensorField dome_field(double hoop, double meridian) {
  const int n = 28, m = 96;
  TensorField f = field(
      n, m,
      [](double s, double t) {
        double phi = (10 + 70 * s) * M_PI / 180, th = 2 * M_PI * t;
        return Vec3(10 * std::sin(phi) * std::cos(th), 10 * std::sin(phi) * std::sin(th), 10 * std::cos(phi));
      },
      [&](const Vec3& p) {
        Vec3 h = Vec3::UnitZ().cross(p).normalized(), r = p.normalized(), mer = h.cross(r);
        return along(h, hoop, mer, meridian);
      });
  // Stitch the seam: column m is column 0.
  for (auto& t : f.triangles)
    for (int& v : t)
      if (v % (m + 1) == m) v -= m;
  f.build_neighbours();
  return f;
}

//! The end point of c where it stopped for reason r (its last point if the walk forward did).
bool stopped_for(const Trajectory& c, StopReason r, Vec3* where = nullptr) {
  if (c.stop_end == r) {
    if (where) *where = c.xyz.back();
    return true;
  }
  if (c.stop_start == r) {
    if (where) *where = c.xyz.front();
    return true;
  }
  return false;
}

double angle_deg(const Vec3& a, const Vec3& b) {
  return std::acos(std::min(1.0, std::abs(a.normalized().dot(b.normalized())))) * 180 / M_PI;
}

//! Angle between a chord of the curve and a direction, both seen in the sphere's tangent plane at
//! the chord's midpoint (the facets tilt chords out of it by up to half a facet angle).
double tangent_angle_deg(const Vec3& chord, const Vec3& mid, const Vec3& dir) {
  Vec3 n = mid.normalized();
  return angle_deg(chord - chord.dot(n) * n, dir - dir.dot(n) * n);
}

TEST(Trace, HoopFieldOnADomeGivesClosedParallels) {
  TensorField f = dome_field(2.0, 1.0);
  TraceOptions o;
  o.family = Family::n1;
  o.step = 0.15;
  Vec3 seed(10 * std::sin(M_PI / 4), 0.3, 10 * std::cos(M_PI / 4));
  Trajectory c = trace_from(f, seed, o, {});
  ASSERT_TRUE(c.closed) << to_string(c.stop_start) << " " << to_string(c.stop_end) << " length " << c.length();
  double worst = 0;
  for (size_t i = 1; i < c.xyz.size(); ++i) {
    Vec3 mid = 0.5 * (c.xyz[i] + c.xyz[i - 1]);
    Vec3 hoop = Vec3::UnitZ().cross(mid);
    if ((c.xyz[i] - c.xyz[i - 1]).norm() > 1e-6) {
      double a = tangent_angle_deg(c.xyz[i] - c.xyz[i - 1], mid, hoop);
      worst = std::max(worst, a);
    }
  }
  std::printf("[ value    ] parallel: length %.3f (2 pi r sin 45 = %.3f), worst tangent error %.3f deg\n", c.length(),
              2 * M_PI * 10 * std::sin(M_PI / 4), worst);
  EXPECT_LT(worst, 1.0);
  EXPECT_NEAR(c.length(), 2 * M_PI * 10 * std::sin(M_PI / 4), 0.01 * c.length());
  o.family = Family::n2;  // meridians: from boundary to boundary
  Trajectory m = trace_from(f, seed, o, {});
  EXPECT_FALSE(m.closed);
  double worst_m = 0;
  for (size_t i = 1; i < m.xyz.size(); ++i) {
    Vec3 mid = 0.5 * (m.xyz[i] + m.xyz[i - 1]);
    Vec3 hoop = Vec3::UnitZ().cross(mid).normalized();
    Vec3 meridian = hoop.cross(mid.normalized());
    if ((m.xyz[i] - m.xyz[i - 1]).norm() > 1e-6)
      worst_m = std::max(worst_m, tangent_angle_deg(m.xyz[i] - m.xyz[i - 1], mid, meridian));
  }
  EXPECT_LT(worst_m, 1.0);
}

TEST(Trace, AutomaticSeedingKeepsTheSpacing) {
  TensorField f = uniform_plane();
  TraceOptions o;
  o.family = Family::n1;
  o.spacing = 3.0;
  o.step = 0.2;
  auto curves = trace_family(f, o);
  ASSERT_GE(curves.size(), 5u);
  std::vector<double> ys;
  for (const auto& c : curves) ys.push_back(c.xyz.front().y());
  std::sort(ys.begin(), ys.end());
  for (size_t i = 1; i < ys.size(); ++i) {
    EXPECT_GE(ys[i] - ys[i - 1], 0.8 * o.spacing);
    EXPECT_LE(ys[i] - ys[i - 1], 1.2 * o.spacing);
  }
  auto again = trace_family(f, o);  // run to run identical
  ASSERT_EQ(again.size(), curves.size());
  for (size_t i = 0; i < curves.size(); ++i) EXPECT_EQ(again[i].xyz, curves[i].xyz);
}

TEST(Trace, StopsWhereTheDirectionTurnsSharply) {
  TensorField f = field(
      40, 40, [](double s, double t) { return Vec3(20 * s, 20 * t, 0); },
      [](const Vec3& p) {
        return p.x() < 10 ? along(Vec3::UnitX(), 2, Vec3::UnitY(), 1) : along(Vec3::UnitY(), 2, Vec3::UnitX(), 1);
      });
  TraceOptions o;
  o.family = Family::n1;
  o.step = 0.2;
  Trajectory c = trace_from(f, Vec3(4, 7.3, 0), o, {});
  Vec3 at;
  ASSERT_TRUE(stopped_for(c, StopReason::sharp_turn, &at)) << to_string(c.stop_start) << " " << to_string(c.stop_end);
  EXPECT_NEAR(at.x(), 10.0, 0.6);
}

TEST(Trace, StopsAtAnIsotropicRegion) {
  TensorField f = field(
      40, 40, [](double s, double t) { return Vec3(20 * s, 20 * t, 0); },
      [](const Vec3& p) {
        return p.x() < 12 ? along(Vec3::UnitX(), 2, Vec3::UnitY(), 1) : Eigen::Matrix3d(Eigen::Matrix3d::Identity());
      });
  TraceOptions o;
  o.family = Family::n1;
  o.step = 0.2;
  Trajectory c = trace_from(f, Vec3(4, 7.3, 0), o, {});
  Vec3 at;
  ASSERT_TRUE(stopped_for(c, StopReason::isotropic, &at)) << to_string(c.stop_start) << " " << to_string(c.stop_end);
  EXPECT_NEAR(at.x(), 11.5, 0.6);
}

TEST(Trace, StopsWhenItEntersAnElementItCrossedBefore) {
  // A field whose lines spiral slowly inward (0.3 deg off the hoops) on an annulus: after one turn
  // the curve runs through elements it already crossed.
  TensorField f = field(
      16, 120,
      [](double s, double t) {
        double r = 3 + 5 * s, th = 2 * M_PI * t;
        return Vec3(r * std::cos(th), r * std::sin(th), 0);
      },
      [](const Vec3& p) {
        Vec3 hoop = Vec3::UnitZ().cross(p).normalized(), in = -p.normalized();
        Vec3 d = (hoop + std::tan(0.3 * M_PI / 180) * in).normalized();
        return along(d, 2, Vec3::UnitZ().cross(d), 1);
      });
  for (auto& t : f.triangles)
    for (int& v : t)
      if (v % 121 == 120) v -= 120;
  f.build_neighbours();
  TraceOptions o;
  o.family = Family::n1;
  o.step = 0.1;
  Trajectory c = trace_from(f, Vec3(6, 0.1, 0), o, {});
  EXPECT_TRUE(stopped_for(c, StopReason::revisit)) << to_string(c.stop_start) << " " << to_string(c.stop_end);
}

TEST(Trace, StopsAtTheLengthLimitAndNearOtherCurves) {
  TensorField f = uniform_plane();
  TraceOptions o;
  o.family = Family::n1;
  o.step = 0.2;
  o.max_length = 3.0;
  Trajectory c = trace_from(f, Vec3(10, 7.3, 0), o, {});
  EXPECT_EQ(c.stop_end, StopReason::length);
  EXPECT_EQ(c.stop_start, StopReason::length);
  EXPECT_NEAR(c.length(), 6.0, 0.5);
  // A curve of the family that runs into a drawn one at a slant stops half the spacing short of it.
  TraceOptions p;
  p.family = Family::n1;
  p.step = 0.2;
  p.spacing = 4.0;
  Trajectory base = trace_from(f, Vec3(10, 10, 0), p, {});
  TensorField g = field(
      40, 40, [](double s, double t) { return Vec3(20 * s, 20 * t, 0); },
      [](const Vec3& q) {
        Vec3 d = Vec3(1, 0.6, 0).normalized();  // lines that run into y = 10 at a slant
        (void)q;
        return along(d, 2, Vec3::UnitZ().cross(d), 1);
      });
  Trajectory slant = trace_from(g, Vec3(5, 2, 0), p, {base});
  Vec3 at;
  ASSERT_TRUE(stopped_for(slant, StopReason::near_curve, &at))
      << to_string(slant.stop_start) << " " << to_string(slant.stop_end);
  // The walk checks its distance at each step: it stops within a step of 0.5 L from the curve.
  EXPECT_NEAR(at.y(), 10 - 0.5 * p.spacing, 0.3);
}

// A curve carried onto the surface is cut where it turns sharply (near a pole the mapping through
// (u,v) can fold one): a polyline with a right angle becomes two straight pieces.
TEST(OnSurface, ACurveIsCutWhereItTurnsSharply) {
  const Face plate = builtin_surface("plate");  // 20 x 20 m in the plane z = 0
  const Vec3 lo = plate.bounding_box().min;
  TensorField f = field(
      20, 20, [&](double s, double t) { return Vec3(lo.x() + 20 * s, lo.y() + 20 * t, 0); },
      [](const Vec3&) { return along(Vec3::UnitX(), 2.0, Vec3::UnitY(), 1.0); });
  for (const Vec3& x : f.xyz) f.uv.push_back(plate.project(x, plate.wrap(0.5 * (plate.uv_min() + plate.uv_max()))));
  Trajectory c;
  for (double s = 0; s <= 8.0001; s += 0.5) c.xyz.push_back(lo + Vec3(2 + s, 5, 0));     // along x ...
  for (double s = 0.5; s <= 8.0001; s += 0.5) c.xyz.push_back(lo + Vec3(10, 5 + s, 0));  // ... then along y
  for (const Vec3& x : c.xyz) {
    MeshPoint m = project_to_mesh(f, x);
    c.tri.push_back(m.tri);
    c.bary.push_back(m.bary);
  }
  SurfaceCurveOptions o;
  o.fairing_iterations = 0;
  const std::vector<SurfaceCurve> pieces = to_surface(plate, f, {c}, Family::n1, o);
  ASSERT_EQ(pieces.size(), 2u);
  for (const SurfaceCurve& p : pieces) {
    EXPECT_NEAR(p.length(), 8.0, 0.6);
    EXPECT_LE(p.max_turn_deg, o.max_turn_deg);
  }
  EXPECT_EQ(pieces[0].stop_end, StopReason::sharp_turn);
  EXPECT_EQ(pieces[1].stop_start, StopReason::sharp_turn);
  EXPECT_LT(pieces[0].max_field_deviation_deg, 1.0) << "the first piece runs along the n1 direction";
}

}  // namespace
}  // namespace forcegrid

namespace forcegrid {
namespace {

// A line field turning by k times the polar angle round a point has index k there: on a triangulated
// square, exactly the triangle holding the point is singular, with twice the index, and a field
// without a singular point has none.
TEST(SingularPoints, FindsTheIndexOfALineFieldRoundAPoint) {
  std::vector<Vec3> xyz;
  std::vector<std::array<int, 3>> triangles;
  const int n = 12;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) xyz.emplace_back(-1.0 + 2.0 * i / n, -1.0 + 2.0 * j / n, 0.0);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const int a = j * (n + 1) + i, b = a + 1, c = a + n + 2, d = a + n + 1;
      triangles.push_back({a, b, c});
      triangles.push_back({a, c, d});
    }
  const Vec3 centre(0.013, 0.021, 0.0);  // inside a triangle, off every node and edge
  for (double k : {0.5, -0.5, 0.0}) {
    std::vector<Vec3> d1;
    for (const Vec3& p : xyz) {
      const double phi = std::atan2(p.y() - centre.y(), p.x() - centre.x()), theta = k * phi + 0.3;
      d1.emplace_back(std::cos(theta), std::sin(theta), 0.0);
    }
    const SingularPoints s = find_singular_points(xyz, triangles, d1, std::vector<char>(xyz.size(), 0));
    if (k == 0.0) {
      EXPECT_TRUE(s.at.empty()) << "a field that turns by less than 180 degrees round no point";
      continue;
    }
    ASSERT_EQ(s.at.size(), 1u) << "k = " << k;
    EXPECT_EQ(s.index2[0], k > 0 ? 1 : -1);
    EXPECT_LT((s.at[0] - centre).norm(), 2.0 * 2.0 / n) << "the singular triangle holds the point";
  }
}

}  // namespace
}  // namespace forcegrid
