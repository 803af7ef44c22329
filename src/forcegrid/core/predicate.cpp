#include "forcegrid/core/predicate.h"

#include <cmath>
#include <sstream>

#include "forcegrid/core/errors.h"

namespace forcegrid {

NodePredicate parse_predicate(const std::string& text) {
  NodePredicate p;
  std::istringstream in(text);
  std::string word;
  auto fail = [&](const std::string& why) {
    throw InvalidInput("predicate '" + text + "': " + why +
                       " (write e.g. \"z < 0.01 and x > 2\" or \"x < 1 or x > 9\")");
  };
  p.any.emplace_back();
  while (true) {
    Comparison c;
    std::string axis, op, value;
    if (!(in >> axis)) fail("expected a coordinate x, y or z");
    if (axis.size() != 1 || axis[0] < 'x' || axis[0] > 'z') fail("'" + axis + "' is not x, y or z");
    c.axis = axis[0] - 'x';
    if (!(in >> op) || (op != "<" && op != ">" && op != "<=" && op != ">=")) fail("expected <, >, <= or >=");
    c.op = op;
    if (!(in >> value)) fail("expected a number after " + op);
    size_t used = 0;
    try {
      c.value = std::stod(value, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used != value.size() || !std::isfinite(c.value)) fail("'" + value + "' is not a finite number");
    p.any.back().push_back(c);
    if (!(in >> word)) break;
    if (word == "or")
      p.any.emplace_back();
    else if (word != "and")
      fail("expected 'and' or 'or', found '" + word + "'");
  }
  return p;
}

}  // namespace forcegrid
