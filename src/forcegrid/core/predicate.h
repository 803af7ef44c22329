#pragma once
// A predicate on a point's coordinates, as the project file writes it: "z < 0.01", "x >= 2 and y < 5",
// "x < 0.01 or x > 23.99" ('and' binds tighter than 'or', as in most languages).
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
  //! Holds where every comparison of any one group holds: groups joined by 'or', each of
  //! comparisons joined by 'and'.
  std::vector<std::vector<Comparison>> any;
  bool operator()(const Vec3& p) const {
    for (const auto& all : any) {
      bool holds = true;
      for (const auto& c : all) {
        const double x = p(c.axis);
        holds &= c.op == "<" ? x < c.value : c.op == ">" ? x > c.value : c.op == "<=" ? x <= c.value : x >= c.value;
      }
      if (holds) return true;
    }
    return false;
  }
};

//! Parses "z < 0.01 and x > 3", "x < 1 or x > 9". Throws InvalidInput saying what is wrong in text.
NodePredicate parse_predicate(const std::string& text);

}  // namespace forcegrid
