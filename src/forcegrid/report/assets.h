#pragma once
// three.js (Debian libjs-three, r111) and its OrbitControls, compiled into the binary at build time
// so that report.html is self-contained and opens from disk with no network.
#include <string_view>

namespace forcegrid {

std::string_view three_js();
std::string_view orbit_controls_js();

}  // namespace forcegrid
