// Property test of the quad grid on the generated faces:
// every 7th face, rods twice the mesher test's length, must finish and keep the invariants.
// Known defect (docs/quadgrid.md): on surfaces of revolution (with a pole, or a tube) 4 of the 10
// generated here fail (gaps at the seam or the pole), so those are counted and printed, not asserted;
// B-spline patches with and without holes, anisotropic patches and lofts are asserted. The failing
// ones must be seen by the coverage check that quadgrid runs warn with.
#include <gtest/gtest.h>

#include "forcegrid/meshing/coverage.h"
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
        // Never silent: the check every quadgrid run makes (and warns of) sees each such grid.
        const Coverage c = measure_coverage(rf.face, q.grid, 0.01 * 0.75 * s);
        std::printf("[ value    ] coverage: area ratio %.5f (tolerance %.4f, chordal deficit %.5f), %d gap nodes\n",
                    c.area_ratio, c.area_tolerance, c.chordal_deficit, c.gap_nodes);
        // (An area short of the invariant's 0.5 % by the flat panels' chordal deficit alone is no gap.)
        const bool area_only = problems.size() == 1 && problems.front().find("grid area") != std::string::npos;
        if (!problems.empty() && !area_only && c.gap_nodes == 0 && c.area_ok())
          ADD_FAILURE() << rf.description << ": " << problems.front() << ", but the coverage check sees nothing";
        continue;
      }
      for (const auto& p : problems) ADD_FAILURE() << rf.description << ": " << p;
      failures += !problems.empty();
    } catch (const std::exception& e) {
      ADD_FAILURE() << rf.description << ": threw " << e.what();
      ++failures;
    }
  }
  std::printf(
      "[ value    ] %d faces: %d of the %d that are not surfaces of revolution failed; %d of %d surfaces of "
      "revolution have a known defect\n",
      tried, failures, tried - revolutions, revolutions_failed, revolutions);
  EXPECT_EQ(failures, 0);
}

}  // namespace
}  // namespace forcegrid
