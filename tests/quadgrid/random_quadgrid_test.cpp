// Property test of the quad grid on the generated faces: every 7th face, rods twice the mesher
// test's length, and four surfaces of revolution with a pole again at the mesher test's own length
// (those that failed there while the seams were cut open: docs/quadgrid.md), must finish and keep
// the invariants of tests/quadgrid/quad_invariants.h.
#include <gtest/gtest.h>

#include "forcegrid/quadgrid/quadgrid.h"
#include "quadgrid/quad_invariants.h"
#include "support/random_faces.h"

namespace forcegrid {
namespace {

//! Grids of the generated faces of seeds with rods of spacing_factor times the face's mesher size;
//! returns how many were tried.
int check_generated_faces(double spacing_factor, const std::vector<std::uint64_t>& seeds) {
  int tried = 0, failures = 0;
  for (std::uint64_t seed : seeds) {
    testing::RandomFace rf = testing::random_face(seed);
    const double s = spacing_factor * rf.size;
    Progress quiet;
    ++tried;
    try {
      DiscreteSurface d = discrete_surface(rf.face, s / 3, quiet);
      QuadGridOptions o;
      o.spacing = s;
      QuadGrid q = make_quad_grid(rf.face, d, o);
      auto problems = testing::check_quad_grid(rf.face, q.grid, s);
      if (q.distortion.flipped) problems.push_back(std::to_string(q.distortion.flipped) + " flipped");
      for (const auto& p : problems) ADD_FAILURE() << rf.description << ": " << p;
      failures += !problems.empty();
    } catch (const std::exception& e) {
      ADD_FAILURE() << rf.description << ": threw " << e.what();
      ++failures;
    }
  }
  std::printf("[ value    ] %d faces at %.0f x the mesher's size: %d failed\n", tried, spacing_factor, failures);
  return tried;
}

TEST(RandomQuadGrids, EveryKindFinishesAndKeepsTheInvariants) {
  std::vector<std::uint64_t> every_7th;
  for (std::uint64_t seed = 1; seed <= 200; seed += 7) every_7th.push_back(seed);
  EXPECT_EQ(check_generated_faces(2, every_7th), 29);
}

TEST(RandomQuadGrids, PolesAtTheMeshersSize) {
  for (std::uint64_t seed : {15, 57, 99, 183})
    EXPECT_NE(testing::random_face(seed).description.find("pole"), std::string::npos);
  EXPECT_EQ(check_generated_faces(1, {15, 57, 99, 183}), 4);
}

}  // namespace
}  // namespace forcegrid
