#pragma once
// Sparse Cholesky of a symmetric positive definite matrix by CHOLMOD's supernodal factorisation
// (SuiteSparse), with the triangular half-solves that the buckling eigenproblem needs. With the
// fill-reducing permutation P, P A P^T = L L^T.
#include <memory>

#include <Eigen/Sparse>

namespace forcegrid {

class SparseCholesky {
 public:
  //! Factorises A (both triangles stored, or the lower one). Throws SolverError if A is not
  //! positive definite.
  explicit SparseCholesky(const Eigen::SparseMatrix<double>& A);
  ~SparseCholesky();
  SparseCholesky(const SparseCholesky&) = delete;
  SparseCholesky& operator=(const SparseCholesky&) = delete;

  Eigen::VectorXd solve(const Eigen::VectorXd& b) const;  //!< A^-1 b
  //! L^-1 P b, every column of b at once (one pass over L serves them all: the solves are bound by
  //! reading the factor, so k columns cost far less than k solves).
  Eigen::MatrixXd lower_solve(const Eigen::MatrixXd& b) const;
  Eigen::MatrixXd upper_solve(const Eigen::MatrixXd& b) const;  //!< P^T L^-T b, every column of b
  Eigen::Index rows() const { return rows_; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  Eigen::Index rows_ = 0;
};

}  // namespace forcegrid
