#include "forcegrid/meshing/principal_net.h"

#include <algorithm>
#include <cmath>

namespace forcegrid {

double principal_cell_size(const SizeField& size) {
  return std::clamp(kNetDiagonalShare * size.h_max / std::sqrt(2.0), size.h_min, size.h_max);
}

double principal_stop_ratio(const SizeField& size) {
  return std::clamp(kNetSpacingMargin * size.h_min / principal_cell_size(size), 0.5, 0.95);
}

NetCells net_cells(const Grid& grid) {
  // Each rod's tag, and the triangles on each side of it.
  auto rod_of = [&](int a, int b) {
    const std::array<int, 2> key{std::min(a, b), std::max(a, b)};
    return static_cast<int>(std::lower_bound(grid.rods.begin(), grid.rods.end(), key) - grid.rods.begin());
  };
  std::vector<std::array<int, 2>> sides(grid.rods.size(), {-1, -1});
  std::vector<std::array<int, 3>> tri_rods(grid.triangles.size());
  for (size_t t = 0; t < grid.triangles.size(); ++t)
    for (int k = 0; k < 3; ++k) {
      const int r = rod_of(grid.triangles[t][k], grid.triangles[t][(k + 1) % 3]);
      tri_rods[t][k] = r;
      (sides[r][0] < 0 ? sides[r][0] : sides[r][1]) = static_cast<int>(t);
    }
  auto net_rod = [&](int r) { return grid.rod_tags[r] != RodTag::interior; };
  // A triangle of a cell has exactly one interior rod, the brace, shared with the cell's other half.
  auto brace_of = [&](int t) {
    int brace = -1;
    for (int r : tri_rods[t]) {
      if (net_rod(r)) continue;
      if (brace >= 0) return -1;
      brace = r;
    }
    return brace;
  };
  NetCells cells;
  std::vector<char> paired(grid.triangles.size(), 0);
  for (size_t t = 0; t < grid.triangles.size(); ++t) {
    const int brace = brace_of(static_cast<int>(t));
    if (brace < 0 || paired[t]) continue;
    const int other = sides[brace][0] == static_cast<int>(t) ? sides[brace][1] : sides[brace][0];
    if (other < 0 || paired[other] || brace_of(other) != brace) continue;
    paired[t] = paired[other] = 1;
    cells.quads.push_back({static_cast<int>(t), other});
  }
  cells.other_triangles = static_cast<int>(std::count(paired.begin(), paired.end(), 0));
  return cells;
}

void remove_braces(Grid& grid) {
  const NetCells cells = net_cells(grid);
  std::vector<char> merged(grid.triangles.size(), 0);
  for (const auto& [t, u] : cells.quads) {
    const auto &a = grid.triangles[t], &b = grid.triangles[u];
    // t = (p, q, r) and u = (q, p, far) counter-clockwise: the cell is r, p, far, q.
    auto in_b = [&](int v) { return std::find(b.begin(), b.end(), v) != b.end(); };
    int k = 0;
    while (!(in_b(a[k]) && in_b(a[(k + 1) % 3]))) ++k;
    const int p = a[k], q = a[(k + 1) % 3];  // the brace p-q, in t's counter-clockwise order
    int far = -1;
    for (int v : b)
      if (v != p && v != q) far = v;
    grid.polygons.push_back({a[(k + 2) % 3], p, far, q});
    merged[t] = merged[u] = 1;
  }
  std::vector<std::array<int, 3>> kept;
  for (size_t t = 0; t < grid.triangles.size(); ++t)
    if (!merged[t]) kept.push_back(grid.triangles[t]);
  grid.triangles = std::move(kept);
  rebuild_rods(grid);
}

std::map<int, int> valence_histogram(const Grid& grid) {
  std::map<int, int> h;
  for (int v : node_valence(grid)) ++h[v];
  return h;
}

}  // namespace forcegrid
