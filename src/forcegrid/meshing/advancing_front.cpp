#include "forcegrid/meshing/advancing_front.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <queue>
#include <sstream>
#include <unordered_map>
#include <unordered_set>
#include <utility>

#include "forcegrid/core/errors.h"
#include "forcegrid/meshing/panel_corner.h"
#include "forcegrid/meshing/quality.h"

namespace forcegrid {
namespace {

//! A new node closer than this multiple of the target size to a front node is refused: the
//! triangle then closes on the existing node, which keeps converging fronts from making short rods.
constexpr double kNodeClearance = 0.75;

//! Where a front segment cannot advance, the triangles with a corner within kRecoveryRadius target
//! sizes of it (times the number of tries there) are taken out and that patch meshed again, at most
//! kMaxRecoveries times in all.
constexpr double kRecoveryRadius = 1.5;
constexpr int kMaxRecoveries = 8;

//! A front node inside a candidate triangle, or a front segment across its sides, by more than this
//! multiple of the target size in the triangle's tangent plane refuses it, whatever (u,v) says.
constexpr double kTangentMargin = 0.02;

double orient(const Vec2& a, const Vec2& b, const Vec2& c) {
  return (b.x() - a.x()) * (c.y() - a.y()) - (b.y() - a.y()) * (c.x() - a.x());
}

//! Proper crossing of segments pq and rs in the plane (touching at an end does not count).
bool segments_cross(const Vec2& p, const Vec2& q, const Vec2& r, const Vec2& s, double eps) {
  double o1 = orient(p, q, r), o2 = orient(p, q, s), o3 = orient(r, s, p), o4 = orient(r, s, q);
  return ((o1 > eps && o2 < -eps) || (o1 < -eps && o2 > eps)) && ((o3 > eps && o4 < -eps) || (o3 < -eps && o4 > eps));
}

double point_segment_distance(const Vec3& p, const Vec3& a, const Vec3& b) {
  Vec3 ab = b - a;
  double len2 = ab.squaredNorm();
  double t = len2 > 0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (p - (a + t * ab)).norm();
}

//! The surface near a triangle seen in its tangent plane: (u,v) can be far from its 3D shape near a
//! pole, where one triangle may span a wide range of u, so the front's tests in (u,v) are repeated
//! here for what lies clearly inside or clearly across (by more than margin), where the two views
//! disagree only because (u,v) misrepresents the surface.
class TangentView {
 public:
  TangentView(const Vec3& origin, const Vec3& along, const Vec3& normal, double margin)
      : origin_(origin), normal_(normal.normalized()), margin_(margin) {
    e1_ = (along - along.dot(normal_) * normal_).normalized();
    e2_ = normal_.cross(e1_);
  }
  //! Whether a point with surface normal n belongs to this view (its side of the surface); a pole,
  //! which has no normal, belongs to every view near it.
  bool sees(const Vec3& n) const { return n.dot(normal_) > 0.5 || n.squaredNorm() == 0.0; }
  Vec2 operator()(const Vec3& x) const { return {(x - origin_).dot(e1_), (x - origin_).dot(e2_)}; }
  //! q lies inside triangle (a, b, c) (counter-clockwise) by more than the margin from each side.
  bool clearly_inside(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& q) const {
    return beyond(a, b, q) > margin_ && beyond(b, c, q) > margin_ && beyond(c, a, q) > margin_;
  }
  //! Segments pq and rs cross with each end more than the margin from the other's line.
  bool clearly_cross(const Vec2& p, const Vec2& q, const Vec2& r, const Vec2& s) const {
    auto opposite = [&](double x, double y) { return (x > margin_ && y < -margin_) || (x < -margin_ && y > margin_); };
    return opposite(beyond(p, q, r), beyond(p, q, s)) && opposite(beyond(r, s, p), beyond(r, s, q));
  }

 private:
  Vec3 origin_, normal_, e1_, e2_;
  double margin_;
  //! Signed distance of x to the left of the line a -> b.
  static double beyond(const Vec2& a, const Vec2& b, const Vec2& x) {
    double len = (b - a).norm();
    return len > 0 ? orient(a, b, x) / len : 0.0;
  }
};

//! Buckets of the parameter plane holding front nodes and segments, for local queries.
class UvBins {
 public:
  UvBins(const Vec2& lo, const Vec2& hi, int nu, int nv)
      : lo_(lo),
        nu_(nu),
        nv_(nv),
        inv_(nu / std::max(hi.x() - lo.x(), 1e-300), nv / std::max(hi.y() - lo.y(), 1e-300)),
        nodes_(nu * nv),
        segments_(nu * nv) {}

  void add_node(int id, const Vec2& p) { nodes_[cell(ix(p.x()), iy(p.y()))].push_back(id); }
  void add_segment(int id, const Vec2& p, const Vec2& q) {
    for_cells(p.cwiseMin(q), p.cwiseMax(q), [&](int c) { segments_[c].push_back(id); });
  }
  template <class F>
  void nodes_in(const Vec2& lo, const Vec2& hi, F&& f) const {
    for_cells(lo, hi, [&](int c) {
      for (int id : nodes_[c]) f(id);
    });
  }
  template <class F>
  void segments_in(const Vec2& lo, const Vec2& hi, F&& f) const {
    for_cells(lo, hi, [&](int c) {
      for (int id : segments_[c]) f(id);
    });
  }
  //! Drops ids for which dead(id) holds from every bucket (amortised clean-up).
  template <class F>
  void compact_segments(F&& dead) {
    for (auto& v : segments_) v.erase(std::remove_if(v.begin(), v.end(), dead), v.end());
  }

 private:
  Vec2 lo_;
  int nu_, nv_;
  Vec2 inv_;
  std::vector<std::vector<int>> nodes_, segments_;
  int ix(double u) const { return std::clamp(static_cast<int>((u - lo_.x()) * inv_.x()), 0, nu_ - 1); }
  int iy(double v) const { return std::clamp(static_cast<int>((v - lo_.y()) * inv_.y()), 0, nv_ - 1); }
  int cell(int i, int j) const { return j * nu_ + i; }
  template <class F>
  void for_cells(const Vec2& lo, const Vec2& hi, F&& f) const {
    int i0 = ix(lo.x()), i1 = ix(hi.x()), j0 = iy(lo.y()), j1 = iy(hi.y());
    for (int j = j0; j <= j1; ++j)
      for (int i = i0; i <= i1; ++i) f(cell(i, j));
  }
};

struct Segment {
  int a, b;
  double kind;
  int layer;
  double rho;
  int retries = 0;
  bool alive = true;
};

struct Candidate {
  double quality;
  int node;  //!< existing node, or -1 for the new point
  Vec2 uv;
  Vec3 xyz;
};

class Front {
 public:
  Front(const Face& face, std::vector<Vec2> uv, std::vector<Vec3> xyz, const AdvancingFrontOptions& options)
      : face_(face), opt_(options), bins_(make_bins(face, options)) {
    mesh_.uv = std::move(uv);
    mesh_.xyz = std::move(xyz);
    input_nodes_ = mesh_.uv.size();
    front_count_.assign(mesh_.uv.size(), 0);
    in_bins_.assign(mesh_.uv.size(), 0);
    outgoing_.assign(mesh_.uv.size(), {});
    for (const Vec2& p : mesh_.uv) normal_.push_back(face_.normal(p));
    Vec2 span = face.uv_max() - face.uv_min();
    uv_eps_ = 1e-12 * span.x() * span.y();
  }

  //! Adds a -> b; an opposite segment b -> a already in the front cancels with it, unless
  //! both_sides (a constraint curve is front on both of its sides from the start).
  void add(int a, int b, double kind, int layer, bool both_sides = false) {
    if (both_sides) constraints_.insert(pair_key(std::min(a, b), std::max(a, b)));
    auto key = pair_key(b, a);
    if (auto it = index_.find(key); !both_sides && it != index_.end()) {  // the two cancel
      kill(it->second);
      return;
    }
    Segment s{a, b, kind, layer, 0.0};
    s.rho = kind + (mesh_.xyz[a] - mesh_.xyz[b]).norm() + std::min(layer, opt_.layer_cap) * opt_.layer_factor;
    int id = static_cast<int>(segments_.size());
    segments_.push_back(s);
    index_[pair_key(a, b)] = id;
    ++front_count_[a];
    ++front_count_[b];
    outgoing_[a].push_back(id);
    for (int n : {a, b})
      if (!in_bins_[n]) {
        in_bins_[n] = 1;
        bins_.add_node(n, mesh_.uv[n]);
      }
    bins_.add_segment(id, mesh_.uv[a], mesh_.uv[b]);
    queue_.push({s.rho, id});
    ++alive_;
  }

  FrontMesh run(Progress& progress) {
    input_segments_ = segments_.size();
    const double expected = std::max(1.0, expected_triangles(face_.area(), opt_.size.h));
    const size_t limit = static_cast<size_t>(20.0 * expected_triangles(face_.area(), opt_.size.h_min)) + 10000;
    size_t steps = 0;
    do {
      mesh_until_closed(progress, expected, limit, steps);
    } while (recoveries_ < kMaxRecoveries && reopen_folds());
    if (recoveries_ > 0) drop_orphans();
    return std::move(mesh_);
  }

 private:
  void mesh_until_closed(Progress& progress, double expected, size_t limit, size_t& steps) {
    while (alive_ > 0) {
      if (queue_.empty()) throw MeshingError("advancing front: queue exhausted with open front");
      auto [rho, id] = queue_.top();
      queue_.pop();
      Segment& s = segments_[id];
      if (!s.alive || rho != s.rho) continue;
      if (!advance(id)) {
        if (++segments_[id].retries > 4) {
          if (recoveries_ < kMaxRecoveries && recover(id)) {
            if (segments_[id].alive) {  // a side with no triangle behind it: try it again after the patch
              segments_[id].retries = 0;
              queue_.push({segments_[id].rho, id});
            }
            continue;
          }
          const Vec3& p = mesh_.xyz[segments_[id].a];
          std::ostringstream msg;
          msg << "advancing front could not close near (" << p.x() << ", " << p.y() << ", " << p.z() << ")";
          throw MeshingError(msg.str());
        }
        segments_[id].rho += 1000.0;
        queue_.push({segments_[id].rho, id});
        continue;
      }
      if (mesh_.triangles.size() > limit) throw MeshingError("advancing front: too many elements");
      if ((++steps & 255) == 0) {
        progress.update(std::min(1.0, mesh_.triangles.size() / expected));
        if (dead_ > 4 * alive_ + 1024) {
          bins_.compact_segments([&](int sid) { return !segments_[sid].alive; });
          dead_ = 0;
        }
      }
    }
  }

  const Face& face_;
  AdvancingFrontOptions opt_;
  UvBins bins_;
  FrontMesh mesh_;
  std::vector<Segment> segments_;
  std::unordered_map<std::uint64_t, int> index_;
  std::vector<int> front_count_;
  std::vector<std::vector<int>> outgoing_;  //!< #nodes: ids of the segments from the node (dead ones too)
  std::vector<std::uint8_t> in_bins_;
  std::vector<Vec3> normal_;  //!< surface normal at each node (zero at a pole)
  std::priority_queue<std::pair<double, int>, std::vector<std::pair<double, int>>, std::greater<>> queue_;
  int alive_ = 0, dead_ = 0;
  double uv_eps_ = 0.0;
  std::unordered_set<std::uint64_t> constraints_;  //!< undirected keys of the segments given as front on both sides
  int recoveries_ = 0;
  std::vector<std::pair<Vec3, int>> recovered_at_;  //!< where recoveries were made, and how often there
  size_t input_nodes_ = 0;
  size_t input_segments_ = 0;  //!< the segments given (boundary and constraints), before the front's own

  //! Takes out the triangles with a corner near the segment that could not advance (the radius grows
  //! with each try at the same place) and puts their sides back into the front, constraint sides on
  //! both of theirs; false if there was none to take out.
  bool recover(int id) {
    const Segment& s = segments_[id];
    return recover_near(0.5 * (mesh_.xyz[s.a] + mesh_.xyz[s.b]), s.kind);
  }

  //! A closed front can still have left a triangle folded against the surface (its corners' normals
  //! say so), where a hole closed across a pole or a seam: the patch round the first one is taken
  //! out and meshed again. False if there is none.
  bool reopen_folds() {
    for (const auto& t : mesh_.triangles) {
      const auto [n, s] = normals(t[0], t[1], mesh_.xyz[t[2]], normal_[t[2]]);
      if (n.dot(s) < 0 || orient(mesh_.uv[t[0]], mesh_.uv[t[1]], mesh_.uv[t[2]]) <= 0)
        return recover_near((mesh_.xyz[t[0]] + mesh_.xyz[t[1]] + mesh_.xyz[t[2]]) / 3.0, 0.0);
    }
    return false;
  }

  bool recover_near(const Vec3& mid, double kind) {
    const double target = opt_.size.at(mid);
    int tries = 1;
    for (auto& [at, n] : recovered_at_)
      if ((at - mid).norm() < 2 * kRecoveryRadius * target) tries = ++n;
    if (tries == 1) recovered_at_.push_back({mid, 1});
    const double radius = kRecoveryRadius * tries * target;
    std::vector<std::array<int, 3>> kept, out;
    for (const auto& t : mesh_.triangles) {
      bool near = false;
      for (int v : t) near = near || (mesh_.xyz[v] - mid).norm() < radius;
      (near ? out : kept).push_back(t);
    }
    if (out.empty()) return false;
    ++recoveries_;
    mesh_.triangles = std::move(kept);
    for (const auto& t : out)
      for (int k = 0; k < 3; ++k) {
        const int a = t[k], b = t[(k + 1) % 3];
        add(a, b, kind, 0, constraints_.count(pair_key(std::min(a, b), std::max(a, b))) > 0);
      }
    return true;
  }

  //! Removes the nodes the mesher made that no triangle uses any more (after a recovery).
  void drop_orphans() {
    std::vector<int> used(mesh_.uv.size(), 0), renumber(mesh_.uv.size(), -1);
    for (const auto& t : mesh_.triangles)
      for (int v : t) used[v] = 1;
    FrontMesh kept;
    for (size_t i = 0; i < mesh_.uv.size(); ++i)
      if (i < input_nodes_ || used[i]) {
        renumber[i] = static_cast<int>(kept.uv.size());
        kept.uv.push_back(mesh_.uv[i]);
        kept.xyz.push_back(mesh_.xyz[i]);
      }
    for (auto& t : mesh_.triangles)
      for (int& v : t) v = renumber[v];
    kept.triangles = std::move(mesh_.triangles);
    mesh_ = std::move(kept);
  }

  static std::uint64_t pair_key(int a, int b) {
    return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(a)) << 32) | static_cast<std::uint32_t>(b);
  }

  static UvBins make_bins(const Face& face, const AdvancingFrontOptions& o) {
    // Bucket counts from the 3D lengths of the middle iso-lines, about one bucket per target size.
    Vec2 lo = face.uv_min(), hi = face.uv_max();
    auto iso_length = [&](bool along_u) {
      double total = 0;
      for (int line = 1; line <= 3; ++line) {
        double f = line / 4.0;
        Vec3 prev;
        for (int i = 0; i <= 32; ++i) {
          double g = i / 32.0;
          Vec2 uv = along_u ? Vec2(lo.x() + g * (hi.x() - lo.x()), lo.y() + f * (hi.y() - lo.y()))
                            : Vec2(lo.x() + f * (hi.x() - lo.x()), lo.y() + g * (hi.y() - lo.y()));
          Vec3 p = face.point(uv);
          if (i > 0) total += (p - prev).norm();
          prev = p;
        }
      }
      return total / 3.0;
    };
    int nu = std::clamp(static_cast<int>(iso_length(true) / o.size.h), 1, 400);
    int nv = std::clamp(static_cast<int>(iso_length(false) / o.size.h), 1, 400);
    Vec2 pad = 1e-9 * (hi - lo);
    return UvBins(lo - pad, hi + pad, nu, nv);
  }

  void kill(int id) {
    Segment& s = segments_[id];
    s.alive = false;
    index_.erase(pair_key(s.a, s.b));
    --front_count_[s.a];
    --front_count_[s.b];
    --alive_;
    ++dead_;
  }

  //! uv box that holds the surface disc of radius r around uv (from the metric there).
  void uv_box(const Vec2& uv, double r, Vec2& lo, Vec2& hi) const {
    Vec3 p, ru, rv;
    face_.derivatives(uv, p, ru, rv);
    Mat2 M;
    M << ru.dot(ru), ru.dot(rv), ru.dot(rv), rv.dot(rv);
    double det = M.determinant();
    Vec2 half;
    if (det > 1e-300 * (1 + M.trace() * M.trace())) {
      Mat2 inv = M.inverse();
      half = {r * std::sqrt(std::max(inv(0, 0), 0.0)), r * std::sqrt(std::max(inv(1, 1), 0.0))};
    } else {
      half = face_.uv_max() - face_.uv_min();
    }
    half *= 1.2;
    lo = uv - half;
    hi = uv + half;
  }

  //! New point for base a->b: the apex of the isosceles triangle with sides d on the surface.
  bool ideal_point(int a, int b, double d, double height_scale, Vec2& uv_out, Vec3& xyz_out) const {
    const Vec2 &ua = mesh_.uv[a], &ub = mesh_.uv[b];
    const Vec3 &xa = mesh_.xyz[a], &xb = mesh_.xyz[b];
    Vec2 e = ub - ua;
    Vec2 left_uv(-e.y(), e.x());
    Vec2 m = 0.5 * (ua + ub);
    Vec3 p, ru, rv;
    face_.derivatives(m, p, ru, rv);
    Vec3 n = ru.cross(rv);
    if (n.norm() < 1e-12 * (ru.squaredNorm() + rv.squaredNorm() + 1e-300)) {  // singular point
      m += 1e-3 * left_uv;
      face_.derivatives(m, p, ru, rv);
      n = ru.cross(rv);
    }
    if (!(n.norm() > 0)) return false;
    n.normalize();
    Vec3 t = xb - xa;
    if (t.norm() < 1e-9 * d) t = ru * e.x() + rv * e.y();
    if (!(t.norm() > 0)) return false;
    double L = (xb - xa).norm();
    Vec3 w = n.cross(t.normalized());
    double height = std::sqrt(std::max(d * d - 0.25 * L * L, 0.04 * d * d)) * height_scale;
    Mat2 M;
    M << ru.dot(ru), ru.dot(rv), ru.dot(rv), rv.dot(rv);
    Vec2 rhs(ru.dot(w), rv.dot(w));
    Vec2 delta = M.inverse() * rhs * height;
    Vec2 start = 0.5 * (ua + ub) + delta;
    Vec2 uv = start;
    // Newton on |r(uv) - xa| = |r(uv) - xb| = side, side the length that gives this height.
    double side = std::sqrt(height * height + 0.25 * L * L);
    bool converged = false;
    if (L > 1e-9 * d) {
      for (int it = 0; it < 6; ++it) {
        face_.derivatives(uv, p, ru, rv);
        Vec2 f((p - xa).squaredNorm() - side * side, (p - xb).squaredNorm() - side * side);
        Mat2 J;
        J << 2 * (p - xa).dot(ru), 2 * (p - xa).dot(rv), 2 * (p - xb).dot(ru), 2 * (p - xb).dot(rv);
        if (std::abs(J.determinant()) < 1e-300) break;
        Vec2 step = J.inverse() * f;
        uv -= step;
        if (f.cwiseAbs().maxCoeff() < 1e-6 * side * side) {
          converged = true;
          break;
        }
      }
      // Accept the refined point only when it stayed on the left and near the first estimate.
      if (!converged || orient(ua, ub, uv) <= 0 || (uv - start).norm() > 2.0 * delta.norm()) uv = start;
    }
    uv_out = uv;
    xyz_out = face_.point(uv);
    return true;
  }

  //! The 3D triangle faces the way the surface does (its normal within acos(min_cos) of the surface
  //! normals at its corners). Near a pole or a fold a
  //! triangle that is fine in (u,v) can stand across the surface in 3D: such a triangle is refused.
  bool upright(int a, int b, const Vec3& xyz_c, const Vec3& normal_c, double min_cos) const {
    const auto [n, s] = normals(a, b, xyz_c, normal_c);
    return n.dot(s) > min_cos * n.norm() * s.norm() && n.norm() > 0;
  }

  //! The 3D triangle's normal (not unit) and the sum of the surface normals at its corners.
  std::pair<Vec3, Vec3> normals(int a, int b, const Vec3& xyz_c, const Vec3& normal_c) const {
    return {(mesh_.xyz[b] - mesh_.xyz[a]).cross(xyz_c - mesh_.xyz[a]), normal_[a] + normal_[b] + normal_c};
  }

  //! Whether a front node other than a, b, c lies inside triangle (a, b, c) or on its edges.
  bool front_node_inside(int a, int b, int c) const {
    const Vec2 &ua = mesh_.uv[a], &ub = mesh_.uv[b], &uc = mesh_.uv[c];
    const double eps = 1e-10 * orient(ua, ub, uc);
    bool inside = false;
    bins_.nodes_in(ua.cwiseMin(ub).cwiseMin(uc), ua.cwiseMax(ub).cwiseMax(uc), [&](int n) {
      if (inside || front_count_[n] == 0 || n == a || n == b || n == c) return;
      const Vec2& q = mesh_.uv[n];
      inside = orient(ua, ub, q) >= -eps && orient(ub, uc, q) >= -eps && orient(uc, ua, q) >= -eps;
    });
    return inside;
  }

  //! True when triangle (a, b, c) with c at uv_c can be added to the front's region.
  bool valid(int a, int b, int c, const Vec2& uv_c, const Vec3& xyz_c, bool new_point, double d, bool degenerate_base,
             double min_cos) const {
    const Vec2 &ua = mesh_.uv[a], &ub = mesh_.uv[b];
    double area2 = orient(ua, ub, uv_c);
    if (!(area2 > uv_eps_)) return false;
    // A triangular hole in the front (b->c and c->a are front segments too) closes whatever its
    // shape in 3D: nothing else can fill it; swaps and smoothing mend a sliver afterwards, and a fold
    // is meshed again once the front has closed (reopen_folds). (Unless a curve ends inside it: then
    // it is no hole.)
    if (!new_point && index_.count(pair_key(b, c)) && index_.count(pair_key(c, a))) return !front_node_inside(a, b, c);
    const Vec3 nc = new_point ? face_.normal(uv_c) : normal_[c];
    if (!degenerate_base && !upright(a, b, xyz_c, nc, min_cos)) return false;
    // A front segment a->c or c->b already bounds unmeshed region on the triangle's side.
    if (!new_point && (index_.count(pair_key(a, c)) || index_.count(pair_key(c, b)))) return false;
    // Bounding box of the triangle, padded, for the local queries.
    Vec2 lo = ua.cwiseMin(ub).cwiseMin(uv_c), hi = ua.cwiseMax(ub).cwiseMax(uv_c);
    Vec2 pad = 0.05 * (hi - lo);
    if (new_point) {
      Vec2 blo, bhi;
      uv_box(uv_c, 0.7 * d, blo, bhi);
      lo = lo.cwiseMin(blo);
      hi = hi.cwiseMax(bhi);
    }
    lo -= pad;
    hi += pad;
    bool ok = true;
    const double eps = 1e-10 * area2;
    const Vec3 &xa = mesh_.xyz[a], &xb = mesh_.xyz[b];
    const TangentView view(xa, xb - xa, (xb - xa).cross(xyz_c - xa), kTangentMargin * d);
    const Vec2 pa = view(xa), pb = view(xb), pc = view(xyz_c);
    const Vec3 centre = (xa + xb + xyz_c) / 3.0;
    const double reach = 2.0 * std::max({(xb - xa).norm(), (xyz_c - xb).norm(), (xa - xyz_c).norm()});
    // A corner at a pole stands for every (u,v) of the pole: what lies near the triangle in 3D may be
    // far from its (u,v) box, so the box grows to the surface discs the other corners reach.
    auto grow = [&](const Vec2& corner, const Vec3& normal) {
      if (normal.squaredNorm() == 0) return;
      Vec2 blo, bhi;
      uv_box(corner, reach, blo, bhi);
      lo = lo.cwiseMin(blo);
      hi = hi.cwiseMax(bhi);
    };
    if (normal_[a].squaredNorm() == 0 || normal_[b].squaredNorm() == 0 || nc.squaredNorm() == 0) {
      grow(ua, normal_[a]);
      grow(ub, normal_[b]);
      grow(uv_c, nc);
    }
    auto in_view = [&](int n) { return view.sees(normal_[n]) && (mesh_.xyz[n] - centre).norm() < reach; };
    bins_.nodes_in(lo, hi, [&](int n) {
      if (!ok || front_count_[n] == 0 || n == a || n == b || n == c) return;
      const Vec2& q = mesh_.uv[n];
      // Inside or on the triangle (its edges included) blocks it, in (u,v) or in 3D.
      if ((orient(ua, ub, q) >= -eps && orient(ub, uv_c, q) >= -eps && orient(uv_c, ua, q) >= -eps) ||
          (in_view(n) && view.clearly_inside(pa, pb, pc, view(mesh_.xyz[n])))) {
        ok = false;
        return;
      }
      if (new_point && (mesh_.xyz[n] - xyz_c).norm() < kNodeClearance * d) ok = false;
    });
    if (!ok) return false;
    const double seg_eps = 1e-12 * area2;
    bins_.segments_in(lo, hi, [&](int sid) {
      if (!ok) return;
      const Segment& s = segments_[sid];
      if (!s.alive) return;
      const Vec2 &p = mesh_.uv[s.a], &q = mesh_.uv[s.b];
      const bool seen = in_view(s.a) && in_view(s.b);
      const Vec2 pp = seen ? view(mesh_.xyz[s.a]) : Vec2::Zero(), pq = seen ? view(mesh_.xyz[s.b]) : Vec2::Zero();
      auto cross = [&](const Vec2& from_uv, const Vec2& to_uv, const Vec2& from, const Vec2& to) {
        return segments_cross(from_uv, to_uv, p, q, seg_eps) || (seen && view.clearly_cross(from, to, pp, pq));
      };
      if (s.a != a && s.b != a && s.a != c && s.b != c && cross(ua, uv_c, pa, pc))
        ok = false;
      else if (s.a != b && s.b != b && s.a != c && s.b != c && cross(uv_c, ub, pc, pb))
        ok = false;
      else if (new_point && s.a != a && s.b != a && s.a != b && s.b != b &&
               point_segment_distance(xyz_c, mesh_.xyz[s.a], mesh_.xyz[s.b]) < 0.3 * d)
        ok = false;
    });
    return ok;
  }

  //! The alive front segment from a to b, or -1.
  int segment(int a, int b) const {
    auto it = index_.find(pair_key(a, b));
    return it == index_.end() ? -1 : it->second;
  }

  //! Triangles that close the hole bounded by the front cycle q (counter-clockwise in (u,v)) without
  //! a new node: of the triangulations whose triangles are counter-clockwise, hold no corner of the
  //! hole and face the way the surface does, the one of least total diagonal length in 3D, every
  //! diagonal at most h_max unless any_length (dynamic programming over the polygon). Empty if there
  //! is none.
  std::vector<std::array<int, 3>> hole_triangles(const std::vector<int>& q, bool any_length) const {
    const int k = static_cast<int>(q.size());
    auto uv = [&](int i) -> const Vec2& { return mesh_.uv[q[i]]; };
    auto triangle_ok = [&](int i, int j, int l) {
      if (!(orient(uv(i), uv(j), uv(l)) > uv_eps_)) return false;
      for (int m = 0; m < k; ++m) {
        if (m == i || m == j || m == l) continue;
        if (orient(uv(i), uv(j), uv(m)) >= 0 && orient(uv(j), uv(l), uv(m)) >= 0 && orient(uv(l), uv(i), uv(m)) >= 0)
          return false;
      }
      return upright(q[i], q[j], mesh_.xyz[q[l]], normal_[q[l]], 0.17);
    };
    const double inf = std::numeric_limits<double>::infinity();
    auto diagonal = [&](int i, int j) {
      if (j == i + 1 || (i == 0 && j == k - 1)) return 0.0;  // a side of the hole
      const double len = (mesh_.xyz[q[i]] - mesh_.xyz[q[j]]).norm();
      return len <= opt_.size.h_max || any_length ? len : inf;
    };
    // cost[i][j]: the best triangulation of the polygon q[i..j] closed by the chord i-j.
    std::vector<std::vector<double>> cost(k, std::vector<double>(k, inf));
    std::vector<std::vector<int>> apex(k, std::vector<int>(k, -1));
    for (int i = 0; i + 1 < k; ++i) cost[i][i + 1] = 0;
    for (int span = 2; span < k; ++span)
      for (int i = 0; i + span < k; ++i) {
        const int j = i + span;
        for (int l = i + 1; l < j; ++l) {
          if (!std::isfinite(cost[i][l]) || !std::isfinite(cost[l][j]) || !triangle_ok(i, l, j)) continue;
          const double c = cost[i][l] + cost[l][j] + diagonal(i, l) + diagonal(l, j);
          if (c < cost[i][j]) cost[i][j] = c, apex[i][j] = l;
        }
      }
    std::vector<std::array<int, 3>> out;
    if (!std::isfinite(cost[0][k - 1])) return out;
    std::vector<std::array<int, 2>> todo{{0, k - 1}};
    while (!todo.empty()) {
      const auto [i, j] = todo.back();
      todo.pop_back();
      if (j - i < 2) continue;
      const int l = apex[i][j];
      out.push_back({q[i], q[l], q[j]});
      todo.push_back({i, l});
      todo.push_back({l, j});
    }
    return out;
  }

  //! Whether the front cycle q bounds a hole: no other front node inside it and no front segment
  //! across the diagonals of its triangles.
  bool is_hole(const std::vector<int>& q, const std::vector<std::array<int, 3>>& triangles) const {
    Vec2 lo = mesh_.uv[q[0]], hi = lo;
    for (int v : q) lo = lo.cwiseMin(mesh_.uv[v]), hi = hi.cwiseMax(mesh_.uv[v]);
    auto corner = [&](int n) { return std::find(q.begin(), q.end(), n) != q.end(); };
    bool ok = true;
    bins_.nodes_in(lo, hi, [&](int n) {
      if (!ok || front_count_[n] == 0 || corner(n)) return;
      for (const auto& t : triangles)
        if (orient(mesh_.uv[t[0]], mesh_.uv[t[1]], mesh_.uv[n]) >= 0 &&
            orient(mesh_.uv[t[1]], mesh_.uv[t[2]], mesh_.uv[n]) >= 0 &&
            orient(mesh_.uv[t[2]], mesh_.uv[t[0]], mesh_.uv[n]) >= 0)
          ok = false;
    });
    if (!ok) return false;
    bins_.segments_in(lo, hi, [&](int sid) {
      const Segment& s = segments_[sid];
      if (!ok || !s.alive) return;
      for (const auto& t : triangles)
        for (int e = 0; e < 3 && ok; ++e) {
          const int u = t[e], w = t[(e + 1) % 3];
          if (s.a == u || s.b == u || s.a == w || s.b == w) continue;
          if (segments_cross(mesh_.uv[u], mesh_.uv[w], mesh_.uv[s.a], mesh_.uv[s.b], 0.0)) ok = false;
        }
    });
    return ok;
  }

  //! Closes the base a->b where it bounds a small hole of the front (4 to max_hole_sides sides, a
  //! cell of the principal net) with triangles on its corners only, by hole_triangles.
  bool close_hole(int id) {
    const int a = segments_[id].a;
    // The face of the front to the left of a -> b: at each node the segment that turns most to the
    // left, until it comes back to a (a hole) or has more sides than a hole may have.
    const size_t max_sides = static_cast<size_t>(opt_.max_hole_sides);
    std::vector<int> best{a, segments_[id].b};
    while (true) {
      const int u = best[best.size() - 2], v = best.back();
      const Vec2 in = mesh_.uv[v] - mesh_.uv[u];
      int next = -1;
      double most = -4.0;
      for (int sid : outgoing_[v]) {
        const Segment& s = segments_[sid];
        if (!s.alive || s.b == u) continue;
        const Vec2 out = mesh_.uv[s.b] - mesh_.uv[v];
        const double turn = std::atan2(in.x() * out.y() - in.y() * out.x(), in.dot(out));
        if (turn > most) most = turn, next = s.b;
      }
      if (next < 0) return false;
      if (next == a) break;
      if (best.size() >= max_sides || std::find(best.begin(), best.end(), next) != best.end()) return false;
      best.push_back(next);
    }
    if (best.size() < 4) return false;
    for (size_t i = 0; i < best.size(); ++i)  // a diagonal that is front itself: the cycle is no hole
      for (size_t j = i + 2; j < best.size(); ++j)
        if ((i > 0 || j + 1 < best.size()) && (segment(best[i], best[j]) >= 0 || segment(best[j], best[i]) >= 0))
          return false;
    // A cell of the net (every side given: boundary or trajectory) whose braces go afterwards may
    // take diagonals of any length, if it makes a panel without a reflex corner; a hole the front
    // made keeps them within h_max.
    bool net_cell = opt_.braces_any_length;
    for (size_t i = 0; i < best.size() && net_cell; ++i) {
      const int u = best[(i + best.size() - 1) % best.size()], v = best[i], w = best[(i + 1) % best.size()];
      net_cell = static_cast<size_t>(segment(v, w)) < input_segments_ &&
                 inner_angle(mesh_.xyz[u], mesh_.xyz[v], mesh_.xyz[w], normal_[v]) <= kMaxPanelAngle;
    }
    std::vector<std::array<int, 3>> triangles = hole_triangles(best, net_cell);
    if (triangles.empty()) {
      // No brace within h_max: a cell whose diagonals are longer than h_max has half-diagonals above
      // h_max / 2 (at least h_min wherever h_max >= 2 h_min), so a node at its middle can join every
      // corner with a rod in range.
      if (!opt_.centre_wide_holes) return false;
      triangles = centred_hole(best);
      if (triangles.empty()) return false;
    } else if (!is_hole(best, triangles)) {
      return false;
    }
    for (size_t i = 0; i < best.size(); ++i) kill(segment(best[i], best[(i + 1) % best.size()]));
    mesh_.triangles.insert(mesh_.triangles.end(), triangles.begin(), triangles.end());
    return true;
  }

  //! The hole q closed by a fan round a new node at the surface point nearest its corners' centroid:
  //! taken (the node added, the fan returned) where every spoke is within [h_min, h_max] and every
  //! triangle is valid and upright, else nothing is changed and the fan is empty.
  std::vector<std::array<int, 3>> centred_hole(const std::vector<int>& q) {
    Vec2 guess = Vec2::Zero();
    Vec3 middle = Vec3::Zero();
    for (int v : q) guess += mesh_.uv[v], middle += mesh_.xyz[v];
    const double corners = static_cast<double>(q.size());
    const Vec2 uv = face_.project(middle / corners, guess / corners);
    Vec3 xyz, normal;
    face_.point_and_normal(uv, xyz, normal);
    const int c = static_cast<int>(mesh_.uv.size());
    std::vector<std::array<int, 3>> fan;
    for (size_t i = 0; i < q.size(); ++i) {
      const int a = q[i], b = q[(i + 1) % q.size()];
      const double spoke = (mesh_.xyz[a] - xyz).norm();
      if (spoke < opt_.size.h_min || spoke > opt_.size.h_max || !(orient(mesh_.uv[a], mesh_.uv[b], uv) > uv_eps_) ||
          !upright(a, b, xyz, normal, 0.17))
        return {};
      fan.push_back({a, b, c});
    }
    add_node(uv, xyz, normal);
    if (is_hole(q, fan)) return fan;
    remove_last_node();
    return {};
  }

  void add_node(const Vec2& uv, const Vec3& xyz, const Vec3& normal) {
    mesh_.uv.push_back(uv);
    mesh_.xyz.push_back(xyz);
    front_count_.push_back(0);
    outgoing_.emplace_back();
    in_bins_.push_back(0);
    normal_.push_back(normal);
  }

  void remove_last_node() {
    mesh_.uv.pop_back();
    mesh_.xyz.pop_back();
    front_count_.pop_back();
    outgoing_.pop_back();
    in_bins_.pop_back();
    normal_.pop_back();
  }

  bool advance(int id) {
    if (opt_.close_holes && close_hole(id)) return true;
    const Segment s = segments_[id];
    const Vec3 &xa = mesh_.xyz[s.a], &xb = mesh_.xyz[s.b];
    const double L = (xb - xa).norm();
    const double target = opt_.size.at(0.5 * (xa + xb));
    const bool degenerate = L < 1e-9 * target;
    double d = target;
    if (L > 0.3 * target) d = std::clamp(target, 0.6 * L, 1.6 * L);

    for (int pass = 0; pass < 3; ++pass) {
      std::vector<Candidate> candidates;
      const double height_scale = pass == 0 ? 1.0 : pass == 1 ? 0.6 : 0.35;
      Vec2 puv;
      Vec3 pxyz;
      if (ideal_point(s.a, s.b, d, height_scale, puv, pxyz)) {
        double q = degenerate ? 0.0 : element_quality(xa, xb, pxyz, target);
        candidates.push_back({q, -1, puv, pxyz});
      }
      {
        const double radius = (pass == 0 ? opt_.search_radius : 3.0) * d;
        const Vec3 mid = 0.5 * (xa + xb);
        Vec2 lo, hi;
        uv_box(degenerate && !candidates.empty() ? candidates[0].uv : 0.5 * (mesh_.uv[s.a] + mesh_.uv[s.b]), radius, lo,
               hi);
        bins_.nodes_in(lo, hi, [&](int n) {
          if (front_count_[n] == 0 || n == s.a || n == s.b) return;
          if ((mesh_.xyz[n] - mid).norm() > radius) return;
          if (orient(mesh_.uv[s.a], mesh_.uv[s.b], mesh_.uv[n]) <= 0) return;
          // A degenerate base (at a pole) collapses whatever the apex: rank existing nodes by how
          // close they are to the ideal point, after the ideal point itself.
          double q = degenerate ? (candidates.empty() ? 1.0 : 1.0 + (mesh_.xyz[n] - candidates[0].xyz).norm() / d)
                                : element_quality(xa, xb, mesh_.xyz[n], target);
          if (std::isfinite(q)) candidates.push_back({q, n, mesh_.uv[n], mesh_.xyz[n]});
        });
      }
      std::sort(candidates.begin(), candidates.end(), [](const Candidate& x, const Candidate& y) {
        return x.quality != y.quality ? x.quality < y.quality : x.node < y.node;
      });
      for (const Candidate& cand : candidates) {
        bool is_new = cand.node < 0;
        int c = is_new ? static_cast<int>(mesh_.uv.size()) : cand.node;
        // 80 degrees at first; the last pass only asks that the triangle not face backwards
        // (closing a front may need a sliver, whose normal is ill-defined; swaps mend it later).
        const double min_cos = pass < 2 ? 0.17 : 0.0;
        if (!valid(s.a, s.b, c, cand.uv, cand.xyz, is_new, d, degenerate, min_cos)) continue;
        if (is_new) add_node(cand.uv, cand.xyz, face_.normal(cand.uv));
        kill(id);
        mesh_.triangles.push_back({s.a, s.b, c});
        add(s.a, c, s.kind, s.layer + 1);
        add(c, s.b, s.kind, s.layer + 1);
        return true;
      }
    }
    return false;
  }
};

}  // namespace

FrontMesh advance_front(const Face& face, std::vector<Vec2> uv, std::vector<Vec3> xyz,
                        const std::vector<FrontSegment>& front, const AdvancingFrontOptions& options,
                        Progress& progress) {
  Front f(face, std::move(uv), std::move(xyz), options);
  for (const auto& s : front) f.add(s.a, s.b, s.kind, s.layer, s.both_sides);
  return f.run(progress);
}

}  // namespace forcegrid
