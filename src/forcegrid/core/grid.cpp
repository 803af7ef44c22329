#include "forcegrid/core/grid.h"

#include <algorithm>
#include <map>

namespace forcegrid {

std::string_view to_string(RodTag tag) {
  switch (tag) {
    case RodTag::boundary: return "boundary";
    case RodTag::trajectory: return "trajectory";
    case RodTag::interior: break;
  }
  return "interior";
}

void rebuild_rods(Grid& grid) {
  std::map<std::array<int, 2>, RodTag> previous;
  for (size_t i = 0; i < grid.rods.size(); ++i)
    if (i < grid.rod_tags.size() && grid.rod_tags[i] == RodTag::trajectory)
      previous[grid.rods[i]] = RodTag::trajectory;

  std::vector<std::array<int, 3>> edges;  // a, b, triangle count
  edges.reserve(grid.triangles.size() * 3);
  for (const auto& t : grid.triangles)
    for (int k = 0; k < 3; ++k) {
      int a = t[k], b = t[(k + 1) % 3];
      edges.push_back({std::min(a, b), std::max(a, b), 1});
    }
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

std::vector<int> node_valence(const Grid& grid) {
  std::vector<int> valence(grid.xyz.size(), 0);
  for (const auto& r : grid.rods) {
    ++valence[r[0]];
    ++valence[r[1]];
  }
  return valence;
}

std::vector<std::uint8_t> boundary_nodes(const Grid& grid) {
  std::vector<std::array<int, 2>> edges;
  edges.reserve(grid.triangles.size() * 3);
  for (const auto& t : grid.triangles)
    for (int k = 0; k < 3; ++k) {
      int a = t[k], b = t[(k + 1) % 3];
      edges.push_back({std::min(a, b), std::max(a, b)});
    }
  std::sort(edges.begin(), edges.end());
  std::vector<std::uint8_t> on_boundary(grid.xyz.size(), 0);
  for (size_t i = 0; i < edges.size();) {
    size_t j = i;
    while (j < edges.size() && edges[j] == edges[i]) ++j;
    if (j - i == 1) on_boundary[edges[i][0]] = on_boundary[edges[i][1]] = 1;
    i = j;
  }
  return on_boundary;
}

double surface_area(const Grid& grid) {
  double area = 0.0;
  for (const auto& t : grid.triangles)
    area += 0.5 * (grid.xyz[t[1]] - grid.xyz[t[0]]).cross(grid.xyz[t[2]] - grid.xyz[t[0]]).norm();
  return area;
}

}  // namespace forcegrid
