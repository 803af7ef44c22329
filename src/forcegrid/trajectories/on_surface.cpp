#include "forcegrid/trajectories/on_surface.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace forcegrid {
namespace {

//! Shifts b by whole periods to the copy nearest a.
Vec2 nearest_copy(const Vec2& a, Vec2 b, const Vec2& period) {
  for (int d = 0; d < 2; ++d)
    if (period[d] > 0) b[d] -= period[d] * std::round((b[d] - a[d]) / period[d]);
  return b;
}

//! (u,v) of a point of triangle t, corners unwrapped to one copy and a pole corner (no unique u)
//! given the mean u of the other two.
Vec2 uv_in_triangle(const Face& face, const TensorField& f, int t, const Vec3& bary) {
  const auto& tri = f.triangles[t];
  Vec2 c[3];
  bool pole[3];
  for (int k = 0; k < 3; ++k) {
    c[k] = f.uv[tri[k]];
    pole[k] = face.normal(c[k]).squaredNorm() == 0.0;
  }
  int ref = pole[0] ? (pole[1] ? 2 : 1) : 0;
  for (int k = 0; k < 3; ++k) c[k] = nearest_copy(c[ref], c[k], face.periods());
  for (int k = 0; k < 3; ++k)
    if (pole[k]) {
      int a = (k + 1) % 3, b = (k + 2) % 3;
      c[k].x() = 0.5 * (c[a].x() + c[b].x());
    }
  return bary(0) * c[0] + bary(1) * c[1] + bary(2) * c[2];
}

//! Largest turn between chords, and deviation of each chord from the field in the FE triangle of
//! the nearest traced point (c: the traced curve; index: #points, position among its points).
void finish(const TensorField& f, const Trajectory& c, const std::vector<double>& index, SurfaceCurve& s) {
  for (size_t k = 1; k + 1 < s.xyz.size(); ++k) {
    const Vec3 a = s.xyz[k] - s.xyz[k - 1], b = s.xyz[k + 1] - s.xyz[k];
    if (a.norm() > 1e-12 && b.norm() > 1e-12)
      s.max_turn_deg =
          std::max(s.max_turn_deg, std::acos(std::clamp(a.normalized().dot(b.normalized()), -1.0, 1.0)) * 180 / M_PI);
  }
  auto undefined = [](StopReason r) { return r == StopReason::sharp_turn || r == StopReason::isotropic; };
  for (size_t k = 1; k < s.xyz.size(); ++k) {
    if ((k == 1 && undefined(s.stop_start)) || (k + 1 == s.xyz.size() && undefined(s.stop_end))) continue;
    Vec3 chord = s.xyz[k] - s.xyz[k - 1];
    if (chord.norm() < 1e-12) continue;
    size_t i = std::min(c.xyz.size() - 1, static_cast<size_t>(std::lround(0.5 * (index[k] + index[k - 1]))));
    Vec3 d;
    if (!principal_direction(f, c.tri[i], c.bary[i], s.family, 0.0, d)) continue;
    const auto& tri = f.triangles[c.tri[i]];
    Vec3 nrm = (f.xyz[tri[1]] - f.xyz[tri[0]]).cross(f.xyz[tri[2]] - f.xyz[tri[0]]).normalized();
    Vec3 in_plane = chord - chord.dot(nrm) * nrm;
    double cosang = std::abs(in_plane.normalized().dot(d));
    s.max_field_deviation_deg = std::max(s.max_field_deviation_deg, std::acos(std::min(1.0, cosang)) * 180 / M_PI);
  }
}

}  // namespace

double SurfaceCurve::length() const {
  double l = 0;
  for (size_t i = 1; i < xyz.size(); ++i) l += (xyz[i] - xyz[i - 1]).norm();
  return l;
}

std::vector<SurfaceCurve> to_surface(const Face& face, const TensorField& f, const std::vector<Trajectory>& curves,
                                     Family family, const SurfaceCurveOptions& o) {
  std::vector<SurfaceCurve> out;
  const Vec2 period = face.periods();
  for (const Trajectory& c : curves) {
    if (c.xyz.size() < 2) continue;
    // 1. (u,v) through the mesh, joined across the seam.
    std::vector<Vec2> uv;
    for (size_t i = 0; i < c.xyz.size(); ++i) {
      Vec2 p = uv_in_triangle(face, f, c.tri[i], c.bary[i]);
      uv.push_back(i == 0 ? p : nearest_copy(uv.back(), p, period));
    }
    // 2. Fairing in (u,v): ends fixed (a closed curve keeps its start).
    for (int it = 0; it < o.fairing_iterations; ++it) {
      std::vector<Vec2> next = uv;
      for (size_t i = 1; i + 1 < uv.size(); ++i) next[i] = 0.5 * uv[i] + 0.25 * (uv[i - 1] + uv[i + 1]);
      uv = next;
    }
    // 3. Resample by 3D arc length on the exact surface.
    std::vector<Vec3> x(uv.size());
    std::vector<double> arc(uv.size(), 0.0);
    for (size_t i = 0; i < uv.size(); ++i) {
      x[i] = face.point(face.wrap(uv[i]));
      if (i) arc[i] = arc[i - 1] + (x[i] - x[i - 1]).norm();
    }
    SurfaceCurve s;
    s.closed = c.closed;
    s.stop_start = c.stop_start;
    s.stop_end = c.stop_end;
    const int n = std::max(1, static_cast<int>(std::lround(arc.back() / o.resample_step)));
    std::vector<double> source_index;  // position of each new point among the traced points
    size_t j = 1;
    for (int k = 0; k <= n; ++k) {
      double target = arc.back() * k / n;
      while (j + 1 < arc.size() && arc[j] < target) ++j;
      double span = arc[j] - arc[j - 1];
      double w = span > 0 ? std::clamp((target - arc[j - 1]) / span, 0.0, 1.0) : 0.0;
      Vec2 p = (1 - w) * uv[j - 1] + w * uv[j];
      s.uv.push_back(p);
      s.xyz.push_back(face.point(face.wrap(p)));
      source_index.push_back(double(j - 1) + w);
    }
    if (s.closed) {
      s.uv.back() = s.uv.front() + (uv.back() - uv.front());  // same point, continuous (u,v)
      s.xyz.back() = s.xyz.front();
    }
    // 4. Cut where the curve turns sharply: the field turns gradually, so such a turn is the mapping's.
    const double cos_max = std::cos(o.max_turn_deg * M_PI / 180);
    std::vector<size_t> cuts;
    for (size_t k = 1; k + 1 < s.xyz.size(); ++k) {
      const Vec3 a = s.xyz[k] - s.xyz[k - 1], b = s.xyz[k + 1] - s.xyz[k];
      if (a.norm() > 1e-12 && b.norm() > 1e-12 && a.normalized().dot(b.normalized()) < cos_max) cuts.push_back(k);
    }
    size_t first = 0;
    cuts.push_back(s.xyz.size() - 1);
    for (size_t cut : cuts) {
      SurfaceCurve piece;
      piece.family = family;
      piece.closed = s.closed && cuts.size() == 1;
      piece.stop_start = first == 0 ? s.stop_start : StopReason::sharp_turn;
      piece.stop_end = cut + 1 == s.xyz.size() ? s.stop_end : StopReason::sharp_turn;
      piece.uv.assign(s.uv.begin() + first, s.uv.begin() + cut + 1);
      piece.xyz.assign(s.xyz.begin() + first, s.xyz.begin() + cut + 1);
      const std::vector<double> index(source_index.begin() + first, source_index.begin() + cut + 1);
      first = cut;
      if (piece.xyz.size() < 3) continue;  // shorter than two steps
      finish(f, c, index, piece);
      out.push_back(std::move(piece));
    }
  }
  return out;
}

SpacingStats curve_spacing(const std::vector<SurfaceCurve>& curves) {
  std::vector<double> per_curve;
  for (size_t a = 0; a < curves.size(); ++a) {
    std::vector<double> d;
    for (const Vec3& p : curves[a].xyz) {
      double best = std::numeric_limits<double>::infinity();
      for (size_t b = 0; b < curves.size(); ++b)
        if (b != a)
          for (const Vec3& q : curves[b].xyz) best = std::min(best, (p - q).squaredNorm());
      if (std::isfinite(best)) d.push_back(std::sqrt(best));
    }
    if (d.empty()) continue;
    std::nth_element(d.begin(), d.begin() + d.size() / 2, d.end());
    per_curve.push_back(d[d.size() / 2]);
  }
  SpacingStats s;
  if (per_curve.empty()) return s;
  s.min = *std::min_element(per_curve.begin(), per_curve.end());
  for (double v : per_curve) s.mean += v / per_curve.size();
  return s;
}

}  // namespace forcegrid
