// Whether a grid covers its face: the area against the chordal deficit, and the gaps it leaves.
#include "forcegrid/meshing/coverage.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "forcegrid/geometry/builtin_surfaces.h"
#include "forcegrid/io/cad_files.h"
#include "forcegrid/meshing/surface_mesher.h"
#include "support/test_shapes.h"

namespace forcegrid {
namespace {

SurfaceMesh mesh(const Face& face, double h) {
  MeshOptions o;
  o.size = {h, 0.75 * h, 1.5 * h, {}};
  Progress quiet;
  return mesh_surface(face, o, quiet);
}

TEST(Coverage, AWholeGridCoversItsFaceAndLeavesNoGap) {
  const Face plate = builtin_surface("plate");
  const Coverage c = measure_coverage(plate, mesh(plate, 2.0).grid, 0.015);
  EXPECT_NEAR(c.area_ratio, 1.0, 1e-9);  // flat panels on a plane: exact
  EXPECT_LT(c.chordal_deficit, 1e-12);   // round-off
  EXPECT_EQ(c.gap_nodes, 0);
  EXPECT_TRUE(c.area_ok());
}

TEST(Coverage, AMissingPanelIsAGapAndPanelsTwiceAreAnOverlap) {
  const Face plate = builtin_surface("plate");
  Grid g = mesh(plate, 2.0).grid;
  // The panel nearest the centre, taken out: its three corners are boundary nodes inside the face.
  size_t centre = 0;
  const Vec3 middle = 0.5 * (plate.bounding_box().min + plate.bounding_box().max);
  auto centroid = [&](size_t t) {
    return (g.xyz[g.triangles[t][0]] + g.xyz[g.triangles[t][1]] + g.xyz[g.triangles[t][2]]) / 3;
  };
  for (size_t t = 1; t < g.triangles.size(); ++t)
    if ((centroid(t) - middle).norm() < (centroid(centre) - middle).norm()) centre = t;
  Grid holed = g;
  holed.triangles.erase(holed.triangles.begin() + static_cast<long>(centre));
  rebuild_rods(holed);
  const Coverage gap = measure_coverage(plate, holed, 0.015);
  EXPECT_EQ(gap.gap_nodes, 3);
  EXPECT_LT(gap.area_ratio, 1.0);
  Grid twice = g;
  twice.triangles.insert(twice.triangles.end(), g.triangles.begin(), g.triangles.end());
  const Coverage overlap = measure_coverage(plate, twice, 0.015);
  EXPECT_NEAR(overlap.area_ratio, 2.0, 1e-9);
  EXPECT_FALSE(overlap.area_ok());
}

TEST(Coverage, TheChordalDeficitOfAVaultIsWhatItsFlatPanelsMiss) {
  // On a cylinder the whole deficit is the panels' chords (straight edges lie on the surface along
  // the axis): the estimate must account for the measured shortfall of the area within 10 %.
  const Face vault = builtin_surface("vault");
  const Coverage c = measure_coverage(vault, mesh(vault, 2.0).grid, 0.015);
  ASSERT_GT(c.chordal_deficit, 0.0);
  EXPECT_NEAR(1 - c.area_ratio, c.chordal_deficit, 0.1 * c.chordal_deficit);
  // A flat chord of length h on a circle of radius R misses (h / R)^2 / 24 of the arc's area, to
  // leading order: h = 2, R = 10 gives 1.7e-3 for rods across the vault; the grid's rods run at all
  // angles, so the deficit is below that and of its order.
  EXPECT_LT(c.chordal_deficit, 4.0 / 100 / 24 * 1.2);
  EXPECT_GT(c.chordal_deficit, 0.2 * 4.0 / 100 / 24);
  EXPECT_TRUE(c.area_ok());
}

// The area between a circle of radius r and the n-gon inscribed in it: pi r^2 - (n / 2) r^2 sin(2 pi / n).
double lens_area(double r, int n) { return M_PI * r * r - 0.5 * n * r * r * std::sin(2 * M_PI / n); }

// The number of grid rods along the face's boundary loop nearest to the point at distance r from c.
int rods_on_circle(const Grid& g, const Vec3& c, double r) {
  const std::vector<std::uint8_t> on_boundary = boundary_nodes(g);
  int n = 0;
  for (const auto& rod : g.rods)
    n += on_boundary[rod[0]] && on_boundary[rod[1]] && std::abs((g.xyz[rod[0]] - c).norm() - r) < 1e-6 &&
         std::abs((g.xyz[rod[1]] - c).norm() - r) < 1e-6;
  return n;
}

TEST(Coverage, StraightRodsAcrossARoundHoleCoverTheLensesBesideIt) {
  // A flat plate: no panel misses any area, and the only difference is the hole's n chords, each
  // of which covers the lens between it and the circle (a new user's roof with a skylight warned
  // that 0.7 % of its area was covered twice). The deficit is negative, the lenses' area within 10 %.
  const std::string path = (std::filesystem::temp_directory_path() / "forcegrid_plate_with_hole.brep").string();
  testing::write_plate_with_round_hole(path, 20, 3);
  const Face plate = load_surface(path);
  const Grid g = mesh(plate, 2.0).grid;
  const Coverage c = measure_coverage(plate, g, 0.015);
  const int n = rods_on_circle(g, Vec3(10, 10, 0), 3);
  ASSERT_GE(n, 8);
  const double lens_share = lens_area(3, n) / plate.area();  // if the hole's chords are about equal
  EXPECT_NEAR(c.area_ratio - 1, lens_share, 0.1 * lens_share);
  EXPECT_NEAR(-c.chordal_deficit, c.area_ratio - 1, 0.1 * lens_share);
  EXPECT_GT(c.area_ratio - 1, 0.005);  // beyond the old, curvature-only tolerance: no warning now
  EXPECT_TRUE(c.area_ok());
}

TEST(Coverage, StraightRodsAlongADiscsEdgeMissTheLensesOutsideThem) {
  // A convex edge: the rods' polygon lies inside it, and the deficit is positive.
  const std::string path = (std::filesystem::temp_directory_path() / "forcegrid_disc.brep").string();
  testing::write_disc(path, 10);
  const Face disc = load_surface(path);
  const Grid g = mesh(disc, 2.0).grid;
  const Coverage c = measure_coverage(disc, g, 0.015);
  const int n = rods_on_circle(g, Vec3::Zero(), 10);
  ASSERT_GE(n, 25);
  const double lens_share = lens_area(10, n) / disc.area();
  EXPECT_NEAR(1 - c.area_ratio, lens_share, 0.1 * lens_share);
  EXPECT_NEAR(c.chordal_deficit, 1 - c.area_ratio, 0.1 * lens_share);
  EXPECT_TRUE(c.area_ok());
}

}  // namespace
}  // namespace forcegrid
