// forcegrid grid PROJECT.toml and forcegrid run PROJECT.toml: the grid of the project's layout
// (plain, guided or principal) from one project file (shell analysis, trajectories, front,
// optimisation), every output and one report.json; `run` goes on to the frame analysis and sizing.
#include <cstdio>
#include <filesystem>

#include "commands.h"
#include "forcegrid/io/project_file.h"
#include "forcegrid/pipeline/grid_job.h"
#include "summaries.h"

namespace forcegrid::cli {

void print_guided_summary(const Project& p, const GridRun& r, const std::string& dir) {
  const auto& q = r.quality;
  int trajectory_rods = 0;
  for (RodTag t : r.guided.mesh.grid.rod_tags) trajectory_rods += t == RodTag::trajectory;
  if (r.trace.analysis.membrane_free)
    std::printf(
        "trajectories: none: the shell has no membrane force to follow (see the warning); the grid is the plain one\n");
  else
    std::printf("trajectories: %zu curves, %d chains in the grid (%d rods, %d ends on the boundary, %d crossings)\n",
                r.trace.curves.size(), static_cast<int>(r.guided.curve_nodes.size()), trajectory_rods,
                r.guided.boundary_pins, r.guided.crossings);
  std::printf(
      "grid: %d nodes, %d rods, %d triangles; rods %.3f m +- %.1f%%, %.1f%% in range, mean E(T) %.3f, "
      "min angle %.1f deg, irregular valence %.1f%%\n",
      q.nodes, q.rods, q.triangles, q.rod_length.mean, 100 * q.rod_length.cv, 100 * q.rods_in_range, q.et_mean,
      q.min_angle_deg, 100 * q.irregular_valence_share);
  if (r.net) {
    std::string sides;
    for (const auto& [k, count] : r.net->cells_by_sides)
      sides += (sides.empty() ? "" : ", ") + std::to_string(k) + ": " + std::to_string(count);
    std::printf(
        "net: cells %.3g m, %s; cells by sides %s (%d of four corners); %d closed round a node inside; %d fill "
        "triangles\n",
        r.net->cell_m, r.net->brace == Bracing::none ? "each a panel" : "braced", sides.c_str(),
        r.net->four_corner_cells, r.net->centred_cells, r.net->fill_triangles);
  }
  if (!r.trace.analysis.membrane_free)
    std::printf(
        "alignment: %.1f%% of rod length within 10 deg of a principal direction (d1 %.1f%%, d2 %.1f%%), mean %.1f "
        "deg\n",
        100 * r.alignment.aligned_share_10deg, 100 * r.alignment.aligned_share_d1_10deg,
        100 * r.alignment.aligned_share_d2_10deg, r.alignment.mean_alignment_deg);
  print_rods_out_of_range(q, {p.grid.h, p.grid.h_min, p.grid.h_max});
  print_coverage(r.coverage);
  if (r.frame) print_frame(*r.frame);
  std::printf(
      "outputs in %s/ (grid.*, nodes.csv, members.csv, trajectories.*, stress.*, pictures, report.json) in %.2f s\n",
      dir.c_str(), r.total_s);
  std::printf("report: %s\n", (std::filesystem::absolute(dir) / "report.html").lexically_normal().c_str());
}

namespace {

void add_grid_command(CLI::App& app, Common& common, const char* name, const char* help, bool with_frame) {
  auto* cmd = app.add_subcommand(name, help);
  auto a = std::make_shared<ProjectArgs>();
  auto layout = std::make_shared<LayoutFlags>();
  auto exports = std::make_shared<ExportFlags>();
  a->add(*cmd);
  layout->add(*cmd);
  if (with_frame) exports->add(*cmd);
  cmd->callback([a, layout, exports, &common, with_frame] {
    Project p = read_project(a->project);
    layout->apply(p);
    exports->apply(p);
    std::string out = a->out_dir(p.output_dir);
    Progress progress = common.progress();
    GridRun r = run_grid_job(p, out, progress, with_frame);
    if (common.quiet) return;
    if (r.frame) print_design_verdict(r.frame->design);
    print_loads(p);
    print_guided_summary(p, r, out);
  });
}

}  // namespace

void add_grid(CLI::App& app, Common& common) {
  add_grid_command(app, common, "grid",
                   "shell analysis, trajectories and the grid of the project's layout; stops after the grid", false);
}

void add_run(CLI::App& app, Common& common) {
  add_grid_command(app, common, "run",
                   "the whole chain from one project file: analysis, trajectories, grid, frame sizing", true);
}

}  // namespace forcegrid::cli
