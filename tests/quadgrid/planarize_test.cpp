#include "forcegrid/quadgrid/planarize.h"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>

#include "forcegrid/core/errors.h"
#include "forcegrid/geometry/builtin_surfaces.h"
#include "forcegrid/quadgrid/curvature_lines.h"
#include "forcegrid/quadgrid/discrete_surface.h"
#include "forcegrid/quadgrid/quad_quality.h"
#include "forcegrid/quadgrid/quadgrid.h"

namespace forcegrid {
namespace {

// The unit square with one corner lifted by t: its diagonals' lines (0,0,0)-(1,1,t) and
// (1,0,0)-(0,1,0) are t / sqrt(2 t^2 + 4) apart, over their mean length (sqrt(2 + t^2) + sqrt(2)) / 2.
TEST(Planarize, TheDiagonalGapOfATwistedSquareIsTheClosedForm) {
  Grid g;
  for (double t : {0.0, 0.01, 0.3}) {
    g.xyz = {{0, 0, 0}, {1, 0, 0}, {1, 1, t}, {0, 1, 0}};
    const double expected = t / std::sqrt(2 * t * t + 4) / (0.5 * (std::sqrt(2 + t * t) + std::sqrt(2.0)));
    EXPECT_NEAR(diagonal_gap(g, {0, 1, 2, 3}), expected, 1e-14) << t;
  }
}

//! The face's quad grid; with curvature, its guide lines are its principal curvature lines.
QuadGrid quad_grid(const Face& face, double spacing, bool curvature = false) {
  Progress quiet;
  const DiscreteSurface s = discrete_surface(face, spacing / 3, quiet);
  QuadGridOptions o;
  o.spacing = spacing;
  if (curvature) o.guides_uv = curvature_guides(face, s);
  return make_quad_grid(face, s, o);
}

// A plate's lattice with its nodes lifted off the plane by up to 2 cm (a fixed pattern) comes back
// to planar quads within the tolerance, no node farther from the plane than it was lifted.
TEST(Planarize, ALatticeLiftedOffAPlateComesBackPlanar) {
  const Face plate = builtin_surface("plate");
  QuadGrid q = quad_grid(plate, 2.0);
  for (int i = 0; i < q.grid.node_count(); ++i) q.grid.xyz[i].z() += 0.02 * std::sin(1.7 * i);
  PlanarizeOptions o;
  o.max_off_surface_m = 0.1;
  const PlanarizeResult r = planarize_quads(plate, q.grid, o);
  std::printf("[ value    ] lifted plate: diagonal gap worst %.4f -> %.5f, off the plane %.4f m, %d rounds\n",
              r.worst_before, r.worst, r.max_off_surface_m, r.rounds);
  EXPECT_GT(r.worst_before, 0.01);
  EXPECT_TRUE(r.met);
  EXPECT_FALSE(r.kept);
  for (const auto& p : q.grid.polygons) {
    if (p.size() == 4) {
      EXPECT_LE(diagonal_gap(q.grid, p), 0.01);
    }
  }
  EXPECT_LE(r.max_off_surface_m, 0.02);
}

// Along the hypar's rulings every quad twists the same way, and on the doubly curved canopy the
// flattened lattice is no conjugate net either: planar quads there would leave the surface by far
// more than a twentieth of the spacing, so the grid is kept on the surface and the result says how
// far planarity would have taken it. A developable vault's lattice is planar already.
TEST(Planarize, AGridThatWouldLeaveTheSurfaceIsKeptOnItAndSaysHowFar) {
  for (const char* name : {"hypar", "canopy-hole"}) {
    const Face face = builtin_surface(name);
    QuadGrid q = quad_grid(face, 2.0);
    const Grid before = q.grid;
    PlanarizeOptions o;
    o.max_off_surface_m = 0.1;
    const PlanarizeResult r = planarize_quads(face, q.grid, o);
    std::printf("[ value    ] %s: diagonal gap worst %.4f; planar, %.3f m off the surface (%d rounds)\n", name,
                r.worst_before, r.max_off_surface_m, r.rounds);
    EXPECT_TRUE(r.kept) << name;
    EXPECT_FALSE(r.met) << name;
    EXPECT_GT(r.max_off_surface_m, o.max_off_surface_m) << name;
    EXPECT_EQ(r.worst, r.worst_before) << name;
    EXPECT_EQ(q.grid.xyz, before.xyz) << name;
  }
  const Face vault = builtin_surface("vault");
  QuadGrid q = quad_grid(vault, 2.0);
  const Grid before = q.grid;
  const PlanarizeResult r = planarize_quads(vault, q.grid, PlanarizeOptions{});
  EXPECT_TRUE(r.met);
  EXPECT_EQ(r.rounds, 0);
  EXPECT_EQ(q.grid.xyz, before.xyz);
}

// The built-in hypar is z = x y / 45 over [-15, 15]^2 (corners at +-5 m): at its middle the
// principal curvatures are +-1/45 1/m, along the diagonals of its plan.
TEST(CurvatureLines, TheHyparCurvesByOneOver45AlongItsDiagonalsAtItsMiddle) {
  const Face face = builtin_surface("hypar");
  const Eigen::Matrix3d c = curvature_tensor(face, 0.5 * (face.uv_min() + face.uv_max()));
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(c);
  EXPECT_NEAR(eig.eigenvalues()(0), -1.0 / 45, 1e-7);
  EXPECT_NEAR(eig.eigenvalues()(1), 0.0, 1e-7);
  EXPECT_NEAR(eig.eigenvalues()(2), 1.0 / 45, 1e-7);
  for (int k : {0, 2}) {
    const Vec3 d = eig.eigenvectors().col(k);
    EXPECT_NEAR(std::abs(d.x()), std::sqrt(0.5), 1e-6);
    EXPECT_NEAR(std::abs(d.y()), std::sqrt(0.5), 1e-6);
  }
}

// Laid along its principal curvature lines (a conjugate net) the hypar's lattice has planar quads
// as it is: nothing moves (along its rulings it would need nodes 2 m off the surface, above).
TEST(CurvatureLines, GuideTheHyparsQuadsToPlanarWhereTheyAre) {
  const Face face = builtin_surface("hypar");
  QuadGrid q = quad_grid(face, 2.0, true);
  PlanarizeOptions o;
  o.max_off_surface_m = 0.1;
  const PlanarizeResult r = planarize_quads(face, q.grid, o);
  std::printf("[ value    ] hypar along its curvature lines: diagonal gap worst %.4f, %d quads, %.3f m off\n",
              r.worst_before, q.quality.quads, r.max_off_surface_m);
  EXPECT_TRUE(r.met);
  EXPECT_FALSE(r.kept);
  EXPECT_LE(r.worst_before, o.tolerance);
  EXPECT_GT(q.quality.quads, 200);
}

// A sphere curves alike in every direction: there are no curvature lines to follow.
TEST(CurvatureLines, ASphereHasNoneAndSaysSo) {
  const Face dome = builtin_surface("dome");
  EXPECT_THROW(quad_grid(dome, 2.0, true), InvalidInput);
}

}  // namespace
}  // namespace forcegrid
