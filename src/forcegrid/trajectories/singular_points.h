#pragma once
// The singular points of a principal direction field: where the line field of d1 turns round a
// point (an isotropic point of the membrane forces), found as the FE triangles around whose corners
// d1 turns by a multiple of 180 degrees (index +1/2: the lines wrap round it, -1/2: three sectors
// meet). A principal net cannot be a regular quad net there: the principal layout's lines end or
// converge near them.
#include <array>
#include <vector>

#include "forcegrid/core/types.h"

namespace forcegrid {

struct SingularPoints {
  std::vector<Vec3> at;       //!< centroids of the singular triangles [m]
  std::vector<int> index2;    //!< twice the index of each (+1 or -1, rarely more)
  int skipped_triangles = 0;  //!< triangles with an isotropic corner (no direction to follow)
};

//! d1: #nodes unit directions (any sign: a line field); isotropic: #nodes flags.
SingularPoints find_singular_points(const std::vector<Vec3>& xyz, const std::vector<std::array<int, 3>>& triangles,
                                    const std::vector<Vec3>& d1, const std::vector<char>& isotropic);

}  // namespace forcegrid
