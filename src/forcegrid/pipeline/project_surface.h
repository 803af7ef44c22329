#pragma once
// The first step of every project job: the project's face, loaded, and everything in the project
// that refers to it checked before any work is done.
#include "forcegrid/core/progress.h"
#include "forcegrid/geometry/face.h"
#include "forcegrid/io/project_file.h"

namespace forcegrid {

//! Loads p.surface and checks the grid size against it (with check_grid_size) and each support's
//! and line load's loops and edges (InvalidInput naming the key and the valid range). Warns of the
//! defined loads that no combination names.
Face load_project_surface(const Project& p, Progress& progress, bool check_grid_size = true);

}  // namespace forcegrid
