#include "forcegrid/meshing/guide_layout.h"

#include "forcegrid/core/union_find.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <unordered_map>

#include "forcegrid/meshing/boundary_locator.h"

namespace forcegrid {
namespace {

constexpr double kMinPiece = 0.75;      //!< shorter pieces (in sizes) guide nothing
constexpr double kMergeDistance = 0.5;  //!< fixed points closer than this many sizes become one
constexpr int kCutBack = -2;            //!< an end node that is none: the piece ends at its last node before it

//! A stretch of a guide curve inside the domain, with its dense samples.
struct Piece {
  std::vector<Vec2> uv;
  std::vector<Vec3> xyz;
  bool closed = false;  //!< the samples go round (the last sample is not repeated)
  int start_pin = -1, end_pin = -1;
};

double orient(const Vec2& a, const Vec2& b, const Vec2& c) {
  return (b.x() - a.x()) * (c.y() - a.y()) - (b.y() - a.y()) * (c.x() - a.x());
}

//! Parameters (s on pq, r on ab) of a proper crossing of segments pq and ab, if there is one.
bool crossing(const Vec2& p, const Vec2& q, const Vec2& a, const Vec2& b, double& s, double& r) {
  double o1 = orient(p, q, a), o2 = orient(p, q, b), o3 = orient(a, b, p), o4 = orient(a, b, q);
  if (!((o1 > 0) != (o2 > 0) && o1 != 0 && o2 != 0 && (o3 > 0) != (o4 > 0) && o3 != 0 && o4 != 0)) return false;
  s = o3 / (o3 - o4);
  r = o1 / (o1 - o2);
  return true;
}

//! Splits a curve where it crosses a seam; the crossing is a pin on both sides of the seam.
std::vector<Piece> split_at_seams(const Face& face, const BoundaryLocator& locator, const GuideCurve& curve,
                                  std::vector<BoundaryPin>& pins) {
  std::vector<Vec2> uv = curve.uv;
  const double tol = 1e-9 * (face.uv_max() - face.uv_min()).norm();
  if (curve.closed && uv.size() > 2 && (face.wrap(uv.front()) - face.wrap(uv.back())).norm() < tol) uv.pop_back();
  const Vec2 period = face.periods(), lo = face.uv_min();
  for (size_t i = 1; i < uv.size(); ++i)  // continuous across the seam
    for (int d = 0; d < 2; ++d)
      if (period[d] > 0) {
        while (uv[i][d] - uv[i - 1][d] > 0.5 * period[d]) uv[i][d] -= period[d];
        while (uv[i][d] - uv[i - 1][d] < -0.5 * period[d]) uv[i][d] += period[d];
      }
  auto cell = [&](const Vec2& p) {
    std::array<double, 2> c{0, 0};
    for (int d = 0; d < 2; ++d)
      if (period[d] > 0) c[d] = std::floor((p[d] - lo[d]) / period[d]);
    return c;
  };
  auto shifted = [&](const Vec2& p, const std::array<double, 2>& c) {
    return Vec2(p.x() - c[0] * period.x(), p.y() - c[1] * period.y());
  };
  std::vector<Piece> pieces(1);
  auto add = [&](const Vec2& p) {
    pieces.back().uv.push_back(p);
    pieces.back().xyz.push_back(face.point(p));
  };
  const size_t n = uv.size() + (curve.closed ? 1 : 0);
  std::array<double, 2> c = cell(uv[0]);
  add(shifted(uv[0], c));
  int crossings = 0;
  for (size_t j = 1; j < n; ++j) {
    const Vec2 a = uv[j - 1];
    Vec2 b = j < uv.size() ? uv[j] : uv[0];
    if (j == uv.size()) {  // the closing chord of a closed curve: continue across the seam like any other
      for (int d = 0; d < 2; ++d)
        if (period[d] > 0) {
          while (b[d] - a[d] > 0.5 * period[d]) b[d] -= period[d];
          while (b[d] - a[d] < -0.5 * period[d]) b[d] += period[d];
        }
    }
    std::array<double, 2> cb = cell(b);
    for (int d = 0; d < 2; ++d) {
      if (cb[d] == c[d] || locator.nearest_on_seam(shifted(a, c)).loop < 0) continue;
      double boundary = lo[d] + std::max(c[d], cb[d]) * period[d];
      double w = (boundary - a[d]) / (b[d] - a[d]);
      Vec2 x = a + w * (b - a);
      x[d] = boundary;
      BoundaryHit hit = locator.nearest_on_seam(shifted(x, c));
      int twin = locator.seam_twin(hit.loop, hit.edge);
      if (twin < 0) continue;
      pieces.back().end_pin = static_cast<int>(pins.size());
      pins.push_back({hit.loop, hit.edge, hit.t});
      pieces.back().uv.push_back(hit.uv);
      pieces.back().xyz.push_back(hit.xyz);
      pieces.emplace_back();
      pieces.back().start_pin = static_cast<int>(pins.size());
      pins.push_back({hit.loop, twin, hit.t});
      pieces.back().uv.push_back(face.edge_uv(hit.loop, twin, hit.t));
      pieces.back().xyz.push_back(hit.xyz);
      c[d] = cb[d];
      ++crossings;
    }
    if (j < uv.size()) add(shifted(b, c));
  }
  if (curve.closed) {
    if (crossings == 0) {
      pieces[0].closed = true;
    } else {  // the last piece runs on into the first
      Piece& last = pieces.back();
      last.uv.insert(last.uv.end(), pieces[0].uv.begin(), pieces[0].uv.end());
      last.xyz.insert(last.xyz.end(), pieces[0].xyz.begin(), pieces[0].xyz.end());
      last.end_pin = pieces[0].end_pin;
      pieces.erase(pieces.begin());
    }
  }
  return pieces;
}

//! Chords of a piece: one per sample of a closed piece (the last back to the first), else one fewer.
size_t segment_count(const Piece& p) { return p.closed ? p.uv.size() : p.uv.size() - 1; }

//! Size-weighted arc length at each sample (in sizes).
std::vector<double> weighted_length(const Piece& p, const SizeField& size) {
  std::vector<double> s(p.xyz.size(), 0.0);
  for (size_t i = 1; i < s.size(); ++i)
    s[i] = s[i - 1] + (p.xyz[i] - p.xyz[i - 1]).norm() * 2.0 / (size.at(p.xyz[i]) + size.at(p.xyz[i - 1]));
  return s;
}

//! The size-weighted arc length s (as weighted_length gives it) at sample k plus a fraction w of the
//! next chord; past the last sample the chord back to the first counts closing (a closed piece).
double length_at(const std::vector<double>& s, double closing, size_t k, double w) {
  const double next = k + 1 < s.size() ? s[k + 1] : s.back() + closing;
  return (1 - w) * s[k] + w * next;
}
//! The same at sample parameter at (index + fraction).
double length_at(const std::vector<double>& s, double closing, double at) {
  const size_t k = std::min(static_cast<size_t>(at), s.size() - 1);
  return length_at(s, closing, k, at - double(k));
}

//! The stretches of a piece where keep holds. on_cut_end(stretch, at, inward, front) may carry an
//! end left by a cut onto something (the boundary); ends that were ends of the piece keep their pins.
template <class OnCutEnd>
std::vector<Piece> cut_piece(const Piece& piece, std::vector<char> keep, OnCutEnd&& on_cut_end) {
  if (std::all_of(keep.begin(), keep.end(), [](char k) { return k; })) return {piece};
  Piece p = piece;
  if (p.closed) {  // start at a cut sample and go round once
    size_t first_cut = std::find(keep.begin(), keep.end(), 0) - keep.begin();
    std::rotate(p.uv.begin(), p.uv.begin() + first_cut, p.uv.end());
    std::rotate(p.xyz.begin(), p.xyz.begin() + first_cut, p.xyz.end());
    std::rotate(keep.begin(), keep.begin() + first_cut, keep.end());
    p.uv.push_back(p.uv.front());
    p.xyz.push_back(p.xyz.front());
    keep.push_back(0);
    p.closed = false;
  }
  std::vector<Piece> out;
  for (size_t a = 0; a < keep.size();) {
    if (!keep[a]) {
      ++a;
      continue;
    }
    size_t b = a;
    while (b + 1 < keep.size() && keep[b + 1]) ++b;
    Piece s;
    s.uv.assign(p.uv.begin() + a, p.uv.begin() + b + 1);
    s.xyz.assign(p.xyz.begin() + a, p.xyz.begin() + b + 1);
    if (a == 0)
      s.start_pin = p.start_pin;
    else if (b > a)
      on_cut_end(s, p, a, a + 1, true);
    if (b + 1 == keep.size())
      s.end_pin = p.end_pin;
    else if (b > a)
      on_cut_end(s, p, b, b - 1, false);
    out.push_back(std::move(s));
    a = b + 1;
  }
  return out;
}

//! Whether sample i of a piece runs along a seam: within distance d of it in 3D at less than 30
//! degrees to it. Such a stretch would double the seam's own nodes (a trajectory along a meridian
//! seam); one that crosses the seam is split there instead (split_at_seams).
bool runs_along_seam(const Face& face, const BoundaryLocator& locator, const Piece& p, size_t i, double d) {
  const size_t n = p.xyz.size();
  if (n < 2) return false;
  const BoundaryHit hit = locator.nearest_on_seam(p.uv[i]);
  if (hit.loop < 0 || (hit.xyz - p.xyz[i]).norm() >= d) return false;
  const BoundaryEdge& e = face.loops()[hit.loop].edges[hit.edge];
  const double dt = 1e-4 * std::abs(e.t_end - e.t_start);
  const Vec3 seam = face.edge_point(hit.loop, hit.edge, std::min(hit.t + dt, std::max(e.t_start, e.t_end))) -
                    face.edge_point(hit.loop, hit.edge, std::max(hit.t - dt, std::min(e.t_start, e.t_end)));
  const Vec3 t = p.xyz[std::min(i + 1, n - 1)] - p.xyz[i > 0 ? i - 1 : 0];
  return std::abs(t.dot(seam)) >= std::cos(M_PI / 6) * t.norm() * seam.norm() && seam.norm() > 0;
}

//! Cuts a piece where it comes closer than `clearance` sizes to the boundary, or runs along a
//! seam as close. An end that runs into the boundary (heading within 60 degrees of the nearest
//! boundary point) is carried onto it and pinned there.
std::vector<Piece> trim_at_boundary(const Face& face, const Piece& piece, const BoundaryLocator& locator,
                                    const SizeField& size, double clearance, std::vector<BoundaryPin>& pins) {
  const size_t n = piece.xyz.size();
  std::vector<char> along_seam(n);
  for (size_t i = 0; i < n; ++i)
    along_seam[i] = runs_along_seam(face, locator, piece, i, clearance * size.at(piece.xyz[i]));
  // Where the piece ends on a pin of the seam it crosses the seam there: the stretch near the seam
  // that leads to that end is the crossing, not a run along the seam, if it is no longer than a
  // crossing at 15 degrees stays within the clearance (clearance / sin 15 degrees) and the piece
  // leaves the seam after it. A piece that zigzags along the seam from pin to pin is cut.
  auto spare_crossing = [&](size_t i, long step) {
    const double reach = clearance * size.at(piece.xyz[i]) / std::sin(M_PI / 12);
    double s = 0;
    long k = static_cast<long>(i);
    for (; k >= 0 && k < static_cast<long>(n) && along_seam[k]; k += step)
      if (k != static_cast<long>(i)) s += (piece.xyz[k] - piece.xyz[k - step]).norm();
    if (s > reach || k < 0 || k >= static_cast<long>(n)) return;
    for (long j = static_cast<long>(i); j != k; j += step) along_seam[j] = 0;
  };
  if (piece.start_pin >= 0) spare_crossing(0, 1);
  if (piece.end_pin >= 0) spare_crossing(n - 1, -1);
  std::vector<char> keep(n);
  for (size_t i = 0; i < n; ++i) {
    bool pinned_end = (i == 0 && piece.start_pin >= 0) || (i + 1 == n && piece.end_pin >= 0);
    keep[i] =
        pinned_end || (locator.nearest(piece.xyz[i]).distance >= clearance * size.at(piece.xyz[i]) && !along_seam[i]);
  }
  return cut_piece(piece, keep, [&](Piece& out, const Piece& p, size_t at, size_t inward, bool front) {
    BoundaryHit hit = locator.nearest(p.xyz[at]);
    Vec3 heading = p.xyz[at] - p.xyz[inward], to_boundary = hit.xyz - p.xyz[at];
    // Only an end cut for the boundary's clearance (not one cut along a seam) goes onto the boundary.
    if (hit.loop < 0 || hit.distance > 1.5 * clearance * size.at(p.xyz[at]) || heading.norm() == 0 ||
        to_boundary.dot(heading) < 0.5 * heading.norm() * to_boundary.norm())
      return;
    int pin = static_cast<int>(pins.size());
    pins.push_back({hit.loop, hit.edge, hit.t});
    if (front) {
      out.uv.insert(out.uv.begin(), hit.uv);
      out.xyz.insert(out.xyz.begin(), hit.xyz);
      out.start_pin = pin;
    } else {
      out.uv.push_back(hit.uv);
      out.xyz.push_back(hit.xyz);
      out.end_pin = pin;
    }
  });
}

//! Segments of the pieces kept so far, bucketed in 3D, for the clearance between pieces.
class SegmentBuckets {
 public:
  explicit SegmentBuckets(double cell) : cell_(cell) {}
  void add(const Piece& p) {
    const size_t m = segment_count(p);
    for (size_t k = 0; k < m; ++k) {
      const Vec3 &a = p.xyz[k], &b = p.xyz[(k + 1) % p.xyz.size()];
      segments_.push_back({a, b});
      auto lo = index(a.cwiseMin(b)), hi = index(a.cwiseMax(b));
      for (long i = lo[0]; i <= hi[0]; ++i)
        for (long j = lo[1]; j <= hi[1]; ++j)
          for (long l = lo[2]; l <= hi[2]; ++l)
            cells_[key({i, j, l})].push_back(static_cast<int>(segments_.size()) - 1);
    }
  }
  //! Whether x (with tangent t) runs within distance d of a kept segment at less than 30 degrees to it.
  bool runs_along(const Vec3& x, const Vec3& t, double d) const {
    auto c = index(x);
    const long r = static_cast<long>(std::ceil(d / cell_));
    for (long i = -r; i <= r; ++i)
      for (long j = -r; j <= r; ++j)
        for (long l = -r; l <= r; ++l) {
          auto it = cells_.find(key({c[0] + i, c[1] + j, c[2] + l}));
          if (it == cells_.end()) continue;
          for (int s : it->second) {
            const auto& [a, b] = segments_[s];
            Vec3 ab = b - a;
            double len2 = ab.squaredNorm();
            double w = len2 > 0 ? std::clamp((x - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
            if ((x - (a + w * ab)).norm() >= d || len2 == 0) continue;
            if (std::abs(t.dot(ab)) >= std::cos(M_PI / 6) * t.norm() * std::sqrt(len2)) return true;
          }
        }
    return false;
  }

 private:
  std::array<long, 3> index(const Vec3& p) const {
    return {static_cast<long>(std::floor(p.x() / cell_)), static_cast<long>(std::floor(p.y() / cell_)),
            static_cast<long>(std::floor(p.z() / cell_))};
  }
  static long long key(const std::array<long, 3>& c) {
    return (static_cast<long long>(c[0] & 0x1FFFFF) << 42) | (static_cast<long long>(c[1] & 0x1FFFFF) << 21) |
           static_cast<long long>(c[2] & 0x1FFFFF);
  }
  double cell_;
  std::vector<std::pair<Vec3, Vec3>> segments_;
  std::unordered_map<long long, std::vector<int>> cells_;
};

//! Cuts a piece where it runs alongside an earlier piece closer than `clearance` sizes (two
//! families nearly parallel, or curves the user drew close): the rods between would be slivers.
std::vector<Piece> keep_clear_of(const Piece& piece, const SegmentBuckets& kept, const SizeField& size,
                                 double clearance) {
  const size_t n = piece.xyz.size();
  std::vector<char> keep(n, 1);
  for (size_t i = 0; i < n; ++i) {
    size_t prev = i > 0 ? i - 1 : (piece.closed ? n - 1 : i), next = i + 1 < n ? i + 1 : (piece.closed ? 0 : i);
    Vec3 t = piece.xyz[next] - piece.xyz[prev];
    if (t.norm() == 0) continue;
    keep[i] = !kept.runs_along(piece.xyz[i], t, clearance * size.at(piece.xyz[i]));
  }
  return cut_piece(piece, keep, [](Piece&, const Piece&, size_t, size_t, bool) {});
}

//! A point of a piece at which it must have a node: an end, or a crossing with another piece.
struct FixedPoint {
  double at;  //!< sample parameter (index + fraction)
  int node;
  bool free_end;
};

class Layout {
 public:
  Layout(const Face& face, const SizeField& size) : face_(face), size_(size) {}

  int new_node(const Vec2& uv, const Vec3& xyz, int pin = -1) {
    out.nodes.push_back({uv, xyz, pin});
    return sets_.add();
  }
  int find(int i) { return sets_.find(i); }
  //! Joins two nodes; a boundary node stays the representative.
  void join(int a, int b) {
    a = find(a), b = find(b);
    if (a == b) return;
    if (out.nodes[b].pin >= 0 && out.nodes[a].pin < 0) std::swap(a, b);
    sets_.join(a, b);
  }
  int pin_node(int pin, const Piece& p, size_t sample) {
    auto it = pin_nodes_.find(pin);
    if (it != pin_nodes_.end()) return it->second;
    return pin_nodes_[pin] = new_node(p.uv[sample], p.xyz[sample], pin);
  }

  //! The (u,v) at sample parameter at (round a closed piece, past its last sample).
  static Vec2 uv_at(const Piece& p, double at) {
    const size_t n = p.uv.size();
    if (p.closed) {
      at = std::fmod(at, double(n));
      size_t i = std::min(static_cast<size_t>(at), n - 1);
      double w = at - double(i);
      return (1 - w) * p.uv[i] + w * p.uv[(i + 1) % n];
    }
    size_t i = std::min(static_cast<size_t>(at), n - 2);
    double w = at - double(i);
    return (1 - w) * p.uv[i] + w * p.uv[i + 1];
  }

  //! Nodes along a piece between fixed points a and b (exclusive), by 3D arc length.
  void divide_span(const Piece& p, const FixedPoint& a, const FixedPoint& b, std::vector<int>& chain) {
    const size_t n = p.uv.size();
    auto sample = [&](size_t k) { return k % n; };
    std::vector<double> t{a.at}, h;
    std::vector<Vec3> x{face_.point(face_.wrap(uv_at(p, a.at)))};
    for (double k = std::floor(a.at) + 1; k < b.at; k += 1) {
      t.push_back(k);
      x.push_back(p.xyz[sample(static_cast<size_t>(k))]);
    }
    t.push_back(b.at);
    x.push_back(face_.point(face_.wrap(uv_at(p, b.at))));
    double weighted = 0;
    for (size_t i = 0; i < x.size(); ++i) h.push_back(size_.at(x[i]));
    for (size_t i = 1; i < x.size(); ++i) weighted += (x[i] - x[i - 1]).norm() * 2.0 / (h[i] + h[i - 1]);
    int segments = std::max(1, static_cast<int>(std::lround(weighted)));
    std::vector<double> params = divide_by_arc_length(t, x, h, segments);
    for (size_t k = 1; k + 1 < params.size(); ++k) {
      Vec2 uv = uv_at(p, params[k]);
      chain.push_back(new_node(uv, face_.point(face_.wrap(uv))));
    }
  }

  GuideLayout out;

 private:
  const Face& face_;
  const SizeField& size_;
  UnionFind sets_;  // nodes joined into one
  std::map<int, int> pin_nodes_;
};

//! The chain of a closed piece: round from its first fixed point back to it, fixed points closer
//! than kMergeDistance joined; with none, at least three rods round. s: its size-weighted arc
//! length at each sample, closing: that of the chord from the last sample back to the first.
std::vector<int> closed_chain(const Face& face, const Piece& p, std::vector<FixedPoint> f, const std::vector<double>& s,
                              double closing, Layout& layout) {
  const size_t n = p.uv.size();
  auto s_at = [&](double at) { return length_at(s, closing, at); };
  std::vector<int> chain;
  const double total = s.back() + closing;
  if (f.empty()) {  // a closed curve with no crossing: at least three rods round
    int segments = std::max(3, static_cast<int>(std::lround(total)));
    for (int k = 0; k < segments; ++k) {
      double target = total * k / segments;
      size_t j = std::upper_bound(s.begin(), s.end(), target) - s.begin();
      double at = j >= n ? double(n - 1) + (target - s.back()) / std::max(closing, 1e-300)
                         : double(j - 1) + (target - s[j - 1]) / std::max(s[j] - s[j - 1], 1e-300);
      Vec2 uv = layout.uv_at(p, at);
      chain.push_back(layout.new_node(uv, face.point(face.wrap(uv))));
    }
    chain.push_back(chain.front());
    return chain;
  }
  // Round from the first crossing back to it.
  FixedPoint back = f.front();
  back.at += double(n);
  f.push_back(back);
  auto s_round = [&](double at) { return at >= double(n) ? s_at(at - double(n)) + total : s_at(at); };
  std::vector<FixedPoint> kept{f.front()};
  for (size_t k = 1; k < f.size(); ++k) {
    if (s_round(f[k].at) - s_round(kept.back().at) < kMergeDistance)
      layout.join(kept.back().node, f[k].node);
    else
      kept.push_back(f[k]);
  }
  if (kept.size() == 1)
    kept.push_back(back);
  else
    kept.back().node = back.node;
  chain.push_back(kept.front().node);
  for (size_t k = 0; k + 1 < kept.size(); ++k) {
    layout.divide_span(p, kept[k], kept[k + 1], chain);
    chain.push_back(kept[k + 1].node);
  }
  return chain;
}

//! The chains with their joined nodes resolved into layout.out; a chain crossing an earlier one
//! without a shared node is left out (counted as dropped).
void accept_chains(const std::vector<std::vector<int>>& chains, Layout& layout) {
  std::vector<std::array<int, 2>> accepted;
  for (auto chain : chains) {
    for (int& v : chain) v = layout.find(v);
    chain.erase(std::unique(chain.begin(), chain.end()), chain.end());
    if (chain.size() < 2 || (chain.size() == 2 && chain.front() == chain.back())) {
      ++layout.out.dropped_pieces;
      continue;
    }
    bool crosses = false;
    for (size_t k = 0; k + 1 < chain.size() && !crosses; ++k) {
      int a = chain[k], b = chain[k + 1];
      const Vec2 &pa = layout.out.nodes[a].uv, &pb = layout.out.nodes[b].uv;
      for (size_t m = 0; m < accepted.size() && !crosses; ++m) {
        auto [c, d] = accepted[m];
        if (c == a || c == b || d == a || d == b) continue;
        double s, r;
        crosses = crossing(pa, pb, layout.out.nodes[c].uv, layout.out.nodes[d].uv, s, r);
      }
    }
    if (crosses) {
      ++layout.out.dropped_pieces;
      continue;
    }
    for (size_t k = 0; k + 1 < chain.size(); ++k) accepted.push_back({chain[k], chain[k + 1]});
    layout.out.chains.push_back(chain);
  }
}

//! Proper crossings of two pieces in (u,v): each a new node, a fixed point of both. Returns how many.
int mark_crossings(const Face& face, const std::vector<Piece>& pieces, Layout& layout,
                   std::vector<std::vector<FixedPoint>>& fixed) {
  int crossings = 0;
  std::vector<Eigen::AlignedBox2d> boxes;
  for (const Piece& p : pieces) {
    Eigen::AlignedBox2d b;
    for (const Vec2& q : p.uv) b.extend(q);
    boxes.push_back(b);
  }
  for (size_t i = 0; i < pieces.size(); ++i)
    for (size_t j = i + 1; j < pieces.size(); ++j) {
      if (!boxes[i].intersects(boxes[j])) continue;
      const Piece &P = pieces[i], &Q = pieces[j];
      for (size_t a = 0; a < segment_count(P); ++a) {
        const Vec2 &p0 = P.uv[a], &p1 = P.uv[(a + 1) % P.uv.size()];
        Eigen::AlignedBox2d sa;
        sa.extend(p0);
        sa.extend(p1);
        if (!sa.intersects(boxes[j])) continue;
        for (size_t b = 0; b < segment_count(Q); ++b) {
          const Vec2 &q0 = Q.uv[b], &q1 = Q.uv[(b + 1) % Q.uv.size()];
          double s, r;
          if (!crossing(p0, p1, q0, q1, s, r)) continue;
          Vec2 uv = p0 + s * (p1 - p0);
          int node = layout.new_node(uv, face.point(face.wrap(uv)));
          fixed[i].push_back({double(a) + s, node, false});
          fixed[j].push_back({double(b) + r, node, false});
          ++crossings;
        }
      }
    }
  return crossings;
}

//! The point of a piece other than skip_a and skip_b nearest x, if one lies within kMergeDistance
//! sizes: its piece j (else pieces.size()), chord b and fraction r.
struct NearestPiece {
  size_t j, b = 0;
  double r = 0;
};
NearestPiece nearest_piece(const std::vector<Piece>& pieces, const SizeField& size, const Vec3& x, size_t skip_a,
                           size_t skip_b) {
  NearestPiece out{pieces.size()};
  double best = kMergeDistance * size.at(x);
  for (size_t j = 0; j < pieces.size(); ++j) {
    if (j == skip_a || j == skip_b) continue;
    const Piece& Q = pieces[j];
    for (size_t b = 0; b < segment_count(Q); ++b) {
      const Vec3 &q0 = Q.xyz[b], &q1 = Q.xyz[(b + 1) % Q.xyz.size()];
      const Vec3 e = q1 - q0;
      const double r = e.squaredNorm() > 0 ? std::clamp((x - q0).dot(e) / e.squaredNorm(), 0.0, 1.0) : 0.0;
      if (const double d = (x - (q0 + r * e)).norm(); d < best) best = d, out = {j, b, r};
    }
  }
  return out;
}

//! A free end that stops short of another piece (a trajectory stopped by the spacing rule just before
//! it would cross, or meet, another) is carried onto it: the nearest point there becomes a node of
//! both (a fixed point of the other piece), and end_nodes holds it; two free ends that face each
//! other share one node (shared_end: it does not give way to a crossing next to it), on a third piece
//! where one passes as close; an end near no piece is cut back where cut_free_ends asks. Returns how
//! many ends were carried.
int carry_free_ends(const Face& face, const SizeField& size, const std::vector<Piece>& pieces, bool cut_free_ends,
                    Layout& layout, std::vector<std::vector<FixedPoint>>& fixed,
                    std::vector<std::array<int, 2>>& end_nodes, std::vector<std::array<char, 2>>& shared_end) {
  int carried = 0;
  // A node on piece j at chord b, fraction r, a fixed point of it; or, where j already has a fixed
  // point within kMergeDistance there, that point's node (reuse_near) or none (-1).
  auto node_on = [&](const NearestPiece& n, bool reuse_near) {
    const Piece& Q = pieces[n.j];
    const std::vector<double> sq = weighted_length(Q, size);
    const double at_q = length_at(sq, 0.0, n.b, n.r);
    for (const FixedPoint& fp : fixed[n.j])
      if (std::abs(length_at(sq, 0.0, fp.at) - at_q) < kMergeDistance) return reuse_near ? fp.node : -1;
    const Vec2 uv = (1 - n.r) * Q.uv[n.b] + n.r * Q.uv[(n.b + 1) % Q.uv.size()];
    const int node = layout.new_node(uv, face.point(face.wrap(uv)));
    fixed[n.j].push_back({double(n.b) + n.r, node, false});
    return node;
  };
  for (size_t i = 0; i < pieces.size(); ++i) {
    const Piece& p = pieces[i];
    if (p.closed) continue;
    for (int side = 0; side < 2; ++side) {
      if ((side == 0 ? p.start_pin : p.end_pin) >= 0 || end_nodes[i][side] >= 0) continue;
      const Vec3& x = side == 0 ? p.xyz.front() : p.xyz.back();
      const NearestPiece near = nearest_piece(pieces, size, x, i, i);
      const auto& [best_j, best_b, best_r] = near;
      if (best_j == pieces.size()) {
        if (cut_free_ends) end_nodes[i][side] = kCutBack;
        continue;
      }
      const Piece& Q = pieces[best_j];
      ++carried;
      // Two free ends that face each other meet at one node, the end of both (neither gives way).
      const std::vector<double> sq = weighted_length(Q, size);
      const double at_q = length_at(sq, 0.0, best_b, best_r);
      const int q_side = Q.closed ? -1 : at_q < kMergeDistance ? 0 : sq.back() - at_q < kMergeDistance ? 1 : -1;
      if (q_side >= 0 && (q_side == 0 ? Q.start_pin : Q.end_pin) < 0) {
        int& q_end = end_nodes[best_j][q_side];
        if (q_end < 0) {
          const size_t k = q_side == 0 ? 0 : Q.uv.size() - 1;
          // Where a third piece passes as close, the two ends meet on it (at its node there, if it
          // has one): else they would end beside it, with a short rod across.
          const NearestPiece third = nearest_piece(pieces, size, Q.xyz[k], i, best_j);
          q_end = third.j < pieces.size() ? node_on(third, true) : layout.new_node(Q.uv[k], Q.xyz[k]);
          shared_end[best_j][q_side] = 1;
        }
        end_nodes[i][side] = q_end;
        shared_end[i][side] = 1;
        continue;
      }
      // Where the end would land beside a node the other piece has already (a crossing, another
      // end), joining the two would bend one of the lines, and a free end there would make
      // slivers: the piece is cut back to its last node before the end instead.
      const int node = node_on(near, false);
      if (node < 0) {
        --carried;
        end_nodes[i][side] = kCutBack;
        continue;
      }
      end_nodes[i][side] = node;
    }
  }
  return carried;
}

//! The curves' pieces the layout keeps: split at seams, trimmed at the boundary, clear of the
//! pieces of the curves before (out counts the ones too short to keep).
std::vector<Piece> layout_pieces(const Face& face, const BoundaryLocator& locator, const SizeField& size,
                                 double clearance, const std::vector<GuideCurve>& curves, GuideLayout& out) {
  std::vector<Piece> pieces;
  SegmentBuckets kept(size.h);
  for (const GuideCurve& c : curves) {
    if (c.uv.size() < 2) continue;
    std::vector<Piece> of_curve;
    for (const Piece& p : split_at_seams(face, locator, c, out.pins))
      for (const Piece& q : trim_at_boundary(face, p, locator, size, clearance, out.pins))
        for (Piece& r : keep_clear_of(q, kept, size, clearance)) {
          std::vector<double> s = weighted_length(r, size);
          double length = s.back() + (r.closed ? (r.xyz.back() - r.xyz.front()).norm() / size.at(r.xyz[0]) : 0.0);
          if (r.uv.size() < 2 || length < kMinPiece) {
            ++out.dropped_pieces;
            continue;
          }
          of_curve.push_back(std::move(r));
        }
    for (Piece& p : of_curve) {  // a curve keeps clear of the curves before it, not of itself
      kept.add(p);
      pieces.push_back(std::move(p));
    }
  }

  return pieces;
}

//! The chain of nodes of open piece i: its ends (pinned, carried or free) and fixed points in order
//! (f, sorted), close ones joined, the spans between divided; empty when nothing is left of it.
std::vector<int> open_chain(const Piece& p, size_t i, std::vector<FixedPoint> f, const std::vector<double>& s,
                            const std::vector<std::array<int, 2>>& end_nodes,
                            const std::vector<std::array<char, 2>>& shared_end, Layout& layout) {
  const size_t n = p.uv.size();
  auto s_at = [&](double at) { return length_at(s, 0.0, at); };
  std::vector<int> chain;
  auto end_point = [&](int side) {
    const int pin = side == 0 ? p.start_pin : p.end_pin;
    const size_t sample = side == 0 ? 0 : n - 1;
    if (pin >= 0) return FixedPoint{double(sample), layout.pin_node(pin, p, sample), false};
    // A carried end may still give way to a crossing next to it, as a free end does.
    if (end_nodes[i][side] >= 0) return FixedPoint{double(sample), end_nodes[i][side], !shared_end[i][side]};
    return FixedPoint{double(sample), layout.new_node(p.uv[sample], p.xyz[sample]), true};
  };
  if (end_nodes[i][0] != kCutBack) f.insert(f.begin(), end_point(0));
  if (end_nodes[i][1] != kCutBack) f.push_back(end_point(1));
  if (f.empty()) {
    return {};
  }
  std::vector<FixedPoint> kept{f.front()};
  for (size_t k = 1; k < f.size(); ++k) {
    if (s_at(f[k].at) - s_at(kept.back().at) >= kMergeDistance) {
      kept.push_back(f[k]);
    } else if (kept.back().free_end) {  // a free end next to a crossing: the piece starts there
      kept.back() = f[k];
    } else if (f[k].free_end) {  // the piece ends at the previous fixed point
    } else {
      layout.join(kept.back().node, f[k].node);
    }
  }
  if (kept.size() < 2) {
    return {};
  }
  chain.push_back(kept.front().node);
  for (size_t k = 0; k + 1 < kept.size(); ++k) {
    layout.divide_span(p, kept[k], kept[k + 1], chain);
    chain.push_back(kept[k + 1].node);
  }
  return chain;
}

}  // namespace

GuideLayout lay_out_guides(const Face& face, const SizeField& size, const std::vector<GuideCurve>& curves,
                           double clearance, bool cut_free_ends) {
  const double spacing = std::max(1e-9, size.h_min / 8.0);
  BoundaryLocator locator(face, spacing);
  Layout layout(face, size);
  GuideLayout& out = layout.out;
  std::vector<Piece> pieces = layout_pieces(face, locator, size, clearance, curves, out);

  std::vector<std::vector<FixedPoint>> fixed(pieces.size());
  out.crossings = mark_crossings(face, pieces, layout, fixed);

  std::vector<std::array<int, 2>> end_nodes(pieces.size(), {-1, -1});
  std::vector<std::array<char, 2>> shared_end(pieces.size(), {0, 0});
  out.carried_ends = carry_free_ends(face, size, pieces, cut_free_ends, layout, fixed, end_nodes, shared_end);

  // Each piece: its fixed points in order, close ones joined, the spans between divided.
  std::vector<std::vector<int>> chains;
  for (size_t i = 0; i < pieces.size(); ++i) {
    const Piece& p = pieces[i];
    std::vector<FixedPoint> f = fixed[i];
    std::sort(f.begin(), f.end(), [](const FixedPoint& a, const FixedPoint& b) { return a.at < b.at; });
    std::vector<double> s = weighted_length(p, size);
    if (p.closed) {
      const double closing =
          (p.xyz.back() - p.xyz.front()).norm() * 2.0 / (size.at(p.xyz.back()) + size.at(p.xyz.front()));
      chains.push_back(closed_chain(face, p, f, s, closing, layout));
      continue;
    }
    std::vector<int> chain = open_chain(p, i, std::move(f), s, end_nodes, shared_end, layout);
    if (chain.empty())
      ++out.dropped_pieces;
    else
      chains.push_back(std::move(chain));
  }

  accept_chains(chains, layout);
  return out;
}

}  // namespace forcegrid
