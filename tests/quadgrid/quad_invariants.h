#pragma once
// The invariants of the foundation issue for grids with polygon panels (quad grids).
#include <string>
#include <vector>

#include "meshing/grid_invariants.h"

namespace forcegrid::testing {

//! The invariants of the foundation issue: each panel positive in (u,v) (its signed area, periodic
//! coordinates unwrapped) and facing with the surface normal (its Newell normal); the rest (area,
//! manifold, boundary, Euler) on the panels cut into triangles, whose own orientation is not checked
//! again (three corners of one panel on one boundary iso-line make a triangle flat in (u,v)).
inline std::vector<std::string> check_quad_grid(const Face& face, const Grid& g, double s) {
  std::vector<std::string> problems;
  const Vec2 period = face.periods();
  for (size_t i = 0; i < g.polygons.size(); ++i) {
    const auto& p = g.polygons[i];
    std::vector<Vec2> uv;
    Vec3 newell = Vec3::Zero(), centre = Vec3::Zero();
    for (size_t k = 0; k < p.size(); ++k) {
      Vec2 q = g.uv[p[k]];
      for (int d = 0; d < 2; ++d)
        if (period[d] > 0 && !uv.empty()) {
          while (q[d] - uv[0][d] > 0.5 * period[d]) q[d] -= period[d];
          while (q[d] - uv[0][d] < -0.5 * period[d]) q[d] += period[d];
        }
      uv.push_back(q);
      newell += g.xyz[p[k]].cross(g.xyz[p[(k + 1) % p.size()]]);
      centre += g.xyz[p[k]] / double(p.size());
    }
    double area = 0;
    for (size_t k = 0; k < uv.size(); ++k) {
      const Vec2 &a = uv[k], &b = uv[(k + 1) % uv.size()];
      area += a.x() * b.y() - a.y() * b.x();
    }
    if (!(area > 0)) problems.push_back("polygon " + std::to_string(i) + " is not positive in (u,v)");
    Vec2 guess = g.uv[p[0]];  // from a corner off a pole, where (u,v) is not unique
    for (int v : p)
      if (face.normal(g.uv[v]).squaredNorm() > 0) guess = g.uv[v];
    // Where the centre projects onto a pole the parametrisation has no normal: the corners' then.
    Vec3 normal = face.normal(face.project(centre, guess));
    if (normal.squaredNorm() == 0)
      for (int v : p) normal += face.normal(g.uv[v]);
    if (!(newell.dot(normal) > 0))
      problems.push_back("polygon " + std::to_string(i) + " faces against the surface normal");
  }
  Grid t = g;
  t.triangles = panel_triangles(g);
  t.polygons.clear();
  rebuild_rods(t);
  for (auto& p : check_grid(face, t, s, false)) problems.push_back(std::move(p));
  return problems;
}

}  // namespace forcegrid::testing
