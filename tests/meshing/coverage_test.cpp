// Whether a grid covers its face: the area against the chordal deficit, and the gaps it leaves.
#include "forcegrid/meshing/coverage.h"

#include <gtest/gtest.h>

#include <cmath>

#include "forcegrid/geometry/builtin_surfaces.h"
#include "forcegrid/meshing/surface_mesher.h"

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

}  // namespace
}  // namespace forcegrid
