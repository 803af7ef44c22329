#pragma once
// The lines the commands print after a run (stdout), shared so that every command says the same
// thing the same way.
#include <nlohmann/json.hpp>

#include "forcegrid/io/project_file.h"

namespace forcegrid::cli {

//! "loads: G x1.35 (self_weight), S x1.5 (snow); left out of the combination: W (wind)".
void print_loads(const Project& p);

//! Rods outside the size band and the grid's cover of the face, when something is off. grid: the
//! report's "grid" section.
void print_grid_checks(const nlohmann::json& grid);

//! One line of the sized frame (report's "frame" section), and a second when the sizing did not
//! converge or members fail.
void print_frame(const nlohmann::json& frame);

}  // namespace forcegrid::cli
