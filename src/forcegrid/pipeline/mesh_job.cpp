#include "forcegrid/pipeline/mesh_job.h"
#include "forcegrid/core/stopwatch.h"
#include "forcegrid/pipeline/quadgrid_job.h"

#include <chrono>
#include <cstdio>

#include "forcegrid/io/cad_files.h"
#include "forcegrid/io/field_readers.h"
#include "forcegrid/io/grid_readers.h"
#include "forcegrid/io/grid_writers.h"
#include "forcegrid/io/output_dir.h"
#include "forcegrid/io/report_json.h"
#include "forcegrid/meshing/coverage.h"

namespace forcegrid {

void write_grid_files(const Grid& grid, const StagedOutput& out) {
  write_obj(grid, out.path("grid.obj"));
  write_vtu(grid, out.path("grid.vtu"));
  write_nodes_csv(grid, out.path("nodes.csv"));
  write_members_csv(grid, out.path("members.csv"));
  write_dxf(grid, out.path("grid.dxf"));
  write_msh(grid, out.path("grid.msh"));
}

Coverage check_grid(const Face& face, const Grid& grid, const QualityOptions& q, Progress& progress, double off_surface,
                    const std::string& whose) {
  const Coverage c = measure_coverage(face, grid, 0.01 * q.h_min + off_surface);
  auto num = [](double x, const char* format) {
    char s[32];
    std::snprintf(s, sizeof s, format, x);
    return std::string(s);
  };
  auto point = [](const Vec3& x) {
    char s[96];
    std::snprintf(s, sizeof s, "(%.3f, %.3f, %.3f)", x.x(), x.y(), x.z());
    return std::string(s);
  };
  if (!c.area_ok())
    progress.warn("the panels of " + whose + " cover " + num(100 * c.area_ratio, "%.1f") +
                  " % of the face's area, where flat panels on its curvature and straight rods along its edges "
                  "explain " +
                  num(100 * (1 - c.chordal_deficit), "%.1f") + " %: parts are left uncovered or covered twice");
  if (c.gap_nodes > 0)
    progress.warn(std::to_string(c.gap_nodes) + " boundary node(s) of " + whose +
                  " lie on no boundary of the face (one at " + point(c.first_gap) +
                  "): it leaves a gap or a T-junction there");
  double shortest = 1e300;
  Vec3 where = Vec3::Zero();
  int below_half = 0;
  for (const auto& r : grid.rods) {
    const double l = (grid.xyz[r[1]] - grid.xyz[r[0]]).norm();
    if (l < shortest) shortest = l, where = 0.5 * (grid.xyz[r[0]] + grid.xyz[r[1]]);
    below_half += l < 0.5 * q.h_min;
  }
  if (below_half > 0)
    progress.warn(std::to_string(below_half) + " rod(s) of " + whose + " are shorter than half of h_min = " +
                  num(q.h_min, "%g") + " m (the shortest " + num(shortest, "%.4g") + " m, at " + point(where) +
                  "): a detail of the face smaller than the grid, or guide lines that meet closer than it");
  return c;
}

MeshJobResult run_mesh_job(const MeshJob& job, Progress& progress) {
  auto t_start = Clock::now();

  auto t0 = Clock::now();
  Face face = load_surface(job.surface, &progress);
  double load_s = seconds_since(t0);
  check_size(face, job.mesh.size);

  StagedOutput out(job.out);
  MeshJobResult r;
  r.mesh = mesh_surface(face, job.mesh, progress);
  QualityOptions qo{job.mesh.size.h, job.mesh.size.h_min, job.mesh.size.h_max};
  r.quality = measure_quality(r.mesh.grid, qo);

  t0 = Clock::now();
  write_grid_files(r.mesh.grid, out);
  double write_s = seconds_since(t0);

  nlohmann::json report;
  report["surface"] = surface_section(face);
  report["grid"] = grid_section(r.quality, qo);
  report["grid"]["face_area_m2"] = face.area();
  report["grid"].update(coverage_section(check_grid(face, r.mesh.grid, qo, progress)));
  report["grid"]["method"] = "advancing_front";
  report["grid"]["optimization"] = {{"et_total_before", r.mesh.optimization.et_total_before},
                                    {"et_total_after", r.mesh.optimization.et_total_after},
                                    {"moves", r.mesh.optimization.moves},
                                    {"swaps", r.mesh.optimization.swaps},
                                    {"splits", r.mesh.optimization.splits}};
  const auto& t = r.mesh.timings;
  report["timings"] = {{"load_s", load_s},
                       {"divide_s", t.divide_s},
                       {"front_s", t.front_s},
                       {"optimize_s", t.optimize_s},
                       {"merge_s", t.merge_s},
                       {"write_s", write_s},
                       {"total_s", seconds_since(t_start)}};
  finish_report(report, progress, out);
  r.report = std::move(report);
  return r;
}

nlohmann::json quality_report(const std::string& grid_path, const QualityOptions& options,
                              const std::string& field_path) {
  check_size(SizeField{options.h, options.h_min, options.h_max, {}});
  Grid grid = read_grid(grid_path);
  nlohmann::json j;
  j["grid"] = grid_section(measure_quality(grid, options), options);
  j["grid"]["source"] = grid_path;
  if (!grid.polygons.empty()) j["quad"] = quad_quality_section(measure_quad_quality(grid));
  if (!field_path.empty()) {
    j["grid"].update(alignment_section(measure_alignment(grid, read_principal_directions(field_path))));
    j["grid"]["field"] = field_path;
  }
  return j;
}

}  // namespace forcegrid
