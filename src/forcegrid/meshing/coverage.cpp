#include "forcegrid/meshing/coverage.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <vector>

#include "forcegrid/meshing/boundary_locator.h"

namespace forcegrid {
namespace {

double triangle_area(const Vec3& a, const Vec3& b, const Vec3& c) { return 0.5 * (b - a).cross(c - a).norm(); }

//! Each panel triangle against its four halves, their new corners the chord midpoints projected onto the
//! surface — or, for a rod along the face's boundary, onto the boundary curve: the extrapolated share
//! of the face's area that the flat panels and straight boundary rods miss. Signed: a rod across a
//! curved hole's edge, or along a concave one, covers the lens between it and the curve, which is
//! not the face's. (Midpoints in (u,v) would not do: on a skewed parametrisation they make a folded
//! lantern of larger area.)
double chordal_deficit(const Face& face, const Grid& g, const BoundaryLocator& locator,
                       const std::vector<std::uint8_t>& on_face_boundary) {
  if (g.uv.size() != g.xyz.size()) return 0;
  const std::vector<std::array<int, 3>> triangles = panel_triangles(g);
  const std::vector<std::array<int, 2>> boundary = boundary_edges(g);  // sorted, a < b
  const Vec2 periods = face.periods();
  std::map<std::pair<int, int>, Vec3> mid;  // chord (a < b) -> its midpoint on the surface
  auto midpoint = [&](int a, int b) {
    const std::pair<int, int> chord{std::min(a, b), std::max(a, b)};
    auto [it, fresh] = mid.try_emplace(chord, Vec3::Zero());
    if (!fresh) return it->second;
    const Vec3 middle = 0.5 * (g.xyz[a] + g.xyz[b]);
    if (on_face_boundary[a] && on_face_boundary[b] &&
        std::binary_search(boundary.begin(), boundary.end(), std::array<int, 2>{chord.first, chord.second})) {
      // A rod of the grid's boundary between two points of the face's: the boundary curve beside
      // it, if the curve passes within half the rod's length (not across a corner of the face).
      const BoundaryHit hit = locator.nearest(middle);
      if (hit.loop >= 0 && hit.distance <= 0.5 * (g.xyz[b] - g.xyz[a]).norm()) return it->second = hit.xyz;
    }
    Vec2 ua = g.uv[a], ub = g.uv[b];
    for (int d = 0; d < 2; ++d)
      if (periods[d] > 0) ub[d] -= periods[d] * std::round((ub[d] - ua[d]) / periods[d]);
    const bool pole = face.normal(ua).squaredNorm() == 0 || face.normal(ub).squaredNorm() == 0;
    const Vec2 guess = face.wrap(pole ? (face.normal(ua).squaredNorm() == 0 ? ub : ua) : Vec2(0.5 * (ua + ub)));
    return it->second = face.point(face.project(middle, guess));
  };
  double flat = 0, missed = 0;
  for (const auto& t : triangles) {
    const Vec3 &a = g.xyz[t[0]], &b = g.xyz[t[1]], &c = g.xyz[t[2]];
    const Vec3 ab = midpoint(t[0], t[1]), bc = midpoint(t[1], t[2]), ca = midpoint(t[2], t[0]);
    const double a0 = triangle_area(a, b, c);
    const double a1 =
        triangle_area(a, ab, ca) + triangle_area(ab, b, bc) + triangle_area(ca, bc, c) + triangle_area(ab, bc, ca);
    flat += a0;
    missed += (a1 - a0) * 4.0 / 3.0;
  }
  return flat > 0 ? missed / (flat + missed) : 0;
}

}  // namespace

Coverage measure_coverage(const Face& face, const Grid& grid, double tol) {
  Coverage c;
  c.face_area_m2 = face.area();
  for (const auto& t : panel_triangles(grid))
    c.grid_area_m2 += triangle_area(grid.xyz[t[0]], grid.xyz[t[1]], grid.xyz[t[2]]);
  c.area_ratio = c.face_area_m2 > 0 ? c.grid_area_m2 / c.face_area_m2 : 1;
  // The locator refines on the exact curves: its samples need only be dense enough to start there.
  BoundaryLocator locator(face, std::max({1e-6, tol, 1e-3 * face.bounding_box().diagonal()}));
  const std::vector<std::uint8_t> on_boundary = boundary_nodes(grid);
  std::vector<std::uint8_t> on_face_boundary(grid.xyz.size(), 0);
  for (int i = 0; i < grid.node_count(); ++i) {
    if (!on_boundary[i]) continue;
    if (locator.nearest(grid.xyz[i]).distance <= tol)
      on_face_boundary[i] = 1;
    else if (c.gap_nodes++ == 0)
      c.first_gap = grid.xyz[i];
  }
  c.chordal_deficit = chordal_deficit(face, grid, locator, on_face_boundary);
  c.area_tolerance = std::max(0.005, 3 * std::abs(c.chordal_deficit));
  return c;
}

}  // namespace forcegrid
