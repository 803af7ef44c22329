// The shell pre-analysis wired end to end: FE mesh by forcegrid's mesher, supports by loop, loads,
// nodal recovery; checked against membrane theory on the built-in spherical cap.
#include "forcegrid/pipeline/analyze_job.h"

#include <gtest/gtest.h>

#include <cmath>

#include "forcegrid/core/errors.h"
#include "forcegrid/geometry/builtin_surfaces.h"
#include "forcegrid/io/project_file.h"

namespace forcegrid {
namespace {

Project cap_project() {
  Project p;
  p.surface = "builtin:dome";
  p.grid = {2.0, 1.5, 3.0, {}};
  p.fe_size = 0.8;
  p.material = {2.1e8, 0.0, 0.1, 1e-3};
  SupportSpec s;
  s.select.loops = {0};
  s.select.describe = "test support";
  s.type = SupportType::pinned;
  p.supports = {s};
  LoadSpec g;
  g.name = "G";
  g.type = LoadType::self_weight;
  g.value = 1.0;
  p.loads = {g};
  return p;
}

TEST(Analyze, SphericalCapUnderSelfWeightFollowsMembraneTheory) {
  // Cap of R = 20 from the pole to 60 degrees, centre at z = -10. Away from the pinned edge (its
  // bending layer is about 2.4 sqrt(R t) = 3.4 m wide, 10 degrees) the shell is a membrane:
  // N_phi = -q R / (1 + cos phi), N_theta = q R (1 / (1 + cos phi) - cos phi).
  Face face = builtin_surface("dome");
  Progress quiet;
  Analysis a = analyze(cap_project(), face, quiet);
  const double R = 20;
  const Vec3 centre(0, 0, -10);
  double worst = 0, worst_angle = 0;
  int checked = 0;
  for (int i = 0; i < a.model.node_count(); ++i) {
    Vec3 r = a.model.xyz[i] - centre;
    double phi = std::acos(r.z() / r.norm());
    if (phi < 10 * M_PI / 180 || phi > 40 * M_PI / 180) continue;
    const NodalStress& s = a.nodal[i];
    double n_phi = -R / (1 + std::cos(phi)), n_theta = R * (1 / (1 + std::cos(phi)) - std::cos(phi));
    // Principal values: N1 = N_theta (less compressive), N2 = N_phi.
    worst = std::max({worst, std::abs(s.N2 - n_phi) / std::abs(n_phi), std::abs(s.N1 - n_theta) / std::abs(n_phi)});
    Vec3 meridian = Vec3(r.x(), r.y(), 0).normalized().cross(Vec3::UnitZ()).cross(r.normalized());
    worst_angle =
        std::max(worst_angle, std::acos(std::min(1.0, std::abs(s.d2.dot(meridian.normalized())))) * 180 / M_PI);
    ++checked;
  }
  std::printf("[ value    ] cap 10-40 deg, %d nodes: worst N error %.2f %% of |N_phi|, worst direction %.2f deg\n",
              checked, 100 * worst, worst_angle);
  EXPECT_GT(checked, 50);
  EXPECT_LT(worst, 0.03);
  EXPECT_LT(worst_angle, 2.0);
  // Equilibrium: the load taken by the shell is q times the face area.
  EXPECT_NEAR(a.report["load_cases"][0]["resultant_kn"][2].get<double>(), -face.area(), 0.005 * face.area());
}

TEST(Analyze, SupportThatSelectsNothingIsNamed) {
  Project p = cap_project();
  p.supports[0].select.loops = {5};
  p.supports[0].select.describe = "project.toml:12 [[support]]";
  Face face = builtin_surface("dome");
  Progress quiet;
  try {
    analyze(p, face, quiet);
    FAIL() << "no error";
  } catch (const InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("project.toml:12"), std::string::npos) << e.what();
  }
}

TEST(Analyze, MissingSupportsNameTheFreeMotion) {
  Project p = cap_project();
  p.supports[0].type = SupportType::roller;  // normal to the surface only: the cap can spin about z
  Face face = builtin_surface("dome");
  Progress quiet;
  try {
    analyze(p, face, quiet);
    FAIL() << "no error";
  } catch (const InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("rotation about z"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace forcegrid

namespace forcegrid {
namespace {

// The stress-trajectory paper, Fig. 8: on the Sun Valley under self-weight and wind, the dominant principal force flows
// vertically (along the meridians) low down and horizontally (along the hoops) near the rim.
TEST(Analyze, SunValleyFlowsVerticallyLowAndHorizontallyHigh) {
  Project p = read_project(std::string(FORCEGRID_SOURCE_DIR) + "/examples/sun_valley.toml");
  Face face = builtin_surface("sun-valley");
  Progress quiet;
  Analysis a = analyze(p, face, quiet);
  int low = 0, low_vertical = 0, high = 0, high_horizontal = 0;
  for (int i = 0; i < a.model.node_count(); ++i) {
    const NodalStress& s = a.nodal[i];
    if (s.isotropic) continue;
    Vec3 d = std::abs(s.N1) >= std::abs(s.N2) ? s.d1 : s.d2;  // the dominant family
    double above_horizontal = std::asin(std::min(1.0, std::abs(d.z()))) * 180 / M_PI;
    // The wall's own slope: the meridian direction's angle above the horizontal.
    Vec3 n = s.normal.normalized();
    Vec3 hoop = Vec3::UnitZ().cross(n).normalized();
    Vec3 meridian = n.cross(hoop);
    double meridian_angle = std::asin(std::min(1.0, std::abs(meridian.z()))) * 180 / M_PI;
    double z = a.model.xyz[i].z();
    if (z < 10) {
      ++low;
      // Closer to the meridian than to the hoop (the wind's shear turns it off the meridian a little).
      low_vertical += above_horizontal > meridian_angle - 45;
    } else if (z > 38) {
      ++high;
      high_horizontal += above_horizontal < 10;  // the rim is 22 deg steep: hoops, not meridians
    }
  }
  std::printf(
      "[ value    ] Sun Valley: %d of %d nodes below 10 m flow along the meridian, %d of %d above 38 m "
      "flow horizontally\n",
      low_vertical, low, high_horizontal, high);
  EXPECT_GT(low_vertical, 0.9 * low);
  EXPECT_GT(high_horizontal, 0.9 * high);
}

}  // namespace
}  // namespace forcegrid
