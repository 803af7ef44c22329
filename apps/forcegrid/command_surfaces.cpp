// forcegrid surfaces FILE: the faces of a CAD file, to pick one as FILE#N.
#include <cmath>
#include <cstdio>
#include <string>

#include "commands.h"
#include "forcegrid/geometry/builtin_surfaces.h"
#include "forcegrid/io/cad_files.h"

namespace forcegrid::cli {

void add_surfaces(CLI::App& app, Common& common) {
  auto* cmd = app.add_subcommand("surfaces", "list the faces of a STEP/IGES/BREP file (or the built-ins)");
  auto file = std::make_shared<std::string>();
  cmd->add_option("FILE", *file, "CAD file, builtin:NAME, or 'builtin' for the list of built-in surfaces")->required();
  cmd->callback([file, &common] {
    if (*file == "builtin") {
      for (const auto& b : builtin_surfaces()) std::printf("builtin:%-12s %s\n", b.name.c_str(), b.description.c_str());
      return;
    }
    Progress progress = common.progress();
    auto faces = list_faces(*file, &progress);
    std::printf("%-5s %-10s %12s  %-56s %5s %5s  %s\n", "face", "surface", "area_m2", "bounding box [m]", "loops",
                "edges", "notes");
    // Significant digits, not decimals: a part in millimetres must show its size as well as a roof.
    double tiny = 0;  // below a millionth of the face's size: a tolerance, shown as 0
    auto num = [&tiny](double x) {
      char s[32];
      std::snprintf(s, sizeof s, "%.4g", std::abs(x) <= tiny ? 0.0 : x);
      return std::string(s);
    };
    for (const auto& f : faces) {
      tiny = 1e-6 * f.box.diagonal();
      const std::string box = "(" + num(f.box.min.x()) + "," + num(f.box.min.y()) + "," + num(f.box.min.z()) + ")-(" +
                              num(f.box.max.x()) + "," + num(f.box.max.y()) + "," + num(f.box.max.z()) + ")";
      std::string notes;
      if (f.holes) notes += std::to_string(f.holes) + (f.holes == 1 ? " hole " : " holes ");
      if (f.has_seam) notes += "seam ";
      if (f.has_pole) notes += "pole ";
      // Edges as a project file selects them: each once (a seam's two sides are one edge).
      std::printf("#%-4d %-10s %12s  %-56s %5d %5d  %s\n", f.index, f.surface.c_str(), num(f.area_m2).c_str(),
                  box.c_str(), f.loops, f.edges, notes.c_str());
      for (const auto& e : f.edge_list)
        std::printf("      edge %-3d loop %-2d %10s m  (%s, %s, %s) -> (%s, %s, %s)%s\n", e.index, e.loop,
                    num(e.length_m).c_str(), num(e.start.x()).c_str(), num(e.start.y()).c_str(),
                    num(e.start.z()).c_str(), num(e.end.x()).c_str(), num(e.end.y()).c_str(), num(e.end.z()).c_str(),
                    e.seam         ? "  seam"
                    : e.degenerate ? "  pole"
                                   : "");
    }
  });
}

}  // namespace forcegrid::cli
