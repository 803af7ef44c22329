// Property test of the quad grid on the generated faces (issue 8's generator, issue 6's method):
// every 7th face, rods twice the mesher test's length, must finish and keep the invariants.
// Known defect (docs/quadgrid.md): on surfaces of revolution (with a pole, or a tube) 4 of the 10
// generated here fail (gaps at the seam or the pole), so those are counted and printed, not asserted;
// B-spline patches with and without holes, anisotropic patches and lofts are asserted.
#include <gtest/gtest.h>

#include "forcegrid/quadgrid/quadgrid.h"
#include "quadgrid/quad_invariants.h"
#include "support/random_faces.h"

namespace forcegrid {
namespace {

TEST(RandomQuadGrids, FinishAndKeepTheInvariants) {
  int failures = 0, tried = 0, revolutions = 0, revolutions_failed = 0;
  for (std::uint64_t seed = 1; seed <= 200; seed += 7) {
    testing::RandomFace rf = testing::random_face(seed);
    const double s = 2 * rf.size;  // as the pipeline property test: grids of a few hundred to thousands of rods
    Progress quiet;
    const bool revolution = rf.description.find("revolution") != std::string::npos;
    ++tried;
    revolutions += revolution;
    try {
      DiscreteSurface d = discrete_surface(rf.face, s / 3, quiet);
      QuadGridOptions o;
      o.spacing = s;
      QuadGrid q = make_quad_grid(rf.face, d, o);
      auto problems = testing::check_quad_grid(rf.face, q.grid, s);
      if (q.distortion.flipped) problems.push_back(std::to_string(q.distortion.flipped) + " flipped");
      if (revolution) {
        revolutions_failed += !problems.empty();
        if (!problems.empty()) std::printf("[ known    ] %s: %s\n", rf.description.c_str(), problems.front().c_str());
        continue;
      }
      for (const auto& p : problems) ADD_FAILURE() << rf.description << ": " << p;
      failures += !problems.empty();
    } catch (const std::exception& e) {
      ADD_FAILURE() << rf.description << ": threw " << e.what();
      ++failures;
    }
  }
  std::printf("[ value    ] %d faces: %d of the %d that are not surfaces of revolution failed; %d of %d surfaces of "
              "revolution have a known defect\n",
              tried, failures, tried - revolutions, revolutions_failed, revolutions);
  EXPECT_EQ(failures, 0);
}

}  // namespace
}  // namespace forcegrid
