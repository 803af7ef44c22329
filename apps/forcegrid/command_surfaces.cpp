// forcegrid surfaces FILE: the faces of a CAD file, to pick one as FILE#N.
#include <cstdio>

#include "commands.h"
#include "forcegrid/geometry/builtin_surfaces.h"
#include "forcegrid/io/cad_files.h"

namespace forcegrid::cli {

void add_surfaces(CLI::App& app, Common& common) {
  auto* cmd = app.add_subcommand("surfaces", "list the faces of a STEP/IGES/BREP file (or the built-ins)");
  auto file = std::make_shared<std::string>();
  cmd->add_option("FILE", *file, "CAD file, or 'builtin' for the built-in surfaces")->required();
  cmd->callback([file, &common] {
    if (*file == "builtin") {
      for (const auto& b : builtin_surfaces())
        std::printf("builtin:%-12s %s\n", b.name.c_str(), b.description.c_str());
      return;
    }
    Progress progress = common.progress();
    auto faces = list_faces(*file, &progress);
    std::printf("%-5s %-10s %12s  %-44s %5s %5s  %s\n", "face", "surface", "area_m2", "bounding box [m]",
                "loops", "edges", "notes");
    for (const auto& f : faces) {
      char box[128];
      std::snprintf(box, sizeof box, "(%.2f,%.2f,%.2f)-(%.2f,%.2f,%.2f)", f.box.min.x(), f.box.min.y(),
                    f.box.min.z(), f.box.max.x(), f.box.max.y(), f.box.max.z());
      std::string notes;
      if (f.holes) notes += std::to_string(f.holes) + (f.holes == 1 ? " hole " : " holes ");
      if (f.has_seam) notes += "seam ";
      if (f.has_pole) notes += "pole ";
      std::printf("#%-4d %-10s %12.3f  %-44s %5d %5d  %s\n", f.index, f.surface.c_str(), f.area_m2, box,
                  f.loops, f.edges, notes.c_str());
      for (const auto& e : f.edge_list)
        std::printf("      edge %-3d loop %-2d %10.3f m  (%.2f, %.2f, %.2f) -> (%.2f, %.2f, %.2f)%s\n", e.index, e.loop,
                    e.length_m, e.start.x(), e.start.y(), e.start.z(), e.end.x(), e.end.y(), e.end.z(),
                    e.seam ? "  seam" : e.degenerate ? "  pole" : "");
    }
  });
}

}  // namespace forcegrid::cli
