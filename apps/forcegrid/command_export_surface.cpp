// forcegrid export-surface SURFACE OUT: write a surface (a built-in one, say) as STEP/IGES/BREP.
#include "commands.h"
#include "forcegrid/io/cad_files.h"

namespace forcegrid::cli {

void add_export_surface(CLI::App& app, Common&) {
  auto* cmd = app.add_subcommand("export-surface", "write a surface as .step, .igs or .brep");
  auto args = std::make_shared<std::pair<std::string, std::string>>();
  cmd->add_option("SURFACE", args->first, "builtin:NAME or path.step[#face]")->required();
  cmd->add_option("OUT", args->second, "output file: .step/.stp, .igs/.iges or .brep")->required();
  cmd->callback([args] { export_surface(load_surface(args->first), args->second); });
}

}  // namespace forcegrid::cli
