// Trajectories of the Sun Valley's shell analysis, on the exact surface (the stress-trajectory paper, Fig. 8).
#include "forcegrid/pipeline/trace_job.h"

#include <gtest/gtest.h>

#include <cmath>

#include "forcegrid/geometry/builtin_surfaces.h"
#include "forcegrid/io/project_file.h"

namespace forcegrid {
namespace {

TEST(TraceJob, SunValleyHasMeridiansLowAndClosedHoopsHigh) {
  Project p = read_project(std::string(FORCEGRID_SOURCE_DIR) + "/examples/sun_valley.toml");
  Face face = builtin_surface("sun-valley");
  Progress quiet;
  TraceRun r = trace_project(p, face, quiet);
  ASSERT_GE(r.curves.size(), 3u);
  int closed_hoops = 0, low_chords = 0, low_vertical = 0;
  for (const auto& c : r.curves) {
    // On the exact surface: every point is the surface's own point at its (u,v).
    for (size_t i = 0; i < c.xyz.size(); ++i) ASSERT_LT((face.point(face.wrap(c.uv[i])) - c.xyz[i]).norm(), 1e-9);
    double zmin = 1e9, zmax = -1e9;
    for (const auto& q : c.xyz) zmin = std::min(zmin, q.z()), zmax = std::max(zmax, q.z());
    if (c.closed && zmin > 30 && zmax - zmin < 2.0) ++closed_hoops;
    for (size_t i = 1; i < c.xyz.size(); ++i) {
      Vec3 mid = 0.5 * (c.xyz[i] + c.xyz[i - 1]);
      if (mid.z() > 10) continue;
      Vec3 chord = c.xyz[i] - c.xyz[i - 1];
      ++low_chords;
      // Low down the wall is near vertical: a meridian chord rises steeply.
      low_vertical += std::abs(chord.normalized().z()) > std::sin(45 * M_PI / 180);
    }
  }
  std::printf(
      "[ value    ] Sun Valley: %zu curves, %d closed hoops above 30 m, %d of %d chords below 10 m "
      "steeper than 45 deg; spacing mean %.1f m (target %.1f), field deviation %.1f deg\n",
      r.curves.size(), closed_hoops, low_vertical, low_chords, r.report["spacing_m"]["mean"].get<double>(),
      r.report["target_spacing_m"].get<double>(), r.report["max_field_deviation_deg"].get<double>());
  EXPECT_GE(closed_hoops, 1);
  EXPECT_GT(low_chords, 0);
  EXPECT_GT(low_vertical, 0.9 * low_chords);
}

}  // namespace
}  // namespace forcegrid
