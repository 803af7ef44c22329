#pragma once
// Section catalogues from CSV: one section per row, by shape and size in millimetres:
//   name,type,b_mm,h_mm,t_mm
//   RHS 60x180x6,rhs,60,180,6      rectangular hollow (b width, h height, t wall)
//   CHS 88.9x5,chs,88.9,,5         circular hollow (b the diameter)
//   FLAT 40x120,rect,40,120,       solid rectangle
//   BAR 30,round,30,,              solid round bar (b the diameter)
// name may be empty (a name is made from the sizes). Properties follow frame/section.h.
#include <string>
#include <vector>

#include "forcegrid/frame/section.h"

namespace forcegrid {

//! Sorted lightest first. Throws InvalidInput naming file, line and column on bad data.
std::vector<Section> read_catalogue(const std::string& path);

}  // namespace forcegrid
