// forcegrid demo [--out DIR]: the main job on the built-in Sun Valley with the seed's settings.
#include <cstdio>

#include "commands.h"
#include "forcegrid/pipeline/mesh_job.h"

namespace forcegrid::cli {

void print_grid_summary(const MeshJobResult& r, const std::string& dir);

void add_demo(CLI::App& app, Common& common) {
  auto* cmd = app.add_subcommand("demo", "grid the built-in Sun Valley (h = 2.0 m in [1.5, 3.0])");
  auto out = std::make_shared<std::filesystem::path>("out/demo");
  cmd->add_option("--out", *out, "output folder")->capture_default_str();
  cmd->callback([out, &common] {
    MeshJob job;
    job.surface = "builtin:sun-valley";
    job.mesh.size = {2.0, 1.5, 3.0, {}};
    job.out = *out;
    Progress progress(common.progress_enabled());
    MeshJobResult r = run_mesh_job(job, progress);
    print_grid_summary(r, out->string());
  });
}

}  // namespace forcegrid::cli
