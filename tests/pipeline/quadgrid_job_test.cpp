// The frame analysis and sizing of issue 9 on a quad grid (issue 6): every rod a sized member, the
// reactions balance the loads, and the quad panels carry the area loads as their own areas.
#include "forcegrid/pipeline/quadgrid_job.h"

#include <gtest/gtest.h>

#include "forcegrid/geometry/builtin_surfaces.h"
#include "forcegrid/io/project_file.h"

namespace forcegrid {
namespace {

TEST(QuadGridJob, TheQuadGridIsSizedAsAFrameInEquilibrium) {
  const Project p = read_project(std::string(FORCEGRID_SOURCE_DIR) + "/examples/canopy_quadgrid.toml");
  const Face face = builtin_surface("canopy-hole");
  Progress quiet;
  for (bool triangulate : {false, true}) {
    Project q = p;
    q.quadgrid.triangulate = triangulate;
    QuadGridRun r = quadgrid_project(q, face, quiet);
    const Grid& g = r.flattened.grid;
    EXPECT_EQ(g.polygons.empty(), triangulate);
    std::vector<int> node_loop;
    std::vector<std::array<int, 2>> node_edges;
    boundary_tags(face, g, 0.02, node_loop, node_edges);
    FrameRun f = frame_project(q, g, node_loop, node_edges);
    ASSERT_EQ(f.model.members.size(), g.rods.size());
    Vec3 applied = Vec3::Zero(), reactions = Vec3::Zero();
    for (int i = 0; i < f.model.node_count(); ++i) {
      applied += f.model.load.segment<3>(6 * i);
      reactions += f.sizing.solution.reactions.segment<3>(6 * i);
    }
    for (const auto& m : f.model.members) applied += m.load * (f.model.xyz[m.b] - f.model.xyz[m.a]).norm();
    EXPECT_LT((reactions + applied).norm(), 1e-8 * applied.norm()) << triangulate;
    // Panels' load: 1.35 G + 1.5 S over the grid's panel area (self-weight per area, snow per plan area).
    double panels = 0;
    for (const auto& c : f.report["load_cases"]) panels += c["factor"].get<double>() * c["resultant_kn"][2].get<double>();
    EXPECT_LT(panels, -1.35 * 1.0 * 0.9 * face.area()) << "self-weight alone is most of the face's area";
    EXPECT_GT(f.sized.compliance_knm, 0);
    std::printf("[ value    ] canopy quad grid%s: %zu members, steel %.0f kg, max utilisation %.2f, lambda_cr %.3f\n",
                triangulate ? " (triangulated)" : "", f.model.members.size(), f.report["steel_kg"].get<double>(),
                f.sized.max_utilisation, f.buckling.factor);
  }
}

}  // namespace
}  // namespace forcegrid
