#include "forcegrid/meshing/boundary_locator.h"

#include <algorithm>
#include <cmath>

namespace forcegrid {

BoundaryLocator::BoundaryLocator(const Face& face, double spacing) : face_(face) {
  const auto& loops = face.loops();
  for (int l = 0; l < static_cast<int>(loops.size()); ++l)
    for (int k = 0; k < static_cast<int>(loops[l].edges.size()); ++k) {
      const BoundaryEdge& e = loops[l].edges[k];
      if (e.degenerate) continue;
      int n = std::clamp(static_cast<int>(e.length / spacing), 16, 20000);
      auto& list = e.seam ? seam_ : real_;
      for (int i = 0; i <= n; ++i) {
        double t = e.t_start + (e.t_end - e.t_start) * i / n;
        list.push_back({l, k, t, face.edge_point(l, k, t), face.edge_uv(l, k, t)});
      }
    }
}

BoundaryHit BoundaryLocator::refine(const Sample& s, double dt, bool in_uv, const Vec3& x, const Vec2& uv) const {
  const BoundaryEdge& e = face_.loops()[s.loop].edges[s.edge];
  double lo = std::max(std::min(e.t_start, e.t_end), s.t - dt), hi = std::min(std::max(e.t_start, e.t_end), s.t + dt);
  auto distance = [&](double t) {
    return in_uv ? (face_.edge_uv(s.loop, s.edge, t) - uv).norm() : (face_.edge_point(s.loop, s.edge, t) - x).norm();
  };
  // Golden-section search: the distance is unimodal within one sample step either side.
  const double g = 0.5 * (std::sqrt(5.0) - 1.0);
  double a = hi - g * (hi - lo), b = lo + g * (hi - lo), fa = distance(a), fb = distance(b);
  for (int it = 0; it < 40; ++it) {
    if (fa < fb) {
      hi = b, b = a, fb = fa, a = hi - g * (hi - lo), fa = distance(a);
    } else {
      lo = a, a = b, fa = fb, b = lo + g * (hi - lo), fb = distance(b);
    }
  }
  BoundaryHit hit;
  hit.loop = s.loop;
  hit.edge = s.edge;
  hit.t = 0.5 * (lo + hi);
  hit.xyz = face_.edge_point(s.loop, s.edge, hit.t);
  hit.uv = face_.edge_uv(s.loop, s.edge, hit.t);
  hit.distance = distance(hit.t);
  return hit;
}

namespace {

template <class List, class Metric>
size_t nearest_sample(const List& list, Metric&& metric) {
  size_t best = 0;
  double best_d = 1e300;
  for (size_t i = 0; i < list.size(); ++i) {
    double d = metric(list[i]);
    if (d < best_d) best_d = d, best = i;
  }
  return best;
}

//! Parameter step between sample i and its neighbours on the same edge.
template <class List>
double sample_step(const List& list, size_t i) {
  double dt = 0;
  if (i > 0 && list[i - 1].loop == list[i].loop && list[i - 1].edge == list[i].edge)
    dt = std::abs(list[i].t - list[i - 1].t);
  if (i + 1 < list.size() && list[i + 1].loop == list[i].loop && list[i + 1].edge == list[i].edge)
    dt = std::max(dt, std::abs(list[i + 1].t - list[i].t));
  return dt;
}

}  // namespace

BoundaryHit BoundaryLocator::nearest(const Vec3& x) const {
  if (real_.empty()) return {};
  size_t i = nearest_sample(real_, [&](const Sample& s) { return (s.xyz - x).squaredNorm(); });
  return refine(real_[i], sample_step(real_, i), false, x, Vec2::Zero());
}

BoundaryHit BoundaryLocator::nearest_on_seam(const Vec2& uv) const {
  if (seam_.empty()) return {};
  size_t i = nearest_sample(seam_, [&](const Sample& s) { return (s.uv - uv).squaredNorm(); });
  return refine(seam_[i], sample_step(seam_, i), true, Vec3::Zero(), uv);
}

int BoundaryLocator::seam_twin(int loop, int edge) const {
  const auto& edges = face_.loops()[loop].edges;
  for (int k = 0; k < static_cast<int>(edges.size()); ++k)
    if (k != edge && edges[k].seam && edges[k].edge_index == edges[edge].edge_index) return k;
  return -1;
}

}  // namespace forcegrid
