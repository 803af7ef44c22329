#include "forcegrid/meshing/surface_mesher.h"

#include <gtest/gtest.h>

#include <cmath>

#include "forcegrid/core/errors.h"
#include "forcegrid/geometry/builtin_surfaces.h"
#include "forcegrid/io/cad_files.h"
#include "forcegrid/meshing/quality.h"
#include "meshing/grid_invariants.h"

namespace forcegrid {
namespace {

MeshOptions seed_options() {
  MeshOptions o;
  o.size = {2.0, 1.5, 3.0, {}};
  return o;
}

class BuiltinMesh : public ::testing::TestWithParam<std::string> {};

TEST_P(BuiltinMesh, SatisfiesEveryInvariant) {
  Face f = builtin_surface(GetParam());
  Progress quiet;
  SurfaceMesh m = mesh_surface(f, seed_options(), quiet);
  auto problems = testing::check_grid(f, m.grid, 2.0);
  for (const auto& p : problems) ADD_FAILURE() << GetParam() << ": " << p;
  GridQuality q = measure_quality(m.grid, {2.0, 1.5, 3.0});
  // Floors well inside what the mesher reaches (bench/compare_gmsh has the figures).
  EXPECT_GE(q.rods_in_range, 0.98) << GetParam();
  EXPECT_GE(q.min_angle_deg, 30.0) << GetParam();
  EXPECT_LE(q.et_mean, 1.06) << GetParam();
  EXPECT_LT(m.optimization.et_total_after, m.optimization.et_total_before) << GetParam();
}

TEST_P(BuiltinMesh, IsDeterministic) {
  Face f = builtin_surface(GetParam());
  Progress quiet;
  SurfaceMesh a = mesh_surface(f, seed_options(), quiet);
  SurfaceMesh b = mesh_surface(f, seed_options(), quiet);
  ASSERT_EQ(a.grid.xyz.size(), b.grid.xyz.size());
  ASSERT_EQ(a.grid.triangles, b.grid.triangles);
  for (size_t i = 0; i < a.grid.xyz.size(); ++i) ASSERT_EQ(a.grid.xyz[i], b.grid.xyz[i]);
}

INSTANTIATE_TEST_SUITE_P(Builtins, BuiltinMesh,
                         ::testing::Values("sun-valley", "dome", "canopy-hole", "hypar", "plate"));

TEST(SurfaceMesher, StepIgesAndBrepInputsSatisfyTheInvariants) {
  const std::string dir = ::testing::TempDir();
  for (const char* name : {"sun-valley", "dome", "canopy-hole"})
    for (const char* ext : {".step", ".igs", ".brep"}) {
      std::string path = dir + "/mesher_" + name + ext;
      export_surface(builtin_surface(name), path);
      Face f = load_surface(path);
      Progress quiet;
      SurfaceMesh m = mesh_surface(f, seed_options(), quiet);
      for (const auto& p : testing::check_grid(f, m.grid, 2.0)) ADD_FAILURE() << path << ": " << p;
    }
}

TEST(SurfaceMesher, SeamAndPoleCopiesAreMerged) {
  Face f = builtin_surface("dome");
  Progress quiet;
  SurfaceMesh m = mesh_surface(f, seed_options(), quiet);
  int at_pole = 0;
  for (const auto& p : m.grid.xyz) at_pole += (p - Vec3(0, 0, 10)).norm() < 1e-9;
  EXPECT_EQ(at_pole, 1);
  // No two nodes coincide anywhere (a split seam would leave pairs).
  for (size_t i = 0; i < m.grid.xyz.size(); ++i)
    for (size_t j = i + 1; j < m.grid.xyz.size(); ++j)
      ASSERT_GT((m.grid.xyz[i] - m.grid.xyz[j]).norm(), 1e-6) << i << " " << j;
}

TEST(SurfaceMesher, RodsFollowTheTargetSize) {
  Face f = builtin_surface("hypar");
  for (double h : {1.0, 3.0}) {
    MeshOptions o;
    o.size = {h, 0.75 * h, 1.5 * h, {}};
    Progress quiet;
    SurfaceMesh m = mesh_surface(f, o, quiet);
    GridQuality q = measure_quality(m.grid, {h, 0.75 * h, 1.5 * h});
    EXPECT_NEAR(q.rod_length.mean, h, 0.05 * h);
    // Triangles of side h cover the face: about area / (sqrt(3)/4 h^2) of them.
    double expected = f.area() / (std::sqrt(3.0) / 4 * h * h);
    EXPECT_NEAR(q.triangles, expected, 0.1 * expected);
  }
}

TEST(SurfaceMesher, RejectsBadSizes) {
  Face f = builtin_surface("plate");
  Progress quiet;
  auto mesh_with = [&](double h, double lo, double hi) {
    MeshOptions o;
    o.size = {h, lo, hi, {}};
    return mesh_surface(f, o, quiet);
  };
  EXPECT_THROW(mesh_with(-1, 1, 2), InvalidInput);
  EXPECT_THROW(mesh_with(0, 0, 0), InvalidInput);
  EXPECT_THROW(mesh_with(NAN, 1, 2), InvalidInput);
  EXPECT_THROW(mesh_with(INFINITY, 1, INFINITY), InvalidInput);
  EXPECT_THROW(mesh_with(2, 2.5, 3), InvalidInput);     // min above target
  EXPECT_THROW(mesh_with(100, 75, 150), InvalidInput);  // larger than the plate
  EXPECT_THROW(mesh_with(1e-7, 1e-7, 1e-7), InvalidInput);
}

}  // namespace
}  // namespace forcegrid
