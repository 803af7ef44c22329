#include "forcegrid/meshing/principal_net.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "forcegrid/core/union_find.h"
#include "forcegrid/meshing/panel_corner.h"

namespace forcegrid {

double principal_cell_size(const SizeField& size) {
  return std::clamp(kNetDiagonalShare * size.h_max / std::sqrt(2.0), size.h_min, size.h_max);
}

double principal_stop_ratio(const SizeField& size) {
  return std::clamp(kNetSpacingMargin * size.h_min / principal_cell_size(size), 0.5, 0.95);
}

namespace {

//! The angle inside a cell (counter-clockwise) at each of its nodes.
std::vector<double> inner_angles(const Grid& grid, const std::vector<int>& cell, const std::vector<Vec3>& normals) {
  std::vector<double> angles;
  for (size_t k = 0; k < cell.size(); ++k) {
    const int u = cell[(k + cell.size() - 1) % cell.size()], v = cell[k], w = cell[(k + 1) % cell.size()];
    angles.push_back(inner_angle(grid.xyz[u], grid.xyz[v], grid.xyz[w], normals[v]));
  }
  return angles;
}

}  // namespace

NetCells net_cells(const Grid& grid) { return net_cells(grid, node_normals(grid)); }

NetCells net_cells(const Grid& grid, const std::vector<Vec3>& normals) {
  auto rod_of = [&](int a, int b) {
    const std::array<int, 2> key{std::min(a, b), std::max(a, b)};
    return static_cast<int>(std::lower_bound(grid.rods.begin(), grid.rods.end(), key) - grid.rods.begin());
  };
  // Triangles joined across braces (interior rods) make the clusters; a net rod bounds them.
  std::vector<int> first_side(grid.rods.size(), -1);
  UnionFind clusters;
  for (size_t t = 0; t < grid.triangles.size(); ++t) clusters.add();
  for (size_t t = 0; t < grid.triangles.size(); ++t)
    for (int k = 0; k < 3; ++k) {
      const int r = rod_of(grid.triangles[t][k], grid.triangles[t][(k + 1) % 3]);
      if (grid.rod_tags[r] != RodTag::interior) continue;
      if (first_side[r] < 0)
        first_side[r] = static_cast<int>(t);
      else
        clusters.join(first_side[r], static_cast<int>(t));
    }
  std::map<int, std::vector<int>> members;  // by representative, in triangle order
  for (size_t t = 0; t < grid.triangles.size(); ++t) members[clusters.find(static_cast<int>(t))].push_back(t);

  NetCells out;
  for (const auto& [rep, tris] : members) {
    // The cluster's outline: its triangles' edges that no other of its triangles has, a -> b as
    // the triangle runs (counter-clockwise).
    std::set<std::array<int, 2>> edges;
    std::set<int> nodes;
    for (int t : tris)
      for (int k = 0; k < 3; ++k) {
        const int a = grid.triangles[t][k], b = grid.triangles[t][(k + 1) % 3];
        nodes.insert(a);
        if (!edges.erase({b, a})) edges.insert({a, b});
      }
    // A fan round one node inside: every triangle has it, and the outline has every other node.
    std::set<int> outline;
    for (const auto& e : edges) outline.insert(e[0]);
    if (tris.size() >= 4 && tris.size() == edges.size() && outline.size() == edges.size() &&
        nodes.size() == outline.size() + 1 && edges.size() <= kMaxCellSides) {
      ++out.centred_cells;
      continue;
    }
    std::map<int, int> next;
    bool simple = tris.size() >= 2 && edges.size() == nodes.size() && edges.size() <= kMaxCellSides;
    for (const auto& [a, b] : edges) simple = simple && next.emplace(a, b).second;
    std::vector<int> cycle;
    if (simple) {
      cycle.push_back(edges.begin()->at(0));
      while (cycle.size() <= edges.size()) {
        auto it = next.find(cycle.back());
        if (it == next.end()) break;
        if (it->second == cycle.front()) break;
        cycle.push_back(it->second);
      }
      simple = cycle.size() == edges.size();
      for (double angle : inner_angles(grid, cycle, normals))
        simple = simple && angle <= kMaxPanelAngle;  // none reflex
    }
    if (simple) {
      out.cells.push_back(std::move(cycle));
      out.cell_triangles.push_back(tris);
    } else {
      out.other_triangles += static_cast<int>(tris.size());
    }
  }
  return out;
}

int cell_corners(const Grid& grid, const std::vector<int>& cell, const std::vector<Vec3>& normals) {
  int corners = 0;
  for (double angle : inner_angles(grid, cell, normals)) corners += angle < kMaxSideAngle;
  return corners;
}

void remove_braces(Grid& grid) {
  const NetCells cells = net_cells(grid);
  std::vector<char> merged(grid.triangles.size(), 0);
  for (size_t c = 0; c < cells.cells.size(); ++c) {
    grid.polygons.push_back(cells.cells[c]);
    for (int t : cells.cell_triangles[c]) merged[t] = 1;
  }
  std::vector<std::array<int, 3>> kept;
  for (size_t t = 0; t < grid.triangles.size(); ++t)
    if (!merged[t]) kept.push_back(grid.triangles[t]);
  grid.triangles = std::move(kept);
  rebuild_rods(grid);
}

}  // namespace forcegrid
