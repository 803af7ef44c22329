#pragma once
// The invariants every grid forcegrid makes must satisfy (foundation issue): positive orientation in
// (u,v) and consistent orientation in 3D, no overlap (grid area = face area less the chordal deficit
// of flat panels, within 0.5 %), boundary
// nodes on the boundary, a manifold with the face's number of boundary loops. Returns what fails.
#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "forcegrid/core/grid.h"
#include "forcegrid/geometry/face.h"
#include "forcegrid/meshing/coverage.h"

namespace forcegrid::testing {

inline double point_segment_distance(const Vec3& p, const Vec3& a, const Vec3& b) {
  Vec3 ab = b - a;
  double t = ab.squaredNorm() > 0 ? std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0) : 0.0;
  return (p - (a + t * ab)).norm();
}

//! orientation false: the triangles' orientation is not checked (the caller checks its panels').
inline std::vector<std::string> check_grid(const Face& face, const Grid& g, double h, bool orientation = true) {
  std::vector<std::string> problems;
  auto fail = [&](const std::string& s) {
    if (problems.size() < 20) problems.push_back(s);
  };
  const Vec2 period = face.periods();
  const double span = (face.uv_max() - face.uv_min()).norm();

  // Orientation: in (u,v), unwrapping periodic coordinates, for triangles clear of a pole (where
  // (u,v) is not unique); in 3D against the surface normal for all.
  std::vector<bool> singular(g.xyz.size(), false);
  for (size_t i = 0; i < g.xyz.size(); ++i) singular[i] = face.normal(g.uv[i]).squaredNorm() == 0.0;  // poles
  for (size_t t = 0; t < g.triangles.size(); ++t) {
    const auto& tri = g.triangles[t];
    Vec2 uv[3];
    for (int k = 0; k < 3; ++k) {
      uv[k] = g.uv[tri[k]];
      for (int d = 0; d < 2; ++d)
        if (period[d] > 0) {
          while (uv[k][d] - uv[0][d] > 0.5 * period[d]) uv[k][d] -= period[d];
          while (uv[k][d] - uv[0][d] < -0.5 * period[d]) uv[k][d] += period[d];
        }
    }
    if (orientation && !singular[tri[0]] && !singular[tri[1]] && !singular[tri[2]]) {
      double o = (uv[1] - uv[0]).x() * (uv[2] - uv[0]).y() - (uv[1] - uv[0]).y() * (uv[2] - uv[0]).x();
      if (!(o > 0)) fail("triangle " + std::to_string(t) + " is not positive in (u,v)");
    }
    Vec3 n = (g.xyz[tri[1]] - g.xyz[tri[0]]).cross(g.xyz[tri[2]] - g.xyz[tri[0]]);
    Vec3 c = (g.xyz[tri[0]] + g.xyz[tri[1]] + g.xyz[tri[2]]) / 3.0;
    Vec2 guess = singular[tri[0]] ? g.uv[tri[1]] : g.uv[tri[0]];
    Vec3 s = face.normal(face.project(c, guess));
    // Where the centre projects onto a pole the parametrisation has no normal: the corners' then.
    if (s.squaredNorm() == 0)
      for (int k = 0; k < 3; ++k) s += face.normal(g.uv[tri[k]]);
    if (orientation && !(n.dot(s) > 0)) fail("triangle " + std::to_string(t) + " faces against the surface normal");
  }

  // Area: no overlap and no gap. Flat panels on a curved face miss its chordal deficit (estimated
  // panel by panel on the surface, meshing/coverage.h); beyond that the areas agree within 0.5 %.
  const double ratio = surface_area(g) / face.area();
  const double deficit = g.uv.empty() ? 0.0 : measure_coverage(face, g, h).chordal_deficit;
  if (std::abs(ratio / (1 - deficit) - 1.0) > 0.005) {
    std::ostringstream m;
    m << "grid area / face area = " << ratio << " (chordal deficit " << deficit << ")";
    fail(m.str());
  }

  // Manifold: each edge in one or two triangles, consistently oriented (each directed edge once).
  std::map<std::pair<int, int>, int> directed;
  for (const auto& t : g.triangles)
    for (int k = 0; k < 3; ++k) ++directed[{t[k], t[(k + 1) % 3]}];
  std::map<int, std::vector<int>> boundary_next;
  for (const auto& [e, count] : directed) {
    if (count > 1) fail("directed edge used twice: orientation flips or overlap");
    if (!directed.count({e.second, e.first})) boundary_next[e.first].push_back(e.second);
  }
  // Boundary edges chain into closed loops, one per face loop (seam and pole closed up).
  int loops = 0;
  std::map<int, bool> seen;
  for (const auto& [start, next] : boundary_next) {
    if (next.size() != 1) fail("boundary node " + std::to_string(start) + " is not manifold");
    if (seen[start]) continue;
    ++loops;
    int n = start;
    for (size_t steps = 0; !seen[n] && steps <= boundary_next.size(); ++steps) {
      seen[n] = true;
      auto it = boundary_next.find(n);
      if (it == boundary_next.end()) {
        fail("boundary chain is open");
        break;
      }
      n = it->second.front();
    }
  }
  // In 3D a loop breaks where it walks a seam or a pole: count its runs of ordinary edges.
  int expected_loops = 0;
  for (const auto& loop : face.loops()) {
    const auto& e = loop.edges;
    int runs = 0;
    for (size_t k = 0; k < e.size(); ++k) {
      bool plain = !e[k].seam && !e[k].degenerate;
      const auto& prev = e[(k + e.size() - 1) % e.size()];
      bool prev_plain = !prev.seam && !prev.degenerate;
      if (plain && !prev_plain) ++runs;
    }
    bool all_plain = std::all_of(e.begin(), e.end(), [](const BoundaryEdge& x) { return !x.seam && !x.degenerate; });
    expected_loops += all_plain ? 1 : runs;
  }
  if (loops != expected_loops)
    fail("boundary has " + std::to_string(loops) + " loops, the face " + std::to_string(expected_loops));
  // Euler characteristic of a sphere with holes: V - E + F = 2 - loops.
  long chi = long(g.xyz.size()) - long(g.rods.size()) + long(g.triangles.size());
  if (chi != 2 - loops) fail("Euler characteristic " + std::to_string(chi));

  // Boundary nodes lie on the face's boundary curves (sampled densely).
  std::vector<std::pair<Vec3, Vec3>> chords;
  for (size_t l = 0; l < face.loops().size(); ++l)
    for (size_t k = 0; k < face.loops()[l].edges.size(); ++k) {
      const auto& e = face.loops()[l].edges[k];
      Vec3 prev = face.edge_point(int(l), int(k), e.t_start);
      for (int i = 1; i <= 4000; ++i) {
        Vec3 p = face.edge_point(int(l), int(k), e.t_start + (e.t_end - e.t_start) * i / 4000.0);
        chords.emplace_back(prev, p);
        prev = p;
      }
    }
  for (const auto& [n, next] : boundary_next) {
    double best = 1e300;
    for (const auto& [a, b] : chords) best = std::min(best, point_segment_distance(g.xyz[n], a, b));
    if (best > 1e-3 * h)
      fail("boundary node " + std::to_string(n) + " is " + std::to_string(best) + " m off the boundary");
  }
  (void)span;
  return problems;
}

}  // namespace forcegrid::testing
