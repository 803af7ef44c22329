#pragma once
// Built-in example surfaces, made with OpenCASCADE inside the program.
#include <string>
#include <string_view>
#include <vector>

#include "forcegrid/geometry/face.h"

namespace forcegrid {

struct BuiltinInfo {
  std::string name;
  std::string description;
};

//! Every built-in surface, in a fixed order.
std::vector<BuiltinInfo> builtin_surfaces();

//! The built-in surface called name (as in "builtin:NAME"); InvalidInput if there is none.
Face builtin_surface(std::string_view name);

}  // namespace forcegrid
