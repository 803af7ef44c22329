#include "forcegrid/pipeline/project_surface.h"

#include "forcegrid/io/cad_files.h"
#include "forcegrid/meshing/surface_mesher.h"
#include "forcegrid/pipeline/node_selection.h"

namespace forcegrid {

Face load_project_surface(const Project& p, Progress& progress, bool check_grid_size) {
  Face face = load_surface(p.surface, &progress);
  if (check_grid_size) check_size(face, p.grid);
  for (const SupportSpec& s : p.supports) check_selection(face, s.select);
  for (const LoadSpec& l : p.loads)
    if (l.type == "line") check_selection(face, l.select);
  for (const std::string& name : loads_left_out(p))
    for (const LoadSpec& l : p.loads)
      if (l.name == name)
        progress.warn("the [combination] leaves out load '" + name + "' (" + l.type + ", " + l.describe +
                      "): it acts with factor 0");
  return face;
}

}  // namespace forcegrid
