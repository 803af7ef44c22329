#include "forcegrid/meshing/optimize.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "forcegrid/meshing/quality.h"

namespace forcegrid {
namespace {

double orient(const Vec2& a, const Vec2& b, const Vec2& c) {
  return (b.x() - a.x()) * (c.y() - a.y()) - (b.y() - a.y()) * (c.x() - a.x());
}

class Optimizer {
 public:
  Optimizer(const Face& face, FrontMesh& mesh, const std::vector<std::uint8_t>& fixed,
            const std::vector<std::array<int, 2>>& locked, const std::vector<std::uint8_t>& no_valence,
            const OptimizeOptions& options)
      : face_(face), m_(mesh), fixed_(fixed), no_valence_(no_valence), opt_(options) {
    for (const auto& e : locked) locked_.insert({std::min(e[0], e[1]), std::max(e[0], e[1])});
    Vec2 span = face.uv_max() - face.uv_min();
    uv_eps_ = 1e-14 * span.x() * span.y();
    build_adjacency();
    ideal_valence();
  }

  OptimizeResult run() {
    OptimizeResult r;
    r.et_total_before = total_quality();
    for (int round = 0; round < opt_.rounds; ++round) {
      int changed = 0;
      for (int s = 0; s < opt_.smoothing_sweeps; ++s) {
        int moved = smooth_sweep();
        r.moves += moved;
        changed += moved;
      }
      if (opt_.swaps) {
        int swapped = swap_sweep();
        r.swaps += swapped;
        changed += swapped;
      }
      if (changed == 0) break;
    }
    for (int s = 0; s < opt_.smoothing_sweeps; ++s) r.moves += smooth_sweep();
    r.et_total_after = total_quality();
    return r;
  }

 private:
  const Face& face_;
  FrontMesh& m_;
  const std::vector<std::uint8_t>& fixed_;
  const std::vector<std::uint8_t>& no_valence_;
  OptimizeOptions opt_;
  std::set<std::pair<int, int>> locked_;
  std::vector<std::vector<int>> node_tris_;
  std::vector<int> valence_, ideal_;
  double uv_eps_ = 0;

  double tri_quality(const std::array<int, 3>& t) const {
    const Vec3 &a = m_.xyz[t[0]], &b = m_.xyz[t[1]], &c = m_.xyz[t[2]];
    return element_quality(a, b, c, opt_.size.at((a + b + c) / 3.0));
  }
  double total_quality() const {
    double s = 0;
    for (const auto& t : m_.triangles) s += tri_quality(t);
    return s;
  }

  void build_adjacency() {
    node_tris_.assign(m_.uv.size(), {});
    for (int t = 0; t < static_cast<int>(m_.triangles.size()); ++t)
      for (int n : m_.triangles[t]) node_tris_[n].push_back(t);
    std::set<std::pair<int, int>> edges;
    for (const auto& t : m_.triangles)
      for (int k = 0; k < 3; ++k)
        edges.insert({std::min(t[k], t[(k + 1) % 3]), std::max(t[k], t[(k + 1) % 3])});
    valence_.assign(m_.uv.size(), 0);
    for (const auto& e : edges) {
      ++valence_[e.first];
      ++valence_[e.second];
    }
  }

  //! Interior nodes aim at 6 rods; a boundary node at one more than the 60-degree sectors of its
  //! angle (4 on a straight boundary, 3 at a right-angle corner).
  void ideal_valence() {
    std::map<std::pair<int, int>, int> count;
    for (const auto& t : m_.triangles)
      for (int k = 0; k < 3; ++k) ++count[{std::min(t[k], t[(k + 1) % 3]), std::max(t[k], t[(k + 1) % 3])}];
    std::vector<std::uint8_t> on_boundary(m_.uv.size(), 0);
    for (const auto& [e, c] : count)
      if (c == 1) on_boundary[e.first] = on_boundary[e.second] = 1;
    std::vector<double> angle(m_.uv.size(), 0.0);
    for (const auto& t : m_.triangles)
      for (int k = 0; k < 3; ++k) {
        const Vec3& p = m_.xyz[t[k]];
        Vec3 u = m_.xyz[t[(k + 1) % 3]] - p, v = m_.xyz[t[(k + 2) % 3]] - p;
        angle[t[k]] += std::atan2(u.cross(v).norm(), u.dot(v));
      }
    ideal_.assign(m_.uv.size(), 6);
    for (size_t i = 0; i < ideal_.size(); ++i)
      if (on_boundary[i])
        ideal_[i] = std::max(2, static_cast<int>(std::lround(angle[i] / (M_PI / 3.0)))) + 1;
  }

  //! Sum of E(T) over the triangles around node i, and whether they are all positive in (u,v).
  bool local(int i, double& sum) const {
    sum = 0;
    for (int t : node_tris_[i]) {
      const auto& tri = m_.triangles[t];
      if (!(orient(m_.uv[tri[0]], m_.uv[tri[1]], m_.uv[tri[2]]) > uv_eps_)) return false;
      sum += tri_quality(tri);
    }
    return std::isfinite(sum);
  }

  int smooth_sweep() {
    int moved = 0;
    for (int i = 0; i < static_cast<int>(m_.uv.size()); ++i) {
      if (fixed_[i] || node_tris_[i].empty()) continue;
      Vec3 centroid = Vec3::Zero();
      int count = 0;
      for (int t : node_tris_[i])
        for (int n : m_.triangles[t])
          if (n != i) {
            centroid += m_.xyz[n];
            ++count;
          }
      centroid /= count;  // each neighbour counted twice around an interior node: same average
      double before;
      if (!local(i, before)) continue;
      const Vec2 old_uv = m_.uv[i];
      const Vec3 old_xyz = m_.xyz[i];
      for (double step : {1.0, 0.5}) {
        Vec3 target = old_xyz + step * (centroid - old_xyz);
        m_.uv[i] = face_.project(target, old_uv);
        m_.xyz[i] = face_.point(m_.uv[i]);
        double after;
        if (local(i, after) && after < before - 1e-12 * before) {
          ++moved;
          break;
        }
        m_.uv[i] = old_uv;
        m_.xyz[i] = old_xyz;
      }
    }
    return moved;
  }

  int cost(int n, int delta) const {
    if (no_valence_[n]) return 0;
    return std::abs(valence_[n] + delta - ideal_[n]);
  }

  int swap_sweep() {
    // Edge -> (triangle, triangle) for the current triangulation.
    std::map<std::pair<int, int>, std::array<int, 2>> edge_tris;
    for (int t = 0; t < static_cast<int>(m_.triangles.size()); ++t)
      for (int k = 0; k < 3; ++k) {
        int a = m_.triangles[t][k], b = m_.triangles[t][(k + 1) % 3];
        auto key = std::make_pair(std::min(a, b), std::max(a, b));
        auto [it, inserted] = edge_tris.try_emplace(key, std::array<int, 2>{t, -1});
        if (!inserted) it->second[1] = t;
      }
    std::vector<std::uint8_t> touched(m_.triangles.size(), 0);
    int swaps = 0;
    for (const auto& [edge, tris] : edge_tris) {
      if (tris[1] < 0 || touched[tris[0]] || touched[tris[1]] || locked_.count(edge)) continue;
      auto& t1 = m_.triangles[tris[0]];
      auto& t2 = m_.triangles[tris[1]];
      // Rotate t1 to (a, b, c) and t2 to (b, a, d).
      int k1 = 0;
      while (!(t1[k1] == edge.first || t1[k1] == edge.second) ||
             !(t1[(k1 + 1) % 3] == edge.first || t1[(k1 + 1) % 3] == edge.second))
        ++k1;
      int a = t1[k1], b = t1[(k1 + 1) % 3], c = t1[(k1 + 2) % 3];
      int d = -1;
      for (int n : t2)
        if (n != a && n != b) d = n;
      if (d < 0 || c == d) continue;
      auto cd = std::make_pair(std::min(c, d), std::max(c, d));
      if (edge_tris.count(cd)) continue;
      std::array<int, 3> n1{c, a, d}, n2{d, b, c};
      if (!(orient(m_.uv[c], m_.uv[a], m_.uv[d]) > uv_eps_) ||
          !(orient(m_.uv[d], m_.uv[b], m_.uv[c]) > uv_eps_))
        continue;
      int dv = cost(a, -1) + cost(b, -1) + cost(c, 1) + cost(d, 1) - cost(a, 0) - cost(b, 0) -
               cost(c, 0) - cost(d, 0);
      double q1 = tri_quality(t1), q2 = tri_quality(t2);
      double p1 = tri_quality(n1), p2 = tri_quality(n2);
      double old_max = std::max(q1, q2), new_max = std::max(p1, p2);
      bool better = (dv < 0 && new_max <= 1.25 * old_max && new_max < 2.0) ||
                    (dv == 0 && p1 + p2 < q1 + q2 - 1e-9);
      if (!better) continue;
      t1 = n1;
      t2 = n2;
      edge_tris[cd] = tris;  // visited later or not at all: its triangles are touched
      touched[tris[0]] = touched[tris[1]] = 1;
      --valence_[a];
      --valence_[b];
      ++valence_[c];
      ++valence_[d];
      ++swaps;
    }
    if (swaps) {
      build_adjacency();
    }
    return swaps;
  }
};

}  // namespace

OptimizeResult optimize_mesh(const Face& face, FrontMesh& mesh, const std::vector<std::uint8_t>& fixed,
                             const std::vector<std::array<int, 2>>& locked_edges,
                             const std::vector<std::uint8_t>& no_valence,
                             const OptimizeOptions& options) {
  Optimizer o(face, mesh, fixed, locked_edges, no_valence, options);
  return o.run();
}

}  // namespace forcegrid
