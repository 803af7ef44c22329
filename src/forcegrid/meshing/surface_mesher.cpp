#include "forcegrid/meshing/surface_mesher.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numeric>
#include <set>
#include <sstream>

#include "forcegrid/core/errors.h"
#include "forcegrid/core/stopwatch.h"
#include "forcegrid/meshing/boundary_division.h"

namespace forcegrid {
namespace {

//! Above this many expected triangles (some seconds of work), meshing first says how large it is.
constexpr double kLargeGridTriangles = 2e5;

[[noreturn]] void bad_size(const char* what, double value, const char* why) {
  std::ostringstream msg;
  msg << "grid size " << what << " = " << value << " " << why;
  throw InvalidInput(msg.str());
}

}  // namespace

void check_size(const SizeField& s) {
  for (auto [name, value] : {std::pair{"h", s.h}, {"min", s.h_min}, {"max", s.h_max}}) {
    if (!std::isfinite(value)) bad_size(name, value, "is not a finite number");
    if (value <= 0) bad_size(name, value, "must be positive");
  }
  if (s.h_min > s.h) bad_size("min", s.h_min, "is larger than the target size");
  if (s.h_max < s.h) bad_size("max", s.h_max, "is smaller than the target size");
}

void check_size(const Face& face, const SizeField& s) {
  check_size(s);
  const auto bad = bad_size;
  const double extent = face.bounding_box().diagonal();
  if (s.h_min < 1e-6 * extent) bad("min", s.h_min, "is below 1e-6 of the face's extent");
  if (s.h > extent) bad("h", s.h, "is larger than the surface");
  // Bound the work: no more than about 20 million triangles.
  if (expected_triangles(face.area(), s.h_min) > 2e7)
    bad("min", s.h_min, "would need more than 20 million triangles on this face");
}

std::vector<int> merge_coincident_nodes(FrontMesh& mesh, const std::vector<int>& candidates, double tol) {
  const int n = static_cast<int>(mesh.xyz.size());
  std::vector<int> rep(n);
  std::iota(rep.begin(), rep.end(), 0);
  std::vector<int> order = candidates;
  std::sort(order.begin(), order.end(), [&](int a, int b) {
    return mesh.xyz[a].x() != mesh.xyz[b].x() ? mesh.xyz[a].x() < mesh.xyz[b].x() : a < b;
  });
  for (size_t i = 0; i < order.size(); ++i) {
    int a = order[i];
    if (rep[a] != a) continue;
    for (size_t j = i + 1; j < order.size() && mesh.xyz[order[j]].x() - mesh.xyz[a].x() <= tol; ++j) {
      int b = order[j];
      if (rep[b] == b && (mesh.xyz[b] - mesh.xyz[a]).norm() <= tol) rep[b] = a;
    }
  }
  // Resolve to the smallest index of each group, then compact.
  for (int i = 0; i < n; ++i) {
    int r = i;
    while (rep[r] != r) r = rep[r];
    rep[i] = r;
  }
  std::vector<int> used(n, 0);
  std::vector<std::array<int, 3>> triangles;
  for (auto t : mesh.triangles) {
    for (int& v : t) v = rep[v];
    if (t[0] == t[1] || t[1] == t[2] || t[2] == t[0]) continue;
    triangles.push_back(t);
    for (int v : t) used[v] = 1;
  }
  std::vector<int> new_index(n, -1);
  FrontMesh out;
  for (int i = 0; i < n; ++i)
    if (used[i] && rep[i] == i) {
      new_index[i] = static_cast<int>(out.xyz.size());
      out.xyz.push_back(mesh.xyz[i]);
      out.uv.push_back(mesh.uv[i]);
    }
  for (int i = 0; i < n; ++i) new_index[i] = new_index[rep[i]];
  for (auto& t : triangles)
    for (int& v : t) v = new_index[v];
  out.triangles = std::move(triangles);
  mesh = std::move(out);
  return new_index;
}

SurfaceMesh mesh_surface(const Face& face, const MeshOptions& options, Progress& progress) {
  return mesh_surface(face, options, FrontConstraints{}, progress);
}

SurfaceMesh mesh_surface(const Face& face, const MeshOptions& options, const FrontConstraints& guide,
                         Progress& progress) {
  check_size(face, options.size);
  if (const double n = expected_triangles(face.area(), options.size.h); n > kLargeGridTriangles)
    progress.note("meshing " + face.name() + ": about " + std::to_string(static_cast<long>(std::round(n / 1000))) +
                  " thousand triangles at h = " + std::to_string(options.size.h) + " m");
  auto t0 = Clock::now();
  BoundaryDivision division = divide_boundary(face, options.size);
  const double divide_s = seconds_since(t0);
  SurfaceMesh result = mesh_surface(face, options, division, guide, progress);
  result.timings.divide_s += divide_s;
  return result;
}

namespace {

//! The front the advancing front starts from: the division's nodes and loops, then the constraint
//! nodes inside (node_of: each constraint node's index among these nodes) and segments.
struct InitialFront {
  std::vector<Vec2> uv;
  std::vector<Vec3> xyz;
  std::vector<FrontSegment> segments;
  std::vector<int> node_of;  //!< #constraint nodes
};

InitialFront initial_front(const BoundaryDivision& division, const FrontConstraints& guide, double boundary_kind) {
  InitialFront f;
  for (const auto& node : division.nodes) {
    f.uv.push_back(node.uv);
    f.xyz.push_back(node.xyz);
  }
  std::set<std::array<int, 2>> boundary_segments;
  for (const auto& loop : division.loops)
    for (size_t i = 0; i < loop.size(); ++i) {
      const int a = loop[i], b = loop[(i + 1) % loop.size()];
      f.segments.push_back({a, b, boundary_kind, 0});
      boundary_segments.insert({std::min(a, b), std::max(a, b)});
    }
  // Constraint nodes inside follow the boundary's; each constraint segment is front on both sides.
  f.node_of.resize(guide.uv.size());
  for (size_t i = 0; i < guide.uv.size(); ++i) {
    if (i < guide.boundary_node.size() && guide.boundary_node[i] >= 0) {
      f.node_of[i] = guide.boundary_node[i];
      continue;
    }
    f.node_of[i] = static_cast<int>(f.uv.size());
    f.uv.push_back(guide.uv[i]);
    f.xyz.push_back(guide.xyz[i]);
  }
  for (const auto& s : guide.segments) {
    int a = f.node_of[s[0]], b = f.node_of[s[1]];
    // A curve that runs between two neighbouring boundary nodes runs along the boundary: that rod is
    // the boundary's already (front on the inner side only).
    if (boundary_segments.count({std::min(a, b), std::max(a, b)})) continue;
    f.segments.push_back({a, b, guide.kind, 0, true});
    f.segments.push_back({b, a, guide.kind, 0, true});
  }
  return f;
}

//! Where each node of the merged mesh (merged: each front node's index in it) lies on the boundary.
std::vector<BoundaryPlace> boundary_places(const Face& face, const BoundaryDivision& division,
                                           const std::vector<int>& merged, size_t node_count) {
  std::vector<BoundaryPlace> on_boundary(node_count);
  for (size_t i = 0; i < division.nodes.size(); ++i) {
    const BoundaryNode& node = division.nodes[i];
    const auto& loop = face.loops()[node.loop];
    const BoundaryEdge& edge = loop.edges[node.edge];
    if (merged[i] < 0 || edge.seam || edge.degenerate) continue;
    on_boundary[merged[i]].loop = node.loop;
    NodeEdges& e = on_boundary[merged[i]].edges;
    e[0] = edge.edge_index;
    if (node.at_vertex) {
      const BoundaryEdge& prev = loop.edges[(node.edge + loop.edges.size() - 1) % loop.edges.size()];
      if (!prev.seam && !prev.degenerate) e[1] = prev.edge_index;
    }
    if (node.merged_edge >= 0) e[2] = loop.edges[node.merged_edge].edge_index;
  }
  return on_boundary;
}

//! What the optimisation may move: boundary nodes slide along their edge, vertices, pinned nodes,
//! seams, poles and constraint nodes stay, constraint segments stay rods.
MeshConstraints optimisation_constraints(const Face& face, const BoundaryDivision& division, const InitialFront& f,
                                         const FrontConstraints& guide, const std::vector<int>& merged,
                                         size_t node_count) {
  MeshConstraints constraints;
  constraints.sliding.resize(node_count);
  constraints.fixed.assign(node_count, 0);
  for (size_t i = 0; i < division.nodes.size(); ++i) {
    const BoundaryNode& node = division.nodes[i];
    const BoundaryEdge& edge = face.loops()[node.loop].edges[node.edge];
    if (merged[i] < 0) continue;
    if (edge.degenerate) constraints.fixed[merged[i]] = 1;  // a pole: its (u,v) is not unique
    if (node.at_vertex || node.pinned || edge.seam || edge.degenerate) continue;
    constraints.sliding[merged[i]] = {node.loop, node.edge, node.t};
  }
  for (int i : f.node_of) constraints.fixed[merged[i]] = 1;
  for (const auto& s : guide.segments)
    constraints.locked_edges.push_back({merged[f.node_of[s[0]]], merged[f.node_of[s[1]]]});
  return constraints;
}

}  // namespace

SurfaceMesh mesh_surface(const Face& face, const MeshOptions& options, const BoundaryDivision& division,
                         const FrontConstraints& guide, Progress& progress) {
  check_size(face, options.size);
  SurfaceMesh result;
  auto t0 = Clock::now();
  InitialFront f = initial_front(division, guide, options.boundary_kind);
  const int boundary_count = static_cast<int>(division.nodes.size());
  result.boundary_nodes = boundary_count;
  result.timings.divide_s = seconds_since(t0);

  t0 = Clock::now();
  AdvancingFrontOptions af;
  af.size = options.size;
  af.layer_factor = options.layer_factor_per_h * options.size.h;
  af.layer_cap = options.layer_cap;
  af.close_holes = options.close_holes;
  af.max_hole_sides = options.max_hole_sides;
  af.centre_wide_holes = options.centre_wide_holes;
  af.braces_any_length = options.braces_any_length;
  progress.begin("advancing front");
  FrontMesh mesh = advance_front(face, std::move(f.uv), std::move(f.xyz), f.segments, af, progress);
  progress.end();
  result.timings.front_s = seconds_since(t0);

  t0 = Clock::now();
  std::vector<int> candidates(boundary_count);
  std::iota(candidates.begin(), candidates.end(), 0);
  std::vector<int> merged = merge_coincident_nodes(mesh, candidates, 1e-7 * face.bounding_box().diagonal());
  result.timings.merge_s = seconds_since(t0);

  t0 = Clock::now();
  if (options.optimize) {
    OptimizeOptions oo;
    oo.size = options.size;
    oo.rounds = options.optimize_rounds;
    oo.rods_in_range = options.rods_in_range;
    progress.begin("optimisation");
    result.optimization = optimize_mesh(
        face, mesh, optimisation_constraints(face, division, f, guide, merged, mesh.xyz.size()), oo, &progress);
    progress.end();
  }
  result.timings.optimize_s = seconds_since(t0);

  result.grid.on_boundary = boundary_places(face, division, merged, mesh.xyz.size());
  result.grid.xyz = std::move(mesh.xyz);
  result.grid.uv = std::move(mesh.uv);
  result.grid.triangles = std::move(mesh.triangles);
  // Constraint segments are rods tagged trajectory.
  for (const auto& s : guide.segments) {
    int a = merged[f.node_of[s[0]]], b = merged[f.node_of[s[1]]];
    result.grid.rods.push_back({std::min(a, b), std::max(a, b)});
    result.grid.rod_tags.push_back(RodTag::trajectory);
  }
  rebuild_rods(result.grid);
  for (int i : f.node_of) result.constraint_nodes.push_back(merged[i]);
  return result;
}

}  // namespace forcegrid
