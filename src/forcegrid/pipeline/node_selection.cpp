#include "forcegrid/pipeline/node_selection.h"

#include <algorithm>
#include <cmath>
#include <set>

#include "forcegrid/core/errors.h"

namespace forcegrid {
namespace {

//! "0 to 4" for a run of whole numbers, else "0, 2, 5".
std::string list_of(const std::set<int>& values) {
  if (values.empty()) return "none";
  if (*values.rbegin() - *values.begin() + 1 == static_cast<int>(values.size()))
    return values.size() == 1 ? std::to_string(*values.begin())
                              : std::to_string(*values.begin()) + " to " + std::to_string(*values.rbegin());
  std::string out;
  for (int v : values) out += (out.empty() ? "" : ", ") + std::to_string(v);
  return out;
}

}  // namespace

void check_selection(const Face& face, const BoundarySelection& sel) {
  const auto& loops = face.loops();
  const std::string where = sel.describe + ": " + sel.key;
  for (int l : sel.loops)
    if (l >= static_cast<int>(loops.size()))
      throw InvalidInput(where + ".loops: loop " + std::to_string(l) + " does not exist (the face has " +
                         (loops.empty()       ? std::string("no boundary: select by points or by where over all nodes")
                          : loops.size() == 1 ? std::string("loop 0 only")
                                              : "loops 0 to " + std::to_string(loops.size() - 1)) +
                         "; see 'forcegrid surfaces')");
  for (int l : sel.loops) {
    const auto& edges = loops[l].edges;
    if (std::all_of(edges.begin(), edges.end(), [](const BoundaryEdge& e) { return e.seam || e.degenerate; }))
      throw InvalidInput(where + ".loops: loop " + std::to_string(l) + " runs along seams and poles only: it is no " +
                         "boundary (select by points = [[x, y, z]], or by where with nodes = \"all\")");
  }
  std::set<int> boundary, seam, pole;
  for (const BoundaryLoop& loop : loops)
    for (const BoundaryEdge& e : loop.edges) (e.degenerate ? pole : e.seam ? seam : boundary).insert(e.edge_index);
  for (int e : sel.edges) {
    if (boundary.count(e)) continue;
    std::string why = seam.count(e)   ? "is the seam of a closed surface, not a boundary edge"
                      : pole.count(e) ? "is the pole of the surface (a point), not a boundary edge"
                                      : "does not exist";
    throw InvalidInput(where + ".edges: edge " + std::to_string(e) + " " + why + " (the face's boundary edges are " +
                       list_of(boundary) + "; see 'forcegrid surfaces')");
  }
}

std::vector<int> select_nodes(const Grid& grid, const std::vector<int>& node_loop,
                              const std::vector<NodeEdges>& node_edges, const BoundarySelection& sel,
                              double* point_distance) {
  const std::vector<std::uint8_t> on_boundary = boundary_nodes(grid);
  std::vector<std::uint8_t> chosen(grid.node_count(), 0);
  for (int i = 0; i < grid.node_count(); ++i) {
    if (sel.where && (on_boundary[i] || sel.all_nodes)) chosen[i] |= (*sel.where)(grid.xyz[i]);
    if (!on_boundary[i]) continue;
    for (int l : sel.loops) chosen[i] |= node_loop[i] == l;
    for (int e : sel.edges)
      chosen[i] |= std::find(node_edges[i].begin(), node_edges[i].end(), e) != node_edges[i].end();
  }
  double farthest = 0;
  for (const Vec3& x : sel.points) {
    const int best = nearest_node(grid.xyz, x);
    if (best < 0) break;
    chosen[best] = 1;
    farthest = std::max(farthest, (grid.xyz[best] - x).norm());
  }
  if (point_distance) *point_distance = farthest;
  std::vector<int> out;
  for (int i = 0; i < grid.node_count(); ++i)
    if (chosen[i]) out.push_back(i);
  if (out.empty())
    throw InvalidInput(sel.describe + (sel.all_nodes ? ": selects no node of the surface"
                                       : sel.key == "support"
                                           ? ": selects no boundary node of the surface (nodes = \"all\" "
                                             "lets where choose among all nodes; points = [[x, y, z]] "
                                             "picks the nearest)"
                                           : ": selects no boundary node of the surface"));
  return out;
}

}  // namespace forcegrid
