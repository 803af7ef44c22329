#pragma once
// Element size field: the target rod length h(x) and its admissible band [h_min, h_max].
#include <algorithm>
#include <functional>

#include "forcegrid/core/types.h"

namespace forcegrid {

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
