#include "forcegrid/frame/buckling.h"

#include <Spectra/SymEigsSolver.h>

#include <cmath>
#include <limits>

#include "forcegrid/core/errors.h"
#include "forcegrid/frame/sparse_cholesky.h"

namespace forcegrid {
namespace {

using SpMat = Eigen::SparseMatrix<double>;

//! y = L^-1 P (-K_G) P^T L^-T x, with P K P^T = L L^T.
class BucklingOperator {
 public:
  using Scalar = double;
  BucklingOperator(const SparseCholesky& llt, const SpMat& minus_kg) : llt_(llt), kg_(minus_kg) {}
  Eigen::Index rows() const { return kg_.rows(); }
  Eigen::Index cols() const { return kg_.cols(); }
  void perform_op(const double* x_in, double* y_out) const {
    Eigen::Map<const Eigen::VectorXd> x(x_in, rows());
    Eigen::Map<Eigen::VectorXd> y(y_out, rows());
    y = llt_.lower_solve(kg_ * llt_.upper_solve(x));
  }

 private:
  const SparseCholesky& llt_;
  const SpMat& kg_;
};

}  // namespace

namespace {

//! The lowest buckling factors under one solution's axial forces, K already factorised.
BucklingResult lowest_factors(const FrameModel& m, const FreeFreedoms& free, const SparseCholesky& llt,
                              const FrameSolution& s, int modes) {
  BucklingResult out;
  out.factor = std::numeric_limits<double>::infinity();
  bool compression = false;
  for (const auto& f : s.members) compression |= f.N < 0;
  const int dofs = free.count();
  if (!compression || dofs < 3) return out;
  const int n = m.node_count();
  const SpMat minus_kg = -free.reduce(frame_geometric_stiffness(m, s));
  BucklingOperator op(llt, minus_kg);
  const int nev = std::max(1, std::min(modes, dofs - 2)), ncv = std::min(dofs, std::max(30, 3 * nev + 10));
  Spectra::SymEigsSolver<BucklingOperator> eig(op, nev, ncv);
  eig.init();
  eig.compute(Spectra::SortRule::LargestAlge, 2000, 1e-8);
  if (eig.info() != Spectra::CompInfo::Successful) return out;
  out.converged = true;
  for (int k = 0; k < nev; ++k) {  // eigenvalues mu = 1 / lambda come largest first
    const double mu = eig.eigenvalues()(k);
    if (!(mu > 0)) break;  // compression too weak to buckle anything
    // phi = C^-T z = P^T L^-T z
    Eigen::VectorXd phi = llt.upper_solve(eig.eigenvectors().col(k));
    Eigen::VectorXd mode = free.expand(phi);
    double largest = 0;
    for (int i = 0; i < n; ++i) largest = std::max(largest, mode.segment<3>(6 * i).cwiseAbs().maxCoeff());
    if (largest > 0) mode /= largest;
    out.factors.push_back(1.0 / mu);
    out.modes.push_back(std::move(mode));
  }
  if (out.factors.empty()) return out;
  out.factor = out.factors[0];
  out.mode = out.modes[0];
  return out;
}

}  // namespace

std::vector<BucklingResult> buckling_factors(const FrameModel& m, const std::vector<const FrameSolution*>& solutions,
                                             int modes) {
  std::vector<BucklingResult> out(solutions.size());
  bool compression = false;
  for (const FrameSolution* s : solutions)
    for (const auto& f : s->members) compression |= f.N < 0;
  if (!compression) {  // nothing can buckle: no factorisation needed
    for (auto& b : out) b.factor = std::numeric_limits<double>::infinity();
    return out;
  }
  const FreeFreedoms free(m);
  SpMat full = frame_stiffness(m);
  add_skew_springs(m, full);
  const SparseCholesky llt(free.reduce(full));
  for (size_t k = 0; k < solutions.size(); ++k) out[k] = lowest_factors(m, free, llt, *solutions[k], modes);
  return out;
}

BucklingResult buckling_factor(const FrameModel& m, const FrameSolution& s, int modes) {
  return buckling_factors(m, {&s}, modes).front();
}

}  // namespace forcegrid
