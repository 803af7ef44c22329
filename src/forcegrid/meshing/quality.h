#pragma once
// Element and grid quality measures.
#include <map>
#include <vector>

#include "forcegrid/core/grid.h"

namespace forcegrid {

//! The stress-trajectory paper, eq. (6): E(T) = sqrt(3)/36 (sum l_i)^2 / A + sum (l_i/h + h/l_i - 2); 1 for an
//! equilateral triangle of side h, infinite for a degenerate one. a, b, c: corners [m]; h: target length [m].
double element_quality(const Vec3& a, const Vec3& b, const Vec3& c, double h);

//! Smallest interior angle of a triangle [rad].
double min_angle(const Vec3& a, const Vec3& b, const Vec3& c);

struct QualityOptions {
  double h = 2.0, h_min = 1.5, h_max = 3.0;  //!< target and band [m]
};

struct LengthStats {
  double mean = 0, cv = 0, min = 0, max = 0;  //!< [m], cv = std / mean
};

struct GridQuality {
  int nodes = 0, rods = 0, triangles = 0;
  LengthStats rod_length;
  double rods_in_range = 0;                    //!< share of rods with length in [h_min, h_max]
  int rods_below_min = 0, rods_above_max = 0;  //!< counts of rods outside [h_min, h_max]
  double et_mean = 0, et_max = 0;              //!< E(T) with the target h
  double et_total = 0;
  double min_angle_deg = 0;
  double irregular_valence_share = 0;   //!< interior nodes whose valence is not 6
  std::map<int, int> interior_valence;  //!< interior nodes by valence (rods meeting there)
  double area_m2 = 0;
  int interior_nodes = 0;
};

GridQuality measure_quality(const Grid& grid, const QualityOptions& options);

}  // namespace forcegrid
