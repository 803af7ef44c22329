#pragma once
// Grids made by other tools, read for judging and analysis: Wavefront OBJ and Gmsh MSH (2.2, 4.1
// ASCII). Only triangles count as panels (polygons are fanned); nodes no panel uses are dropped.
#include <string>

#include "forcegrid/core/grid.h"

namespace forcegrid {

//! Reads path by its extension (.obj or .msh). Throws InvalidInput naming file and line on bad data.
Grid read_grid(const std::string& path);

}  // namespace forcegrid
