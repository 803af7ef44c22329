#include "forcegrid/meshing/guided_mesher.h"

#include <algorithm>
#include <cmath>

#include "forcegrid/meshing/boundary_division.h"

namespace forcegrid {
namespace {

//! Distance from p to the face's boundary, from the boundary division's polygon [m].
double boundary_distance(const Vec3& p, const BoundaryDivision& d) {
  double best = 1e300;
  for (const auto& loop : d.loops)
    for (size_t i = 0; i < loop.size(); ++i) {
      const Vec3 &a = d.nodes[loop[i]].xyz, &b = d.nodes[loop[(i + 1) % loop.size()]].xyz;
      Vec3 ab = b - a;
      double t = ab.squaredNorm() > 0 ? std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0) : 0.0;
      best = std::min(best, (p - (a + t * ab)).norm());
    }
  return best;
}

}  // namespace

GuidedMesh mesh_surface_guided(const Face& face, const GuidedMeshOptions& o, const std::vector<GuideCurve>& curves,
                               Progress& progress) {
  check_size(face, o.mesh.size);
  const BoundaryDivision boundary = divide_boundary(face, o.mesh.size);
  FrontConstraints guide;
  guide.kind = o.trajectory_kind;
  std::vector<std::vector<int>> curve_local;
  for (const GuideCurve& c : curves) {
    // Dense samples, trimmed where closer than half a size to the boundary.
    std::vector<Vec2> uv;
    std::vector<Vec3> x;
    for (const Vec2& p : c.uv) {
      Vec3 q = face.point(face.wrap(p));
      if (boundary_distance(q, boundary) < 0.5 * o.mesh.size.at(q)) {
        if (!uv.empty()) break;  // leaves the domain's interior: keep the first stretch only
        continue;
      }
      uv.push_back(p);
      x.push_back(q);
    }
    if (uv.size() < 2) {
      curve_local.emplace_back();
      continue;
    }
    const bool closed = c.closed && uv.size() == c.uv.size();
    std::vector<double> t(uv.size()), h(uv.size());
    for (size_t i = 0; i < uv.size(); ++i) {
      t[i] = double(i);
      h[i] = o.mesh.size.at(x[i]);
    }
    double weighted = 0;
    for (size_t i = 1; i < x.size(); ++i) weighted += (x[i] - x[i - 1]).norm() * 2.0 / (h[i] + h[i - 1]);
    const int n = std::max(closed ? 3 : 1, static_cast<int>(std::lround(weighted)));
    if (!closed && weighted < 0.75) {  // shorter than a rod: nothing to guide
      curve_local.emplace_back();
      continue;
    }
    std::vector<double> params = divide_by_arc_length(t, x, h, n);
    std::vector<int> local;
    const size_t count = closed ? params.size() - 1 : params.size();
    for (size_t k = 0; k < count; ++k) {
      size_t i = std::min(uv.size() - 2, static_cast<size_t>(params[k]));
      double w = params[k] - double(i);
      Vec2 p = face.wrap((1 - w) * uv[i] + w * uv[i + 1]);
      local.push_back(static_cast<int>(guide.uv.size()));
      guide.uv.push_back(p);
      guide.xyz.push_back(face.point(p));
    }
    for (size_t k = 0; k + 1 < local.size(); ++k) guide.segments.push_back({local[k], local[k + 1]});
    if (closed) guide.segments.push_back({local.back(), local.front()});
    curve_local.push_back(local);
  }
  MeshOptions mo = o.mesh;
  mo.layer_factor_per_h = o.layer_factor / o.mesh.size.h;  // R in metres, as the seed's R = 10
  mo.layer_cap = 1 << 30;
  GuidedMesh out;
  out.mesh = mesh_surface(face, mo, guide, progress);
  for (const auto& local : curve_local) {
    std::vector<int> nodes;
    for (int i : local) nodes.push_back(out.mesh.constraint_nodes[i]);
    out.curve_nodes.push_back(nodes);
  }
  return out;
}

}  // namespace forcegrid
