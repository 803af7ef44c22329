#pragma once
// Element size field: the target rod length h(x) and its admissible band [h_min, h_max].
#include <algorithm>
#include <functional>

#include "forcegrid/core/types.h"

namespace forcegrid {

//! Area of an equilateral triangle of side 1: sqrt(3) / 4.
constexpr double kEquilateralArea = 0.4330127018922193;

//! Triangles of side length edge [m] that cover area [m^2]: the size of a grid before it is made.
inline double expected_triangles(double area, double edge) { return area / (kEquilateralArea * edge * edge); }

struct SizeField {
  double h = 2.0;      //!< target rod length [m]
  double h_min = 1.5;  //!< shortest admissible rod [m]
  double h_max = 3.0;  //!< longest admissible rod [m]
  //! Optional non-uniform target h(x) [m]; the result is clamped to [h_min, h_max].
  std::function<double(const Vec3&)> custom;

  double at(const Vec3& x) const {
    double value = custom ? custom(x) : h;
    return std::clamp(value, h_min, h_max);
  }
};

}  // namespace forcegrid
