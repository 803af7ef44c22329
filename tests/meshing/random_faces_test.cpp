// Property test: the mesher finishes on generated faces and its grids keep every invariant.
#include <gtest/gtest.h>

#include "forcegrid/meshing/surface_mesher.h"
#include "meshing/grid_invariants.h"
#include "support/random_faces.h"

namespace forcegrid {
namespace {

// 200 faces, seeds 1..200 (the same every run), in 4 shards that ctest runs in parallel.
constexpr int kShards = 4, kFacesPerShard = 50;

class RandomFaces : public ::testing::TestWithParam<int> {};

TEST_P(RandomFaces, MesherKeepsTheInvariants) {
  int failures = 0;
  const std::uint64_t first = 1 + GetParam() * kFacesPerShard;
  for (std::uint64_t seed = first; seed < first + kFacesPerShard; ++seed) {
    testing::RandomFace rf = testing::random_face(seed);
    MeshOptions o;
    o.size = {rf.size, 0.75 * rf.size, 1.5 * rf.size, {}};
    Progress quiet;
    try {
      SurfaceMesh m = mesh_surface(rf.face, o, quiet);
      auto problems = testing::check_grid(rf.face, m.grid, rf.size);
      for (const auto& p : problems) ADD_FAILURE() << rf.description << ": " << p;
      failures += !problems.empty();
    } catch (const std::exception& e) {
      ADD_FAILURE() << rf.description << ": threw " << e.what();
      ++failures;
    }
  }
  EXPECT_EQ(failures, 0);
}

INSTANTIATE_TEST_SUITE_P(Shards, RandomFaces, ::testing::Range(0, kShards));

}  // namespace
}  // namespace forcegrid
