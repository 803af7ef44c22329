#pragma once
// How well a grid follows the flow of forces: for every rod, the angle between the rod and the
// nearer of the two principal directions at its midpoint (0 to 45 degrees), weighted by rod length.
#include <vector>

#include "forcegrid/core/grid.h"

namespace forcegrid {

//! Principal directions sampled at points (the shell analysis's nodes, or stress.csv's rows).
struct PrincipalDirections {
  std::vector<Vec3> xyz;        //!< #points [m]
  std::vector<Vec3> d1, d2;     //!< #points unit directions of N1 and N2
  std::vector<char> isotropic;  //!< #points: no direction there (N1 = N2 within the tolerance)
};

struct AlignmentStats {
  double aligned_share_10deg = 0;  //!< share of rod length within 10 degrees of a principal direction
  //! The same split by direction: within 10 degrees of d1 (N1's), of d2 (N2's); they add up to the above.
  double aligned_share_d1_10deg = 0, aligned_share_d2_10deg = 0;
  double mean_alignment_deg = 0;  //!< length-weighted mean angle to the nearer principal direction
  double measured_length_m = 0;   //!< rod length with a direction at its midpoint
  double isotropic_length_m = 0;  //!< rod length whose nearest sample is isotropic (left out)
};

//! Each rod takes the directions of the sample nearest its midpoint; the rod is projected on the
//! plane of d1 and d2 (the tangent plane there) before its angle is taken.
AlignmentStats measure_alignment(const Grid& grid, const PrincipalDirections& field);

}  // namespace forcegrid
