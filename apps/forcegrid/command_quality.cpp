// forcegrid quality GRID --size H [--min --max] [--field stress.csv]: the grid figures of report.json for any grid
// file.
#include <cstdio>

#include "commands.h"
#include "forcegrid/pipeline/mesh_job.h"

namespace forcegrid::cli {

void add_quality(CLI::App& app, Common&) {
  auto* cmd = app.add_subcommand("quality", "judge any grid (OBJ or Gmsh .msh) with forcegrid's measures");
  struct Args {
    std::string grid, field;
    SizeFlags size;
  };
  auto a = std::make_shared<Args>();
  cmd->add_option("GRID", a->grid, "grid file: .obj or .msh")->required();
  a->size.add(*cmd);
  cmd->add_option("--field", a->field, "principal directions (stress.csv of an analysis): adds the alignment figures");
  cmd->callback([a] {
    a->size.resolve();
    QualityOptions o{a->size.h, a->size.h_min, a->size.h_max};
    std::printf("%s\n", quality_report(a->grid, o, a->field).dump(2).c_str());
  });
}

}  // namespace forcegrid::cli
