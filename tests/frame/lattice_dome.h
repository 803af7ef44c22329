#pragma once
// A small shallow lattice dome for the frame tests.
#include "forcegrid/frame/frame_model.h"

namespace forcegrid::testing {

//! A 12 m square lattice of 1.5 m bays with one diagonal each, rising 1.2 m to its middle, clamped
//! around its edge, every inner node loaded down by load [kN]; sections: the RHS catalogue, every
//! member at the first.
inline FrameModel lattice_dome(double load) {
  const int n = 8;
  const double bay = 1.5, rise = 1.2, half = n * bay / 2;
  FrameModel m((n + 1) * (n + 1));
  m.sections = default_rhs_catalogue();
  auto id = [&](int i, int j) { return i * (n + 1) + j; };
  for (int i = 0; i <= n; ++i)
    for (int j = 0; j <= n; ++j) {
      const double x = i * bay - half, y = j * bay - half;
      m.xyz[id(i, j)] = Vec3(x, y, rise * (1 - (x * x + y * y) / (2 * half * half)));
      if (i == 0 || j == 0 || i == n || j == n)
        for (int d = 0; d < 6; ++d) m.fixed[6 * id(i, j) + d] = 1;
      else
        m.load(6 * id(i, j) + 2) = -load;
    }
  for (int i = 0; i <= n; ++i)
    for (int j = 0; j <= n; ++j) {
      if (i < n) m.members.push_back({id(i, j), id(i + 1, j), 0, Vec3::UnitZ(), Vec3::Zero()});
      if (j < n) m.members.push_back({id(i, j), id(i, j + 1), 0, Vec3::UnitZ(), Vec3::Zero()});
      if (i < n && j < n) m.members.push_back({id(i, j), id(i + 1, j + 1), 0, Vec3::UnitZ(), Vec3::Zero()});
    }
  return m;
}

}  // namespace forcegrid::testing
