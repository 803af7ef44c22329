#include "forcegrid/quadgrid/discrete_surface.h"

#include <algorithm>
#include <cmath>
#include <map>

#include "forcegrid/meshing/surface_mesher.h"

namespace forcegrid {
namespace {

//! The boundary loops of a cut surface's triangles: directed edges without a twin, chained.
std::vector<std::vector<int>> boundary_loops(const std::vector<std::array<int, 3>>& triangles, size_t vertex_count) {
  std::map<std::pair<int, int>, int> directed;
  for (const auto& t : triangles)
    for (int k = 0; k < 3; ++k) directed[{t[k], t[(k + 1) % 3]}] = 1;
  std::map<int, int> next;
  for (const auto& [e, _] : directed)
    if (!directed.count({e.second, e.first})) next[e.first] = e.second;
  std::vector<std::vector<int>> loops;
  std::vector<char> used(vertex_count, 0);
  for (const auto& [start, _] : next) {
    if (used[start]) continue;
    std::vector<int> loop;
    for (int v = start; !used[v]; v = next.at(v)) {
      used[v] = 1;
      loop.push_back(v);
      if (!next.count(v)) break;
    }
    loops.push_back(std::move(loop));
  }
  return loops;
}

}  // namespace

DiscreteSurface discrete_surface(const Face& face, double cell, Progress& progress) {
  MeshOptions o;
  o.size = {cell, 0.6 * cell, 1.6 * cell, {}};
  o.optimize_rounds = 2;
  SurfaceMesh mesh = mesh_surface(face, o, progress);
  const Grid& g = mesh.grid;
  const Vec2 periods = face.periods();

  // Each triangle takes the periodic images of its corners that keep it compact; a node gets one
  // copy per image it is used with (two along a seam). Poles stay one vertex: flattening works on
  // the 3D triangles only.
  DiscreteSurface s;
  std::map<int, const BoundaryEdge*> edge_of;  // face edge index -> the edge
  for (const auto& loop : face.loops())
    for (const auto& be : loop.edges) edge_of[be.edge_index] = &be;
  // Whether a node lies on a pole (a degenerate edge) or on a real edge (neither seam nor pole).
  std::vector<char> pole(g.xyz.size(), 0), real(g.xyz.size(), 0);
  for (size_t i = 0; i < g.xyz.size(); ++i)
    for (int ei : g.on_boundary[i].edges) {
      auto it = edge_of.find(ei);
      if (it == edge_of.end()) continue;
      pole[i] |= it->second->degenerate;
      real[i] |= !it->second->seam && !it->second->degenerate;
    }
  std::map<std::array<int, 3>, int> copy;  // (node, shift in u, shift in v) -> vertex
  for (const auto& t : g.triangles) {
    std::array<Vec2, 3> uv{g.uv[t[0]], g.uv[t[1]], g.uv[t[2]]};
    std::array<std::array<int, 2>, 3> shift{};
    for (int d = 0; d < 2; ++d) {
      const double period = periods[d];
      if (period <= 0) continue;
      // Into [lo, lo + period) first, so that the cut runs along the seam and nothing else moves.
      const double base = face.uv_min()[d];
      for (int k = 0; k < 3; ++k) {
        double w = std::fmod(uv[k][d] - base, period);
        if (w < 0) w += period;
        if (period - w < 1e-12 * period) w = 0;
        uv[k][d] = base + w;
      }
      double lo = 1e300, hi = -1e300;
      for (int k = 0; k < 3; ++k)
        if (!pole[t[k]]) lo = std::min(lo, uv[k][d]), hi = std::max(hi, uv[k][d]);
      if (hi - lo <= 0.5 * period) continue;
      for (int k = 0; k < 3; ++k)
        if (!pole[t[k]] && uv[k][d] < 0.5 * (lo + hi)) uv[k][d] += period, shift[k][d] = 1;
    }
    std::array<int, 3> tri;
    for (int k = 0; k < 3; ++k) {
      auto [it, fresh] = copy.emplace(std::array<int, 3>{t[k], shift[k][0], shift[k][1]}, s.vertex_count());
      if (fresh) {
        s.xyz.push_back(g.xyz[t[k]]);
        s.uv.push_back(uv[k]);
        s.node.push_back(t[k]);
        const NodeEdges& e = g.on_boundary[t[k]].edges;
        s.on_boundary.push_back(real[t[k]]);
        s.corner.push_back(e[0] >= 0 && e[1] >= 0 && e[0] != e[1]);
        s.pole.push_back(pole[t[k]] || face.normal(g.uv[t[k]]).squaredNorm() == 0);
      }
      tri[k] = it->second;
    }
    s.triangles.push_back(tri);
  }

  // On a seam: the nodes with a copy on each side.
  std::vector<int> copies(g.xyz.size(), 0);
  for (int n : s.node) ++copies[n];
  for (int n : s.node) s.on_seam.push_back(copies[n] > 1);
  s.loops = boundary_loops(s.triangles, s.xyz.size());
  return s;
}

std::optional<DiscreteSurface> seams_closed(const DiscreteSurface& cut) {
  bool any_seam = false;
  for (auto v : cut.on_seam) any_seam |= v != 0;
  if (!any_seam) return std::nullopt;
  DiscreteSurface s;
  std::map<int, int> vertex_of_node;
  std::vector<int> index(cut.vertex_count());
  for (int v = 0; v < cut.vertex_count(); ++v) {
    auto [it, fresh] = vertex_of_node.emplace(cut.node[v], s.vertex_count());
    index[v] = it->second;
    if (!fresh) continue;
    s.xyz.push_back(cut.xyz[v]);
    s.uv.push_back(cut.uv[v]);
    s.node.push_back(cut.node[v]);
    s.on_boundary.push_back(cut.on_boundary[v]);
    s.corner.push_back(cut.corner[v] && !cut.on_seam[v]);  // a seam's end is no corner once closed
    s.on_seam.push_back(cut.on_seam[v]);
    s.pole.push_back(cut.pole[v]);
  }
  for (const auto& t : cut.triangles) s.triangles.push_back({index[t[0]], index[t[1]], index[t[2]]});
  s.loops = boundary_loops(s.triangles, s.xyz.size());
  // Euler: V - E + F = 2 - 2 handles - loops; a surface in the plane has no handle and a boundary.
  std::map<std::pair<int, int>, int> edges;
  for (const auto& t : s.triangles)
    for (int k = 0; k < 3; ++k) ++edges[{std::min(t[k], t[(k + 1) % 3]), std::max(t[k], t[(k + 1) % 3])}];
  bool manifold = true;
  for (const auto& [e, count] : edges) manifold &= count <= 2;
  const long euler = long(s.xyz.size()) - long(edges.size()) + long(s.triangles.size());
  if (!manifold || s.loops.empty() || euler != 2 - long(s.loops.size())) return std::nullopt;
  return s;
}

SurfaceLocator::SurfaceLocator(const DiscreteSurface& surface, const Vec2& periods) : s_(surface), periods_(periods) {
  Vec2 hi = Vec2::Constant(-1e300);
  lo_ = Vec2::Constant(1e300);
  for (const Vec2& p : s_.uv) lo_ = lo_.cwiseMin(p), hi = hi.cwiseMax(p);
  const double n = std::sqrt(std::max<size_t>(1, s_.triangles.size()));
  nx_ = ny_ = std::max(1, static_cast<int>(n));
  cell_ = ((hi - lo_) / double(nx_)).cwiseMax(Vec2::Constant(1e-12));
  buckets_.resize(size_t(nx_) * ny_);
  for (size_t t = 0; t < s_.triangles.size(); ++t) {
    Vec2 a = Vec2::Constant(1e300), b = Vec2::Constant(-1e300);
    for (int v : s_.triangles[t]) a = a.cwiseMin(s_.uv[v]), b = b.cwiseMax(s_.uv[v]);
    const int i0 = std::clamp(int((a.x() - lo_.x()) / cell_.x()), 0, nx_ - 1),
              i1 = std::clamp(int((b.x() - lo_.x()) / cell_.x()), 0, nx_ - 1);
    const int j0 = std::clamp(int((a.y() - lo_.y()) / cell_.y()), 0, ny_ - 1),
              j1 = std::clamp(int((b.y() - lo_.y()) / cell_.y()), 0, ny_ - 1);
    for (int i = i0; i <= i1; ++i)
      for (int j = j0; j <= j1; ++j) buckets_[size_t(i) * ny_ + j].push_back(static_cast<int>(t));
  }
}

int SurfaceLocator::locate_once(const Vec2& uv, Vec3& bary) const {
  const double fx = (uv.x() - lo_.x()) / cell_.x(), fy = (uv.y() - lo_.y()) / cell_.y();
  if (!(fx >= 0 && fy >= 0 && fx <= nx_ && fy <= ny_)) return -1;
  const int i = std::min(int(fx), nx_ - 1), j = std::min(int(fy), ny_ - 1);
  int best = -1;
  double best_min = -1e300;
  for (int t : buckets_[size_t(i) * ny_ + j]) {
    const auto& tri = s_.triangles[t];
    const Vec2 &a = s_.uv[tri[0]], &b = s_.uv[tri[1]], &c = s_.uv[tri[2]];
    const double area = (b - a).x() * (c - a).y() - (b - a).y() * (c - a).x();
    if (area == 0) continue;
    auto cross = [](const Vec2& p, const Vec2& q, const Vec2& r) {
      return (q - p).x() * (r - p).y() - (q - p).y() * (r - p).x();
    };
    Vec3 w(cross(uv, b, c) / area, cross(a, uv, c) / area, cross(a, b, uv) / area);
    if (w.minCoeff() > best_min) best_min = w.minCoeff(), best = t, bary = w;
  }
  return best_min >= -1e-9 ? best : -1;
}

int SurfaceLocator::locate(const Vec2& uv, Vec3& bary) const {
  for (int su : {0, -1, 1})
    for (int sv : {0, -1, 1}) {
      if ((su && periods_.x() <= 0) || (sv && periods_.y() <= 0)) continue;
      const int t = locate_once(uv + Vec2(su * periods_.x(), sv * periods_.y()), bary);
      if (t >= 0) return t;
    }
  return -1;
}

}  // namespace forcegrid
