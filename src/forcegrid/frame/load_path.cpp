#include "forcegrid/frame/load_path.h"

#include <Eigen/SparseCholesky>

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include "forcegrid/core/errors.h"
#include "forcegrid/frame/sparse_cholesky.h"

namespace forcegrid {
namespace {

using SpMat = Eigen::SparseMatrix<double>;

//! Iterations between refreshes of the cheaper tangent (modified Newton).
constexpr int kRefresh = 10;

//! Converged: the residual is below tolerance, or within a thousand times of it and no longer
//! falling (it has reached the round-off of the element forces, which grows with EA).
bool settled(double residual, double previous, double tolerance) {
  return residual <= tolerance || (residual <= 1e3 * tolerance && residual >= 0.5 * previous);
}

using Freedoms = FreeFreedoms;

//! The tangent on the free freedoms, assembled into a sparsity pattern built once: each element's
//! 144 entries go straight to their places in the reduced matrix (P^T H P: at a roller, a
//! translation adds into the two free freedoms it is made of, with their weights).
class TangentAssembler {
 public:
  TangentAssembler(const CorotationalFrame& frame, const Freedoms& dof) : frame_(frame) {
    const FrameModel& m = frame.model();
    // Each element entry (a, b) as the reduced entries (r, c) it adds into, with the weight.
    struct Term {
      int entry, r, c;
      double weight;
    };
    std::vector<Term> terms;
    std::vector<Eigen::Triplet<double>> trip;
    first_.push_back(0);
    for (const FrameMember& e : m.members) {
      for (int a = 0; a < 12; ++a)
        dof.for_each_free(6 * (a < 6 ? e.a : e.b) + a % 6, [&](int r, double wa) {
          for (int b = 0; b < 12; ++b)
            dof.for_each_free(6 * (b < 6 ? e.a : e.b) + b % 6, [&](int c, double wb) {
              terms.push_back({a + 12 * b, r, c, wa * wb});
              trip.emplace_back(r, c, 1.0);
            });
        });
      first_.push_back(terms.size());
    }
    K_ = SpMat(dof.count(), dof.count());
    K_.setFromTriplets(trip.begin(), trip.end());
    K_.makeCompressed();
    terms_.reserve(terms.size());
    for (const Term& t : terms) terms_.push_back({t.entry, &K_.coeffRef(t.r, t.c) - K_.valuePtr(), t.weight});
  }
  const SpMat& assemble(const FrameState& s, bool consistent) {
    std::fill(K_.valuePtr(), K_.valuePtr() + K_.nonZeros(), 0.0);
    double* v = K_.valuePtr();
    const size_t members = frame_.model().members.size();
    for (size_t i = 0; i < members; ++i) {
      const Mat12 H = frame_.element_tangent(i, s, consistent);
      for (size_t t = first_[i]; t < first_[i + 1]; ++t)
        v[terms_[t].slot] += terms_[t].weight * H.data()[terms_[t].entry];
    }
    return K_;
  }

 private:
  struct Slot {
    int entry;            //!< a + 12 b: entry (a, b) of the element matrix, column-major
    std::ptrdiff_t slot;  //!< where in K_'s values
    double weight;
  };
  const CorotationalFrame& frame_;
  SpMat K_;
  std::vector<size_t> first_;  //!< #members + 1: each element's first Slot
  std::vector<Slot> terms_;
};

//! A factorised tangent, the pattern analysed once: CHOLMOD's supernodal Cholesky while the tangent
//! is positive definite (no negative pivot), else an LDL^T with AMD ordering, whose negative pivots
//! count the tangent's negative eigenvalues (Sylvester's law of inertia).
class Tangent {
 public:
  bool factorize(const SpMat& K) {
    negative_ = 0;
    if ((cholesky_ok_ = cholesky_.factorize(K))) return true;
    if (!analysed_) {
      ldlt_.analyzePattern(K);
      analysed_ = true;
    }
    ldlt_.factorize(K);
    if (ldlt_.info() != Eigen::Success) return false;
    for (Eigen::Index i = 0; i < ldlt_.vectorD().size(); ++i) negative_ += ldlt_.vectorD()(i) < 0;
    return true;
  }
  Eigen::VectorXd solve(const Eigen::VectorXd& b) const { return cholesky_ok_ ? cholesky_.solve(b) : ldlt_.solve(b); }
  int negative_pivots() const { return negative_; }

 private:
  RepeatedCholesky cholesky_;
  bool cholesky_ok_ = false;
  Eigen::SimplicialLDLT<SpMat, Eigen::Lower, Eigen::AMDOrdering<int>> ldlt_;
  bool analysed_ = false;
  int negative_ = 0;
};

void record(const FrameModel& m, const FrameState& s, double lambda, int negative, int watch, PathResult& out) {
  PathPoint p;
  p.lambda = lambda;
  p.negative_pivots = negative;
  for (int i = 0; i < m.node_count(); ++i)
    p.max_displacement = std::max(p.max_displacement, (s.x[i] - m.xyz[i]).norm());
  if (watch >= 0) p.watch_displacement = (s.x[watch] - m.xyz[watch]).norm();
  out.path.push_back(p);
}

}  // namespace

FrameState solve_at(const CorotationalFrame& frame, double lambda, int increments, bool consistent, double tolerance) {
  const FrameModel& m = frame.model();
  const Freedoms dof(m);
  const Eigen::VectorXd f = dof.reduce(frame.reference_load());
  const double scale = std::max(f.norm(), 1e-12);
  Tangent K;
  TangentAssembler assembler(frame, dof);
  FrameState s(m);
  double done = 0, step = lambda / std::max(1, increments);
  while (done < lambda * (1 - 1e-12)) {
    const double target = std::min(lambda, done + step);
    FrameState trial = s;
    bool converged = false;
    // Full Newton with the consistent tangent; with the cheaper one, modified Newton (the tangent
    // refreshed every kRefresh iterations: an iteration then costs a residual and a solve).
    double previous = std::numeric_limits<double>::infinity();
    for (int it = 0; it < (consistent ? 25 : 60) && !converged; ++it) {
      const Eigen::VectorXd r = target * f - dof.reduce(frame.internal_forces(trial));
      if (settled(r.norm(), previous, tolerance * scale * std::max(1.0, std::abs(target)))) {
        converged = true;
        break;
      }
      previous = r.norm();
      if ((consistent || it % kRefresh == 0) && !K.factorize(assembler.assemble(trial, consistent))) break;
      const Eigen::VectorXd du = K.solve(r);
      if (!du.allFinite()) break;
      trial.advance(dof.expand(du));
    }
    if (converged) {
      s = trial;
      done = target;
    } else {
      step /= 2;
      if (step < lambda * 1e-4) throw SolverError("the frame found no equilibrium at this load: it buckles before");
    }
  }
  return s;
}

namespace {

//! The equilibrium iterations of one arc-length step: from the predicted state trial (increment du,
//! dlambda on top of lambda), Newton-Raphson on the residual with the increment's translations held
//! at length arc (Crisfield's cylindrical constraint: the root that keeps on along du). K holds the
//! tangent at the step's start (ut = K^-1 f); refreshed as PathOptions says. Returns the iterations
//! used, or -1 when the step did not converge.
int correct(const CorotationalFrame& frame, const Freedoms& dof, TangentAssembler& assembler, Tangent& K,
            const Eigen::VectorXd& f, double scale, const PathOptions& o, double lambda, double arc, Eigen::VectorXd ut,
            Eigen::VectorXd& du, double& dlambda, FrameState& trial) {
  Eigen::VectorXd uf = std::move(ut);
  double previous_residual = std::numeric_limits<double>::infinity();
  for (int iterations = 1; iterations <= (o.consistent_tangent ? 12 : 40); ++iterations) {
    const Eigen::VectorXd r = (lambda + dlambda) * f - dof.reduce(frame.internal_forces(trial));
    if (settled(r.norm(), previous_residual, o.tolerance * scale)) return iterations;
    previous_residual = r.norm();
    if (o.consistent_tangent || iterations % kRefresh == 0) {
      if (!K.factorize(assembler.assemble(trial, o.consistent_tangent))) return -1;
      uf = K.solve(f);
    }
    const Eigen::VectorXd ur = K.solve(r);
    // |t(du + ur + dl uf)|^2 = arc^2 for the translations t: the root that keeps on along du.
    const Eigen::VectorXd a_ = dof.translations(uf), b_ = dof.translations(du + ur);
    const double a = a_.squaredNorm(), b = 2 * a_.dot(b_), c = b_.squaredNorm() - arc * arc;
    const double disc = b * b - 4 * a * c;
    if (!(disc >= 0)) return -1;
    const double r1 = (-b + std::sqrt(disc)) / (2 * a), r2 = (-b - std::sqrt(disc)) / (2 * a);
    const Eigen::VectorXd t_du = dof.translations(du);
    const double dl = t_du.dot(b_ + r1 * a_) >= t_du.dot(b_ + r2 * a_) ? r1 : r2;
    const Eigen::VectorXd correction = ur + dl * uf;
    du += correction;
    dlambda += dl;
    trial.advance(dof.expand(correction));
  }
  return -1;
}

//! What the path has met, step by step: bifurcation, limit point, a flattened path, the target.
class PathWatch {
 public:
  //! Records the step of length arc (its translations) that ended at lambda (having added dlambda)
  //! with a tangent of `negative` negative pivots; returns true when the path should stop
  //! (out.stopped says why).
  bool after_step(double lambda, double dlambda, double arc, int negative, const PathOptions& o, PathResult& out) {
    along_ += arc;
    recent_[0] = recent_[1], recent_[1] = recent_[2], recent_[2] = {along_, lambda};
    const double sign = dlambda >= 0 ? 1 : -1;
    if (negative > previous_negative_ && sign > 0 && last_sign_ > 0 && !out.bifurcation && past_limit_ < 0) {
      out.bifurcation = true;  // withdrawn below if the load turns right there: a limit point
      out.bifurcation_factor = out.path[out.path.size() - 2].lambda;
      out.bifurcation_above = lambda;
    }
    out.limit_factor = std::max(out.limit_factor, lambda);
    if (sign < 0 && last_sign_ > 0 && past_limit_ < 0) {
      out.limit_point = true;
      past_limit_ = 0;
      // The tangent also loses definiteness at a limit point: where the first point with a negative pivot is the
      // path's highest (the step passed the top) or within 0.1 % of it, that was the limit point, not a bifurcation.
      if (out.bifurcation &&
          (out.bifurcation_above >= out.limit_factor || out.bifurcation_factor >= out.limit_factor * (1 - 1e-3)))
        out.bifurcation = false;
    }
    previous_negative_ = negative;
    last_sign_ = sign;
    if (lambda >= o.stop_factor) {
      out.reached_stop = true;
      out.stopped = "the load factor reached its target";
      return true;
    }
    // A path that has flattened: three steps in a row that raise lambda by less than 0.1 % of it,
    // and the parabola through the last three points, lambda against the arc length, turning within
    // 0.05 % of the present lambda (half the 0.1 % claimed: the parabola is a local model). Small
    // steps alone do not say that the top is near: a path followed in small steps makes them all
    // the way, and the Sun Valley's paths in steps of 0.1 % stopped 0.65 % below their tops.
    flat_ = sign > 0 && dlambda < 1e-3 * lambda ? flat_ + 1 : 0;
    if (flat_ >= 3 && past_limit_ < 0 && rise_ahead() < 5e-4 * lambda) {
      out.limit_point = true;
      out.stopped = "the path flattened: the limit is within 0.1 % of the last load factor";
      return true;
    }
    if (past_limit_ >= 0 && ++past_limit_ > o.steps_past_limit) {
      out.stopped = "followed past the limit point";
      return true;
    }
    return false;
  }

 private:
  int past_limit_ = -1;  //!< steps since the limit point (-1: not met)
  double last_sign_ = 1;
  //! The rise of lambda to the top of the parabola through the last three points (s, lambda);
  //! infinity where it does not turn ahead (straight or bending upwards).
  double rise_ahead() const {
    const auto& [s0, l0] = recent_[0];
    const auto& [s1, l1] = recent_[1];
    const auto& [s2, l2] = recent_[2];
    if (!(s1 > s0 && s2 > s1)) return std::numeric_limits<double>::infinity();
    const double m1 = (l1 - l0) / (s1 - s0), m2 = (l2 - l1) / (s2 - s1);
    const double curvature = 2 * (m2 - m1) / (s2 - s0);     // d2 lambda / ds2
    const double slope = m2 + 0.5 * curvature * (s2 - s1);  // at s2
    if (!(curvature < 0)) return std::numeric_limits<double>::infinity();
    return slope > 0 ? slope * slope / (-2 * curvature) : 0.0;
  }

  int previous_negative_ = 0;
  int flat_ = 0;
  double along_ = 0;                          //!< the path's arc length so far
  std::pair<double, double> recent_[3] = {};  //!< the last three points (arc length, lambda)
};

}  // namespace

PathResult follow_path(const FrameModel& m, const PathOptions& o) {
  PathResult out;
  const CorotationalFrame frame(m);
  const Freedoms dof(m);
  const Eigen::VectorXd f = dof.reduce(frame.reference_load());
  const double scale = std::max(f.norm(), 1e-12);
  FrameState s(m);
  double lambda = 0;
  Tangent K;
  TangentAssembler assembler(frame, dof);
  PathWatch watch;
  record(m, s, 0, 0, o.watch_node, out);
  double arc = 0;            // the arc length: set by the first step
  Eigen::VectorXd previous;  // the last step's translation increment
  bool factored_at_s = false;
  for (int step = 0; step < o.max_steps; ++step) {
    FrameState trial = s;
    double dlambda = 0;
    int iterations = -1;
    for (int attempt = 0; attempt < 8 && iterations < 0; ++attempt) {
      trial = s;
      // The tangent at s: factorised after the last step already (for its inertia), else now.
      if (!(attempt == 0 && factored_at_s) && !K.factorize(assembler.assemble(trial, o.consistent_tangent))) {
        out.stopped = "the tangent stiffness could not be factorised";
        return out;
      }
      Eigen::VectorXd ut = K.solve(f);
      const double ut_norm = dof.translations(ut).norm();
      if (arc == 0) arc = (o.first_increment > 0 ? o.first_increment : o.stop_factor / 10) * ut_norm;
      // Predictor along the tangent, forward along the path (the previous step's direction).
      const double sign = previous.size() && dof.translations(ut).dot(previous) < 0 ? -1 : 1;
      dlambda = sign * arc / ut_norm;
      Eigen::VectorXd du = dlambda * ut;
      trial.advance(dof.expand(du));
      iterations = correct(frame, dof, assembler, K, f, scale, o, lambda, arc, std::move(ut), du, dlambda, trial);
      if (iterations < 0)
        arc /= 2;
      else
        previous = dof.translations(du);
    }
    if (iterations < 0) {
      out.stopped = "the arc-length iterations did not converge";
      return out;
    }
    s = trial;
    lambda += dlambda;
    factored_at_s = K.factorize(assembler.assemble(s, o.consistent_tangent));
    record(m, s, lambda, K.negative_pivots(), o.watch_node, out);
    if (watch.after_step(lambda, dlambda, arc, K.negative_pivots(), o, out)) return out;
    double grow = std::clamp(std::sqrt(double(o.desired_iterations) / std::max(1, iterations)), 0.5, 2.0);
    if (o.max_increment > 0 && std::abs(dlambda) * grow > o.max_increment) grow = o.max_increment / std::abs(dlambda);
    arc *= grow;
  }
  out.stopped = "the path reached its largest number of steps";
  return out;
}

}  // namespace forcegrid
