#include "forcegrid/frame/sparse_cholesky.h"

#include <cholmod.h>

#include "forcegrid/core/blas_threads.h"
#include "forcegrid/core/errors.h"

namespace forcegrid {

struct SparseCholesky::Impl {
  cholmod_common common;
  cholmod_factor* L = nullptr;
  Eigen::SparseMatrix<double> lower;  //!< the lower triangle CHOLMOD reads (kept alive while it does)

  Impl() { cholmod_start(&common); }
  ~Impl() {
    if (L) cholmod_free_factor(&L, &common);
    cholmod_finish(&common);
  }

  //! One solve of every column of b. It uses a Common of its own (CHOLMOD's Common holds workspace
  //! and status), so that several threads may solve with one factor at once.
  Eigen::MatrixXd run(int system, const Eigen::MatrixXd& b) const {
    cholmod_common own;
    cholmod_start(&own);
    cholmod_dense in;
    in.nrow = b.rows();
    in.ncol = b.cols();
    in.nzmax = b.size();
    in.d = b.rows();
    in.x = const_cast<double*>(b.data());
    in.z = nullptr;
    in.xtype = CHOLMOD_REAL;
    in.dtype = CHOLMOD_DOUBLE;
    cholmod_dense* out = cholmod_solve(system, L, &in, &own);
    if (!out) {
      cholmod_finish(&own);
      throw SolverError("sparse Cholesky solve failed");
    }
    Eigen::MatrixXd x = Eigen::Map<Eigen::MatrixXd>(static_cast<double*>(out->x), b.rows(), b.cols());
    cholmod_free_dense(&out, &own);
    cholmod_finish(&own);
    return x;
  }
};

SparseCholesky::SparseCholesky(const Eigen::SparseMatrix<double>& A)
    : impl_(std::make_unique<Impl>()), rows_(A.rows()) {
  use_single_threaded_blas();
  Impl& m = *impl_;
  m.common.supernodal = CHOLMOD_SUPERNODAL;
  // One ordering (AMD) instead of trying several: frames are small and sparse, the analysis time matters.
  m.common.nmethods = 1;
  m.common.method[0].ordering = CHOLMOD_AMD;
  m.common.postorder = 1;
  m.lower = A.triangularView<Eigen::Lower>();
  m.lower.makeCompressed();
  cholmod_sparse s;
  s.nrow = m.lower.rows();
  s.ncol = m.lower.cols();
  s.nzmax = m.lower.nonZeros();
  s.p = m.lower.outerIndexPtr();
  s.i = m.lower.innerIndexPtr();
  s.nz = nullptr;
  s.x = m.lower.valuePtr();
  s.z = nullptr;
  s.stype = -1;  // symmetric, lower triangle stored
  s.itype = CHOLMOD_INT;
  s.xtype = CHOLMOD_REAL;
  s.dtype = CHOLMOD_DOUBLE;
  s.sorted = 1;
  s.packed = 1;
  m.L = cholmod_analyze(&s, &m.common);
  if (!m.L) throw SolverError("sparse Cholesky analysis failed");
  cholmod_factorize(&s, m.L, &m.common);
  if (m.common.status != CHOLMOD_OK || m.L->minor < m.L->n)
    throw SolverError("stiffness matrix is not positive definite");
}

SparseCholesky::~SparseCholesky() = default;

Eigen::VectorXd SparseCholesky::solve(const Eigen::VectorXd& b) const { return impl_->run(CHOLMOD_A, b); }

Eigen::MatrixXd SparseCholesky::lower_solve(const Eigen::MatrixXd& b) const {
  return impl_->run(CHOLMOD_L, impl_->run(CHOLMOD_P, b));
}

Eigen::MatrixXd SparseCholesky::upper_solve(const Eigen::MatrixXd& b) const {
  return impl_->run(CHOLMOD_Pt, impl_->run(CHOLMOD_Lt, b));
}

}  // namespace forcegrid
