#include "forcegrid/trajectories/singular_points.h"

#include <cmath>

namespace forcegrid {

SingularPoints find_singular_points(const std::vector<Vec3>& xyz, const std::vector<std::array<int, 3>>& triangles,
                                    const std::vector<Vec3>& d1, const std::vector<char>& isotropic) {
  SingularPoints out;
  for (const auto& t : triangles) {
    if (isotropic[t[0]] || isotropic[t[1]] || isotropic[t[2]]) {
      ++out.skipped_triangles;
      continue;
    }
    const Vec3 e1 = (xyz[t[1]] - xyz[t[0]]).normalized();
    const Vec3 n = (xyz[t[1]] - xyz[t[0]]).cross(xyz[t[2]] - xyz[t[0]]).normalized();
    const Vec3 e2 = n.cross(e1);
    // The doubled angle of d1 in the triangle's plane: a line field's direction is one-valued there.
    double doubled[3];
    for (int k = 0; k < 3; ++k) doubled[k] = 2.0 * std::atan2(d1[t[k]].dot(e2), d1[t[k]].dot(e1));
    double turn = 0;
    for (int k = 0; k < 3; ++k) turn += std::remainder(doubled[(k + 1) % 3] - doubled[k], 2.0 * M_PI);
    const int index2 = static_cast<int>(std::lround(turn / (2.0 * M_PI)));
    if (index2 == 0) continue;
    out.at.push_back((xyz[t[0]] + xyz[t[1]] + xyz[t[2]]) / 3.0);
    out.index2.push_back(index2);
  }
  return out;
}

}  // namespace forcegrid
