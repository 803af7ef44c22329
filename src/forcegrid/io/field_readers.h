#pragma once
// Principal-direction fields from CSV: forcegrid's own stress.csv, or any CSV with the columns
// x, y, z, d1x, d1y, d1z, d2x, d2y, d2z (and optionally isotropic, 0 or 1) in any order.
#include <string>

#include "forcegrid/meshing/alignment.h"

namespace forcegrid {

//! Throws InvalidInput naming file, line and column on a missing column or a bad value.
PrincipalDirections read_principal_directions(const std::string& path);

}  // namespace forcegrid
