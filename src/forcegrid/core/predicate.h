#pragma once
// A predicate on a point's coordinates, as the project file writes it: "z < 0.01", "x >= 2 and y < 5".
#include <string>
#include <vector>

#include "forcegrid/core/types.h"

namespace forcegrid {

struct Comparison {
  int axis = 2;          //!< 0 x, 1 y, 2 z
  std::string op = "<";  //!< <, >, <=, >=
  double value = 0.0;    //!< [m]
};

struct NodePredicate {
  std::vector<Comparison> all;  //!< every comparison must hold (and)
  bool operator()(const Vec3& p) const {
    for (const auto& c : all) {
      double x = p(c.axis);
      bool ok = c.op == "<" ? x < c.value : c.op == ">" ? x > c.value : c.op == "<=" ? x <= c.value : x >= c.value;
      if (!ok) return false;
    }
    return true;
  }
};

//! Parses "z < 0.01 and x > 3". Throws InvalidInput saying what is wrong in text.
NodePredicate parse_predicate(const std::string& text);

}  // namespace forcegrid
