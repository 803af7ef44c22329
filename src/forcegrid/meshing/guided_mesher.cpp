#include "forcegrid/meshing/guided_mesher.h"

#include <algorithm>
#include <set>

namespace forcegrid {

GuidedMesh mesh_surface_guided(const Face& face, const GuidedMeshOptions& o, const std::vector<GuideCurve>& curves,
                               Progress& progress) {
  check_size(face, o.mesh.size);
  const GuideLayout layout = lay_out_guides(face, o.mesh.size, curves, o.clearance, o.cut_free_ends);
  const BoundaryDivision division = divide_boundary(face, o.mesh.size, layout.pins);

  // Constraint nodes: the layout's nodes that some chain uses; pinned ones are boundary nodes.
  FrontConstraints guide;
  guide.kind = o.trajectory_kind;
  std::vector<int> constraint_of(layout.nodes.size(), -1);
  std::vector<std::vector<int>> chains;
  std::set<std::array<int, 2>> segments;
  for (const auto& chain : layout.chains) {
    std::vector<int> local;
    for (int v : chain) {
      if (constraint_of[v] < 0) {
        const GuideNode& node = layout.nodes[v];
        constraint_of[v] = static_cast<int>(guide.uv.size());
        guide.uv.push_back(node.uv);
        guide.xyz.push_back(node.xyz);
        guide.boundary_node.push_back(node.pin >= 0 ? division.pin_nodes[node.pin] : -1);
      }
      local.push_back(constraint_of[v]);
    }
    for (size_t k = 0; k + 1 < local.size(); ++k) {
      int a = local[k], b = local[k + 1];
      int na = guide.boundary_node[a] >= 0 ? -1 - guide.boundary_node[a] : a;
      int nb = guide.boundary_node[b] >= 0 ? -1 - guide.boundary_node[b] : b;
      if (na == nb || !segments.insert({std::min(na, nb), std::max(na, nb)}).second) continue;
      guide.segments.push_back({a, b});
    }
    chains.push_back(local);
  }

  MeshOptions mo = o.mesh;
  mo.layer_factor_per_h = o.layer_factor / o.mesh.size.h;  // R in metres, as the stress-trajectory paper's R = 10
  mo.layer_cap = 1 << 30;
  mo.boundary_kind = o.boundary_kind;
  GuidedMesh out;
  out.mesh = mesh_surface(face, mo, division, guide, progress);
  for (const auto& local : chains) {
    std::vector<int> nodes;
    for (int i : local) nodes.push_back(out.mesh.constraint_nodes[i]);
    nodes.erase(std::unique(nodes.begin(), nodes.end()), nodes.end());
    if (nodes.size() >= 2) out.curve_nodes.push_back(nodes);
  }
  out.crossings = layout.crossings;
  out.carried_ends = layout.carried_ends;
  out.dropped_pieces = layout.dropped_pieces;
  for (int b : guide.boundary_node) out.boundary_pins += b >= 0;
  return out;
}

}  // namespace forcegrid
