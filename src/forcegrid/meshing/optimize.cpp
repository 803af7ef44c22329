#include "forcegrid/meshing/optimize.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "forcegrid/meshing/quality.h"

namespace forcegrid {
namespace {

using Edge = std::pair<int, int>;
constexpr double kDegree = M_PI / 180.0;
// Smoothing: around a node whose worst angle is below kPoorAngle, a move that opens that angle by
// kAngleGain is taken even if the local sum of E(T) grows, by at most kEtMargin.
constexpr double kPoorAngle = 45.0 * kDegree;
constexpr double kAngleGain = 0.5 * kDegree;
constexpr double kEtMargin = 0.02;
// Swaps: one that lowers the valence defect may raise the worse E(T) of the pair by kSwapEtGrowth
// but not beyond kSwapEtLimit; a triangle with an angle below kSliverAngle is swapped whenever that
// opens its angle by kSliverGain, valence regardless.
constexpr double kSwapEtGrowth = 1.5;
constexpr double kSwapEtLimit = 3.0;
constexpr double kSliverAngle = 25.0 * kDegree;
constexpr double kSliverGain = 3.0 * kDegree;
// Untangling sweeps before the optimisation (each stops the loop when it moves no node).
constexpr int kUntangleSweeps = 5;
Edge edge_key(int a, int b) { return {std::min(a, b), std::max(a, b)}; }

class Optimizer {
 public:
  Optimizer(const Face& face, FrontMesh& mesh, const MeshConstraints& c, const OptimizeOptions& options)
      : face_(face), m_(mesh), fixed_(c.fixed), sliding_(c.sliding), opt_(options) {
    fixed_.resize(m_.xyz.size(), 0);
    sliding_.resize(m_.xyz.size());
    for (const auto& e : c.locked_edges) locked_.insert(edge_key(e[0], e[1]));
    normal_.resize(m_.xyz.size());
    tangents_.resize(m_.xyz.size());
    for (int i = 0; i < static_cast<int>(m_.xyz.size()); ++i) {
      Vec3 p;  // the node stays where the mesher put it (on its boundary curve, its trajectory)
      evaluate(i, p);
    }
    build_adjacency();
    classify_nodes();
  }

  OptimizeResult run(Progress* progress) {
    OptimizeResult r;
    r.et_total_before = total_quality();
    for (int s = 0; s < kUntangleSweeps; ++s) {
      const int moved = untangle_sweep();
      r.moves += moved;
      if (moved == 0) break;
    }
    for (int round = 0; round < opt_.rounds; ++round) {
      if (progress) progress->update(double(round) / (opt_.rounds + 1));
      int changed = 0;
      for (int s = 0; s < opt_.smoothing_sweeps; ++s) {
        int moved = smooth_sweep();
        r.moves += moved;
        changed += moved;
        if (moved < 0.01 * m_.xyz.size()) break;  // converged: further sweeps change little
      }
      if (opt_.swaps) {
        int swapped = swap_sweep();
        r.swaps += swapped;
        changed += swapped;
      }
      if (changed == 0) break;
    }
    for (int s = 0; s < opt_.smoothing_sweeps; ++s) r.moves += smooth_sweep();
    for (int s = 0; s < opt_.smoothing_sweeps; ++s) r.moves += angle_sweep();
    if (opt_.swaps) r.swaps += swap_sweep(true);
    if (opt_.swaps && (r.splits = split_slivers()) > 0) {
      for (int s = 0; s < opt_.smoothing_sweeps; ++s) r.moves += angle_sweep();
      r.swaps += swap_sweep(true);
    }
    r.et_total_after = total_quality();
    return r;
  }

 private:
  const Face& face_;
  FrontMesh& m_;
  std::vector<std::uint8_t> fixed_;
  std::vector<SlidingNode> sliding_;
  OptimizeOptions opt_;
  std::set<Edge> locked_;
  struct Tangents {
    Vec3 ru, rv;
  };
  std::vector<Vec3> normal_;        //!< surface normal at each node (zero at a pole)
  std::vector<Tangents> tangents_;  //!< r_u, r_v at each node's (u,v): its tangent map without a new evaluation
  //! What a move changes at a node, to keep the best candidate or go back without evaluating again.
  struct NodeState {
    Vec2 uv;
    Vec3 xyz, normal;
    Tangents tangents;
  };
  NodeState state(int i) const { return {m_.uv[i], m_.xyz[i], normal_[i], tangents_[i]}; }
  void restore(int i, const NodeState& s) {
    m_.uv[i] = s.uv;
    m_.xyz[i] = s.xyz;
    normal_[i] = s.normal;
    tangents_[i] = s.tangents;
  }
  std::vector<std::vector<int>> node_tris_;
  std::vector<int> valence_, ideal_;

  double tri_quality(const std::array<int, 3>& t) const {
    const Vec3 &a = m_.xyz[t[0]], &b = m_.xyz[t[1]], &c = m_.xyz[t[2]];
    return element_quality(a, b, c, opt_.size.at((a + b + c) / 3.0));
  }
  double total_quality() const {
    double s = 0;
    for (const auto& t : m_.triangles) s += tri_quality(t);
    return s;
  }

  //! The triangle faces the way the surface does, within 72 degrees.
  bool upright(const std::array<int, 3>& t) const {
    Vec3 n = (m_.xyz[t[1]] - m_.xyz[t[0]]).cross(m_.xyz[t[2]] - m_.xyz[t[0]]);
    Vec3 s = normal_[t[0]] + normal_[t[1]] + normal_[t[2]];
    double ns = n.norm() * s.norm();
    return ns > 0 && n.dot(s) > 0.3 * ns;
  }

  void build_adjacency() {
    node_tris_.assign(m_.xyz.size(), {});
    for (int t = 0; t < static_cast<int>(m_.triangles.size()); ++t)
      for (int n : m_.triangles[t]) node_tris_[n].push_back(t);
  }

  //! Fixes boundary and singular nodes; interior nodes aim at 6 rods, a boundary node at one more
  //! than the 60-degree sectors of its angle (4 on a straight boundary, 3 at a right-angle corner).
  void classify_nodes() {
    std::map<Edge, int> count;
    for (const auto& t : m_.triangles)
      for (int k = 0; k < 3; ++k) ++count[edge_key(t[k], t[(k + 1) % 3])];
    std::vector<std::uint8_t> on_boundary(m_.xyz.size(), 0);
    valence_.assign(m_.xyz.size(), 0);
    for (const auto& [e, c] : count) {
      ++valence_[e.first];
      ++valence_[e.second];
      if (c == 1) on_boundary[e.first] = on_boundary[e.second] = 1;
    }
    std::vector<double> angle(m_.xyz.size(), 0.0);
    for (const auto& t : m_.triangles)
      for (int k = 0; k < 3; ++k) {
        const Vec3& p = m_.xyz[t[k]];
        Vec3 u = m_.xyz[t[(k + 1) % 3]] - p, v = m_.xyz[t[(k + 2) % 3]] - p;
        angle[t[k]] += std::atan2(u.cross(v).norm(), u.dot(v));
      }
    ideal_.assign(m_.xyz.size(), 6);
    for (size_t i = 0; i < ideal_.size(); ++i) {
      if (on_boundary[i]) {
        ideal_[i] = std::max(2, static_cast<int>(std::lround(angle[i] / (M_PI / 3.0)))) + 1;
        if (sliding_[i].loop < 0) fixed_[i] = 1;
      } else {
        sliding_[i].loop = -1;  // interior after merging (a seam node): moves on the surface
      }
      if (normal_[i].squaredNorm() == 0.0) fixed_[i] = 1;  // a pole: its (u,v) is not unique
    }
  }

  //! The (u,v) step whose image in node i's tangent plane is closest to the 3D step delta.
  //! Puts node i at its old place moved by delta: along its boundary edge (one Newton step of the
  //! projection onto the curve) when it slides, else by one Newton step of the projection from
  //! its tangent plane T (the node lands exactly on the surface; only its distance from the
  //! heuristic goal is approximate). Returns false if the edge has no tangent; t: the new edge
  //! parameter of a sliding node.
  bool place(int i, const Vec2& old_uv, const Vec3& delta, const Eigen::Matrix<double, 2, 3>& T,
             const Vec3& edge_tangent_at_i, double& t) {
    const SlidingNode& slide = sliding_[i];
    if (slide.loop >= 0) {
      double tt = edge_tangent_at_i.squaredNorm();
      if (!(tt > 0)) return false;
      t = edge_clamp(slide, slide.t + edge_tangent_at_i.dot(delta) / tt);
      m_.uv[i] = face_.edge_uv(slide.loop, slide.edge, t);
      evaluate(i);
      m_.xyz[i] = face_.edge_point(slide.loop, slide.edge, t);
    } else {
      m_.uv[i] = face_.wrap(old_uv + T * delta);
      evaluate(i);
    }
    return true;
  }

  //! d/dt of the boundary edge's 3D point at the sliding node.
  Vec3 edge_tangent(const SlidingNode& n) const {
    const auto& e = face_.loops()[n.loop].edges[n.edge];
    double dt = 1e-6 * std::abs(e.t_end - e.t_start);
    return (face_.edge_point(n.loop, n.edge, n.t + dt) - face_.edge_point(n.loop, n.edge, n.t - dt)) / (2 * dt);
  }
  double edge_clamp(const SlidingNode& n, double t) const {
    const auto& e = face_.loops()[n.loop].edges[n.edge];
    return std::clamp(t, std::min(e.t_start, e.t_end), std::max(e.t_start, e.t_end));
  }

  //! Returned as a 2x3 map: delta_uv = T * delta.
  Eigen::Matrix<double, 2, 3> tangent_map(int i) const {
    const Vec3 &ru = tangents_[i].ru, &rv = tangents_[i].rv;
    Mat2 M;
    M << ru.dot(ru), ru.dot(rv), ru.dot(rv), rv.dot(rv);
    Eigen::Matrix<double, 2, 3> J;
    J.row(0) = ru.transpose();
    J.row(1) = rv.transpose();
    if (!(M.determinant() > 0)) return Eigen::Matrix<double, 2, 3>::Zero();
    return M.inverse() * J;
  }

  //! Node i's tangents and normal at its (u,v), and the surface point there into p.
  void evaluate(int i, Vec3& p) {
    face_.derivatives(m_.uv[i], p, tangents_[i].ru, tangents_[i].rv);
    normal_[i] = unit_normal(tangents_[i].ru, tangents_[i].rv);
  }
  //! Node i put on the surface at its (u,v), with its tangents and normal there.
  void evaluate(int i) { evaluate(i, m_.xyz[i]); }

  //! Smallest angle of a triangle [rad]: opposite its shortest side, by the law of cosines (one
  //! acos instead of three atan2; this runs for every candidate move).
  double angle_of(const std::array<int, 3>& t) const {
    const Vec3 &a = m_.xyz[t[0]], &b = m_.xyz[t[1]], &c = m_.xyz[t[2]];
    double la = (b - c).squaredNorm(), lb = (c - a).squaredNorm(), lc = (a - b).squaredNorm();
    double s = std::min({la, lb, lc}), p = la + lb + lc - s, q = std::max({la, lb, lc});
    double r = p - q;  // the middle one
    double cosine = (q + r - s) / (2.0 * std::sqrt(q * r));
    return std::acos(std::clamp(cosine, -1.0, 1.0));
  }

  double local_min_angle(int i) const {
    double a = M_PI;
    for (int t : node_tris_[i]) a = std::min(a, angle_of(m_.triangles[t]));
    return a;
  }

  bool local(int i, double& sum) const {
    sum = 0;
    for (int t : node_tris_[i]) {
      if (!upright(m_.triangles[t])) return false;
      sum += tri_quality(m_.triangles[t]);
    }
    return std::isfinite(sum);
  }

  //! Two Laplacian-type targets for node i: the centroid of its neighbours, and the average of the
  //! points at the target length from each neighbour along the present rod (which evens lengths).
  int smooth_sweep() {
    int moved = 0;
    std::vector<int> ring;
    for (int i = 0; i < static_cast<int>(m_.xyz.size()); ++i) {
      if (fixed_[i] || node_tris_[i].empty()) continue;
      ring_of(i, ring);
      const Vec3 old_xyz = m_.xyz[i];
      const double h = opt_.size.at(old_xyz);
      Vec3 centroid = Vec3::Zero(), spring = Vec3::Zero();
      for (int n : ring) {
        centroid += m_.xyz[n];
        Vec3 r = old_xyz - m_.xyz[n];
        double len = r.norm();
        spring += len > 0 ? Vec3(m_.xyz[n] + r * (h / len)) : m_.xyz[n];
      }
      centroid /= ring.size();
      spring /= ring.size();
      double before;
      if (!local(i, before)) continue;
      const NodeState old = state(i);
      NodeState best_state = old;
      double best = before - 1e-12 * before;
      double best_t = sliding_[i].t;
      const SlidingNode slide = sliding_[i];
      const Eigen::Matrix<double, 2, 3> T = tangent_map(i);
      double best_angle = local_min_angle(i);
      Vec3 curve_tangent = Vec3::Zero();
      if (slide.loop >= 0) curve_tangent = edge_tangent(slide);
      for (const Vec3& goal : {centroid, spring})
        for (double step : {1.0, 0.5}) {
          double t = slide.t;
          if (!place(i, old.uv, step * (goal - old_xyz), T, curve_tangent, t)) continue;
          double after;
          if (normal_[i].squaredNorm() > 0 && local(i, after)) {
            double angle = local_min_angle(i);
            // E(T) decreases (the stress-trajectory paper, §4.4); or the worst angle around a poor node opens up
            // while the local E(T) stays within a small margin.
            bool accept = after < best || (best_angle < kPoorAngle && angle > best_angle + kAngleGain &&
                                           after < (1.0 + kEtMargin) * before);
            if (accept) {
              best = std::min(best, after);
              best_angle = angle;
              best_state = state(i);
              best_t = t;
            }
          }
        }
      if (best_state.uv == old.uv) {
        restore(i, old);
      } else {
        restore(i, best_state);
        if (slide.loop >= 0) sliding_[i].t = best_t;
        ++moved;
      }
    }
    return moved;
  }

  //! How many of the rods from node i to its ring lie outside [h_min, h_max] (counted where
  //! OptimizeOptions::rods_in_range asks, else 0): the angle polish takes no move that adds one.
  int rods_outside(int i) const {
    if (!opt_.rods_in_range) return 0;
    std::vector<int> ring;
    ring_of(i, ring);
    int n = 0;
    for (int r : ring) n += !in_range(i, r);
    return n;
  }

  //! The nodes joined to i by a rod, sorted, into ring.
  void ring_of(int i, std::vector<int>& ring) const {
    ring.clear();
    for (int t : node_tris_[i])
      for (int n : m_.triangles[t])
        if (n != i) ring.push_back(n);
    std::sort(ring.begin(), ring.end());
    ring.erase(std::unique(ring.begin(), ring.end()), ring.end());
  }

  int folded_around(int i) const {
    int n = 0;
    for (int t : node_tris_[i]) n += !upright(m_.triangles[t]);
    return n;
  }

  //! For each movable node that wanted(i) picks: moves it toward its neighbours' centroid at full,
  //! half or quarter step, the first that accepted(i) takes with the node moved, else puts it back.
  template <class Wanted, class Accepted>
  int centroid_sweep(Wanted&& wanted, Accepted&& accepted) {
    int moved = 0;
    for (int i = 0; i < static_cast<int>(m_.xyz.size()); ++i) {
      if (fixed_[i] || node_tris_[i].empty() || !wanted(i)) continue;
      Vec3 centroid = Vec3::Zero();
      int count = 0;
      for (int t : node_tris_[i])
        for (int n : m_.triangles[t])
          if (n != i) centroid += m_.xyz[n], ++count;
      centroid /= count;
      const NodeState old = state(i);
      const Eigen::Matrix<double, 2, 3> T = tangent_map(i);
      const SlidingNode slide = sliding_[i];
      const Vec3 tangent = slide.loop >= 0 ? edge_tangent(slide) : Vec3::Zero();
      bool taken = false;
      double t = slide.t;
      for (double step : {1.0, 0.5, 0.25}) {
        if (!place(i, old.uv, step * (centroid - old.xyz), T, tangent, t)) break;
        if (normal_[i].squaredNorm() > 0 && accepted(i)) {
          taken = true;
          break;
        }
      }
      if (taken) {
        if (slide.loop >= 0) sliding_[i].t = t;
        ++moved;
      } else {
        restore(i, old);
      }
    }
    return moved;
  }

  //! Untangling: a node of a triangle that faces against the surface (a fold the front left where
  //! (u,v) misrepresents the surface, near a pole) moves toward its neighbours' centroid when fewer
  //! of its triangles are folded then. Smoothing skips such nodes: it judges E(T) on upright
  //! triangles only.
  int untangle_sweep() {
    int folded = 0;
    return centroid_sweep([&](int i) { return (folded = folded_around(i)) > 0; },
                          [&](int i) { return folded_around(i) < folded; });
  }

  //! Polish around the worst angles: a node next to an angle below kPoorAngle moves toward its
  //! neighbours' centroid only if its own worst angle opens and the local E(T) grows by at most
  //! kEtMargin.
  int angle_sweep() {
    double angle0 = 0, before = 0;
    int outside = 0;
    return centroid_sweep(
        [&](int i) {
          if (!((angle0 = local_min_angle(i)) < kPoorAngle && local(i, before))) return false;
          outside = rods_outside(i);  // only for the nodes the polish moves: a ring each
          return true;
        },
        [&](int i) {
          double after;
          return local(i, after) && after < (1 + kEtMargin) * before && local_min_angle(i) > angle0 + 1e-9 &&
                 rods_outside(i) <= outside;
        });
  }

  int cost(int n, int delta) const { return std::abs(valence_[n] + delta - ideal_[n]); }

  //! Each rod's triangles: the second -1 on the boundary.
  std::map<Edge, std::array<int, 2>> edge_triangles() const {
    std::map<Edge, std::array<int, 2>> out;
    for (int t = 0; t < static_cast<int>(m_.triangles.size()); ++t)
      for (int k = 0; k < 3; ++k) {
        auto [it, inserted] =
            out.try_emplace(edge_key(m_.triangles[t][k], m_.triangles[t][(k + 1) % 3]), std::array<int, 2>{t, -1});
        if (!inserted) it->second[1] = t;
      }
    return out;
  }

  //! The cavity round sliver t (its shortest side p q, apex r): t and its neighbours across q r and
  //! r p where those are free rods, with its outline counter-clockwise (p, q, [the far node across
  //! q r], r, [across r p]) and the apex r. False where a neighbour was changed in this pass
  //! (touched) or the cavity is t alone.
  bool sliver_cavity(int t, const std::map<Edge, std::array<int, 2>>& edge_tris,
                     const std::vector<std::uint8_t>& touched, std::vector<int>& cavity, std::vector<int>& outline,
                     int& apex) const {
    const std::array<int, 3>& tri = m_.triangles[t];
    int k = 0;
    for (int j = 1; j < 3; ++j)
      if ((m_.xyz[tri[j]] - m_.xyz[tri[(j + 1) % 3]]).squaredNorm() <
          (m_.xyz[tri[k]] - m_.xyz[tri[(k + 1) % 3]]).squaredNorm())
        k = j;
    const int p = tri[k], q = tri[(k + 1) % 3], r = tri[(k + 2) % 3];
    apex = r;
    outline = {p, q};
    cavity = {t};
    for (const auto& [a, b] : {std::pair{q, r}, std::pair{r, p}}) {
      const auto& across = edge_tris.at(edge_key(a, b));
      const int other = across[0] == t ? across[1] : across[0];
      if (other >= 0 && !locked_.count(edge_key(a, b))) {
        if (touched[other]) return false;
        int far = -1;
        for (int n : m_.triangles[other])
          if (n != a && n != b) far = n;
        if (far < 0 || std::find(outline.begin(), outline.end(), far) != outline.end()) return false;
        outline.push_back(far);
        cavity.push_back(other);
      }
      outline.push_back(b);
    }
    outline.pop_back();  // p again
    return cavity.size() >= 2;
  }

  //! Moves node x, from where it is, to where the smallest angle of the star of triangles round it
  //! is widest: a pattern search on the surface, eight directions in the tangent plane, the step
  //! (a quarter of the mean distance to the star's outline) halved when none is better, 12 steps.
  //! Returns that angle, or -1 where a triangle of the star cannot be made upright.
  double widen_star(int x, const std::vector<std::array<int, 3>>& star) {
    auto star_angle = [&] {
      double a = M_PI;
      for (const auto& s : star) a = upright(s) ? std::min(a, angle_of(s)) : -1.0;
      return normal_[x].squaredNorm() > 0 ? a : -1.0;
    };
    double best_angle = star_angle();
    double step = 0;
    for (const auto& s : star) step += (m_.xyz[s[0]] - m_.xyz[x]).norm();
    step *= 0.25 / static_cast<double>(star.size());
    for (int iteration = 0; iteration < 12 && step > 0; ++iteration) {
      const NodeState from = state(x);
      const Vec3 e1 = tangents_[x].ru.normalized(), e2 = normal_[x].cross(e1);
      const Eigen::Matrix<double, 2, 3> T = tangent_map(x);
      NodeState best = from;
      for (int d = 0; d < 8; ++d) {
        const double a = M_PI / 4 * d;
        m_.uv[x] = face_.wrap(from.uv + T * (step * (std::cos(a) * e1 + std::sin(a) * e2)));
        evaluate(x);
        if (const double angle = star_angle(); angle > best_angle) best_angle = angle, best = state(x);
      }
      restore(x, best);
      if (best.uv == from.uv) step /= 2;
    }
    return best_angle;
  }

  //! Slivers the swaps left (run after them): a triangle with an angle below kSliverAngle, typically
  //! on a short locked rod (a trajectory) or boundary rod with its apex far across the cell. The
  //! triangle and its neighbours across its other two sides, where those are free rods, make a
  //! cavity; a node inside it, joined to its outline, replaces them. The node starts at the
  //! outline's centroid (on the surface) and moves by a pattern search to where the star's smallest
  //! angle is widest; the star is taken when every triangle is upright, of E(T) below kSwapEtLimit,
  //! and its smallest angle is kSliverGain wider than the cavity's, or wider and at least
  //! kSliverAngle. Returns the nodes added.
  int split_slivers() {
    std::map<Edge, std::array<int, 2>> edge_tris = edge_triangles();
    std::vector<std::uint8_t> touched(m_.triangles.size(), 0);
    std::vector<std::array<int, 3>> added;
    std::vector<int> cavity, outline;
    int r = -1;  // the sliver's apex
    int splits = 0;
    const int triangles = static_cast<int>(m_.triangles.size());
    for (int t = 0; t < triangles; ++t) {
      if (touched[t] || angle_of(m_.triangles[t]) >= kSliverAngle ||
          !sliver_cavity(t, edge_tris, touched, cavity, outline, r))
        continue;
      double before = M_PI;
      for (int c : cavity) before = std::min(before, angle_of(m_.triangles[c]));
      // The new node: the outline's centroid, put on the surface from the apex's tangent plane.
      Vec3 centroid = Vec3::Zero();
      for (int n : outline) centroid += m_.xyz[n];
      centroid /= static_cast<double>(outline.size());
      const int x = static_cast<int>(m_.xyz.size());
      m_.uv.push_back(face_.wrap(m_.uv[r] + tangent_map(r) * (centroid - m_.xyz[r])));
      m_.xyz.emplace_back();
      normal_.emplace_back();
      tangents_.emplace_back();
      evaluate(x);
      std::vector<std::array<int, 3>> star;
      for (size_t j = 0; j < outline.size(); ++j) star.push_back({outline[j], outline[(j + 1) % outline.size()], x});
      const double after = widen_star(x, star);
      double worst = 0;
      for (const auto& s : star) worst = std::max(worst, tri_quality(s));
      const bool better =
          worst < kSwapEtLimit && (after > before + kSliverGain || (after >= kSliverAngle && after > before));
      if (!better) {
        m_.uv.pop_back();
        m_.xyz.pop_back();
        normal_.pop_back();
        tangents_.pop_back();
        continue;
      }
      fixed_.push_back(0);
      sliding_.emplace_back();
      for (size_t j = 0; j < cavity.size(); ++j) {
        m_.triangles[cavity[j]] = star[j];
        touched[cavity[j]] = 1;
      }
      added.insert(added.end(), star.begin() + static_cast<long>(cavity.size()), star.end());
      ++splits;
    }
    if (splits == 0) return 0;
    m_.triangles.insert(m_.triangles.end(), added.begin(), added.end());
    build_adjacency();
    classify_nodes();
    return splits;
  }

  bool in_range(int a, int b) const {
    const double l = (m_.xyz[a] - m_.xyz[b]).norm();
    return l >= opt_.size.h_min && l <= opt_.size.h_max;
  }

  int swap_sweep(bool slivers_only = false) {
    std::map<Edge, std::array<int, 2>> edge_tris = edge_triangles();
    std::vector<std::uint8_t> touched(m_.triangles.size(), 0);
    int swaps = 0;
    for (auto& [edge, tris] : edge_tris) {
      if (tris[1] < 0 || touched[tris[0]] || touched[tris[1]] || locked_.count(edge)) continue;
      auto& t1 = m_.triangles[tris[0]];
      auto& t2 = m_.triangles[tris[1]];
      int k1 = 0;  // rotate t1 to (a, b, c) with a -> b the shared edge
      while (!((t1[k1] == edge.first || t1[k1] == edge.second) &&
               (t1[(k1 + 1) % 3] == edge.first || t1[(k1 + 1) % 3] == edge.second)))
        ++k1;
      int a = t1[k1], b = t1[(k1 + 1) % 3], c = t1[(k1 + 2) % 3];
      int d = -1;
      for (int n : t2)
        if (n != a && n != b) d = n;
      if (d < 0 || c == d) continue;
      Edge cd = edge_key(c, d);
      if (edge_tris.count(cd)) continue;
      std::array<int, 3> n1{c, a, d}, n2{d, b, c};
      if (!upright(n1) || !upright(n2)) continue;
      int dv = cost(a, -1) + cost(b, -1) + cost(c, 1) + cost(d, 1) - cost(a, 0) - cost(b, 0) - cost(c, 0) - cost(d, 0);
      double q1 = tri_quality(t1), q2 = tri_quality(t2);
      double p1 = tri_quality(n1), p2 = tri_quality(n2);
      double old_max = std::max(q1, q2), new_max = std::max(p1, p2);
      double old_angle = std::min(angle_of(t1), angle_of(t2)), new_angle = std::min(angle_of(n1), angle_of(n2));
      const bool sliver = old_angle < kSliverAngle && new_angle > old_angle + kSliverGain;
      const bool unfolds = !upright(t1) || !upright(t2);  // the new pair is upright (above)
      // A rod within [h_min, h_max] is not swapped for one outside, unless that unfolds the pair or
      // opens a sliver.
      if (opt_.rods_in_range && !unfolds && !sliver && in_range(a, b) && !in_range(c, d)) continue;
      bool better = sliver || unfolds ||
                    (!slivers_only && ((dv < 0 && new_max <= kSwapEtGrowth * old_max && new_max < kSwapEtLimit) ||
                                       (dv == 0 && p1 + p2 < q1 + q2 - 1e-9)));
      if (!better) continue;
      t1 = n1;
      t2 = n2;
      touched[tris[0]] = touched[tris[1]] = 1;
      edge_tris[cd] = tris;  // visited later or not at all: its triangles are touched
      --valence_[a];
      --valence_[b];
      ++valence_[c];
      ++valence_[d];
      ++swaps;
    }
    if (swaps) build_adjacency();
    return swaps;
  }
};

}  // namespace

OptimizeResult optimize_mesh(const Face& face, FrontMesh& mesh, const MeshConstraints& constraints,
                             const OptimizeOptions& options, Progress* progress) {
  Optimizer o(face, mesh, constraints, options);
  return o.run(progress);
}

}  // namespace forcegrid
