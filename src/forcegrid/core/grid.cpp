#include "forcegrid/core/grid.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>

namespace forcegrid {

std::string_view to_string(RodTag tag) {
  switch (tag) {
    case RodTag::boundary:
      return "boundary";
    case RodTag::trajectory:
      return "trajectory";
    case RodTag::interior:
      break;
  }
  return "interior";
}

std::vector<std::array<int, 2>> panel_edges(const Grid& grid) {
  std::vector<std::array<int, 2>> edges;
  edges.reserve(grid.triangles.size() * 3 + grid.polygons.size() * 4);
  for (const auto& t : grid.triangles)
    for (int k = 0; k < 3; ++k) edges.push_back({t[k], t[(k + 1) % 3]});
  for (const auto& p : grid.polygons)
    for (size_t k = 0; k < p.size(); ++k) edges.push_back({p[k], p[(k + 1) % p.size()]});
  return edges;
}

namespace {

//! A triangle whose smallest angle is below this [rad] (0.5 degrees) is flat.
constexpr double kFlatAngle = 0.5 * M_PI / 180.0;

//! Ear clipping of one polygon in the plane of its Newell normal: the triangles of a simple
//! polygon, convex or not (a fan from the first corner where no ear is found).
void clip_ears(const Grid& grid, const std::vector<int>& p, std::vector<std::array<int, 3>>& out) {
  Vec3 normal = Vec3::Zero();
  for (size_t k = 0; k < p.size(); ++k) normal += grid.xyz[p[k]].cross(grid.xyz[p[(k + 1) % p.size()]]);
  if (normal.norm() == 0) normal = Vec3::UnitZ();
  normal.normalize();
  const Vec3 x = (std::abs(normal.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY()).cross(normal).normalized();
  const Vec3 y = normal.cross(x);
  std::vector<Vec2> q;
  for (int v : p) q.emplace_back(grid.xyz[v].dot(x), grid.xyz[v].dot(y));
  auto cross = [](const Vec2& a, const Vec2& b, const Vec2& c) {
    return (b - a).x() * (c - a).y() - (b - a).y() * (c - a).x();
  };
  std::vector<int> left(p.size());
  std::iota(left.begin(), left.end(), 0);
  // Each step cuts off the ear with the largest smallest angle, so that corners on a straight side
  // (a node where a seam or another line meets it) go early and no sliver is left at the end.
  auto smallest_angle = [&](const Vec2& a, const Vec2& b, const Vec2& c) {
    auto angle = [](const Vec2& u, const Vec2& v) {
      return std::atan2(std::abs(u.x() * v.y() - u.y() * v.x()), u.dot(v));
    };
    return std::min({angle(b - a, c - a), angle(a - b, c - b), angle(a - c, b - c)});
  };
  std::vector<std::array<int, 3>> cut;  // corners as indices into p
  while (left.size() > 3) {
    const size_t n = left.size();
    long best = -1;
    double best_angle = -1;
    for (size_t k = 0; k < n; ++k) {
      const int a = left[(k + n - 1) % n], b = left[k], c = left[(k + 1) % n];
      if (cross(q[a], q[b], q[c]) <= 0) continue;  // reflex or straight: not an ear
      bool empty = true;
      for (int o : left)
        if (o != a && o != b && o != c && cross(q[a], q[b], q[o]) > 0 && cross(q[b], q[c], q[o]) > 0 &&
            cross(q[c], q[a], q[o]) > 0)
          empty = false;
      const double angle = smallest_angle(q[a], q[b], q[c]);
      if (empty && angle > best_angle) best_angle = angle, best = static_cast<long>(k);
    }
    if (best < 0) break;
    const size_t k = static_cast<size_t>(best);
    cut.push_back({left[(k + n - 1) % n], left[k], left[(k + 1) % n]});
    left.erase(left.begin() + best);
  }
  for (size_t k = 1; k + 1 < left.size(); ++k) cut.push_back({left[0], left[k], left[k + 1]});
  // A corner on a straight side that was never a tip's neighbour is left to the last triangle, which
  // is then flat (its three corners on one line): flipped with the triangle across its long side, the
  // corner gets a diagonal of its own, where that makes both triangles fatter than the flat one.
  for (size_t t = 0; t < cut.size(); ++t) {
    if (smallest_angle(q[cut[t][0]], q[cut[t][1]], q[cut[t][2]]) > kFlatAngle) continue;
    int k = 0;  // b: the corner opposite the longest side, c -> a as the triangle runs
    double longest = -1;
    for (int i = 0; i < 3; ++i)
      if (const double l = (q[cut[t][(i + 2) % 3]] - q[cut[t][(i + 1) % 3]]).squaredNorm(); l > longest)
        longest = l, k = i;
    const int b = cut[t][k], c = cut[t][(k + 1) % 3], a = cut[t][(k + 2) % 3];
    for (size_t u = 0; u < cut.size(); ++u)
      for (int m = 0; m < 3 && u != t; ++m) {
        if (cut[u][m] != a || cut[u][(m + 1) % 3] != c) continue;  // the triangle across c -> a
        const int x = cut[u][(m + 2) % 3];
        if (cross(q[a], q[b], q[x]) > 0 && cross(q[b], q[c], q[x]) > 0 &&
            std::min(smallest_angle(q[a], q[b], q[x]), smallest_angle(q[b], q[c], q[x])) >
                smallest_angle(q[a], q[b], q[c])) {
          cut[t] = {a, b, x};
          cut[u] = {b, c, x};
        }
        u = cut.size();
        break;
      }
  }
  for (const auto& t : cut) out.push_back({p[t[0]], p[t[1]], p[t[2]]});
}

}  // namespace

std::vector<std::array<int, 3>> panel_triangles(const Grid& grid) {
  std::vector<std::array<int, 3>> out = grid.triangles;
  for (const auto& p : grid.polygons) clip_ears(grid, p, out);
  return out;
}

void rebuild_rods(Grid& grid) {
  std::map<std::array<int, 2>, RodTag> previous;
  for (size_t i = 0; i < grid.rods.size(); ++i)
    if (i < grid.rod_tags.size() && grid.rod_tags[i] == RodTag::trajectory) previous[grid.rods[i]] = RodTag::trajectory;

  std::vector<std::array<int, 3>> edges;  // a, b, panel count
  for (auto [a, b] : panel_edges(grid)) edges.push_back({std::min(a, b), std::max(a, b), 1});
  std::sort(edges.begin(), edges.end());
  grid.rods.clear();
  grid.rod_tags.clear();
  for (size_t i = 0; i < edges.size();) {
    size_t j = i;
    while (j < edges.size() && edges[j][0] == edges[i][0] && edges[j][1] == edges[i][1]) ++j;
    std::array<int, 2> rod{edges[i][0], edges[i][1]};
    RodTag tag = (j - i == 1) ? RodTag::boundary : RodTag::interior;
    if (auto it = previous.find(rod); it != previous.end()) tag = it->second;
    grid.rods.push_back(rod);
    grid.rod_tags.push_back(tag);
    i = j;
  }
}

std::vector<Vec3> node_normals(const Grid& g) {
  std::vector<Vec3> n(g.xyz.size(), Vec3::Zero());
  for (const auto& t : panel_triangles(g)) {
    Vec3 a = (g.xyz[t[1]] - g.xyz[t[0]]).cross(g.xyz[t[2]] - g.xyz[t[0]]);
    for (int k : t) n[k] += n[k].dot(a) < 0 ? Vec3(-a) : a;
  }
  for (auto& v : n)
    if (v.norm() > 0) v.normalize();
  return n;
}

int nearest_node(const std::vector<Vec3>& xyz, const Vec3& x) {
  int best = -1;
  double best_d = 0;
  for (size_t i = 0; i < xyz.size(); ++i)
    if (const double d = (xyz[i] - x).squaredNorm(); best < 0 || d < best_d) best = static_cast<int>(i), best_d = d;
  return best;
}

std::vector<int> node_valence(const Grid& grid) {
  std::vector<int> valence(grid.xyz.size(), 0);
  for (const auto& r : grid.rods) {
    ++valence[r[0]];
    ++valence[r[1]];
  }
  return valence;
}

std::vector<std::array<int, 2>> boundary_edges(const Grid& grid) {
  std::vector<std::array<int, 2>> edges = panel_edges(grid);
  for (auto& e : edges)
    if (e[0] > e[1]) std::swap(e[0], e[1]);
  std::sort(edges.begin(), edges.end());
  std::vector<std::array<int, 2>> once;
  for (size_t i = 0; i < edges.size();) {
    size_t j = i;
    while (j < edges.size() && edges[j] == edges[i]) ++j;
    if (j - i == 1) once.push_back(edges[i]);
    i = j;
  }
  return once;
}

std::vector<std::uint8_t> boundary_nodes(const Grid& grid) {
  std::vector<std::uint8_t> on_boundary(grid.xyz.size(), 0);
  for (const auto& e : boundary_edges(grid)) on_boundary[e[0]] = on_boundary[e[1]] = 1;
  return on_boundary;
}

Box3 bounding_box(const std::vector<Vec3>& points) {
  Box3 box{Vec3::Constant(1e300), Vec3::Constant(-1e300)};
  for (const Vec3& x : points) box.min = box.min.cwiseMin(x), box.max = box.max.cwiseMax(x);
  return box;
}

double surface_area(const Grid& grid) {
  double area = 0.0;
  for (const auto& t : panel_triangles(grid))
    area += 0.5 * (grid.xyz[t[1]] - grid.xyz[t[0]]).cross(grid.xyz[t[2]] - grid.xyz[t[0]]).norm();
  return area;
}

}  // namespace forcegrid
