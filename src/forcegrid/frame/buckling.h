#pragma once
// Linear buckling: the lowest load factor lambda_cr with (K + lambda K_G) phi = 0, K_G the
// geometric stiffness of the axial forces of a static solution (the stress-trajectory paper's grids are single-layer
// shells, governed by stability). Solved as the largest eigenvalue mu = 1 / lambda of the standard
// symmetric problem C^-1 (-K_G) C^-T z = mu z with K = C C^T (sparse Cholesky), by Spectra's
// Lanczos iteration.
#include "forcegrid/frame/frame_model.h"

namespace forcegrid {

struct BucklingResult {
  double factor = 0;                   //!< lambda_cr; infinity when no member is in compression
  Eigen::VectorXd mode;                //!< 6 #nodes buckling mode, largest translation 1
  std::vector<double> factors;         //!< the lowest `modes` load factors, ascending (factors[0] = factor)
  std::vector<Eigen::VectorXd> modes;  //!< their modes, each with largest translation 1
  bool converged = false;
};

//! The lowest `modes` buckling load factors of the frame under the axial forces of solution.
BucklingResult buckling_factor(const FrameModel& model, const FrameSolution& solution, int modes = 1);
//! The same for each of several solutions (load states) of one frame, from one factorisation of K.
std::vector<BucklingResult> buckling_factors(const FrameModel& model,
                                             const std::vector<const FrameSolution*>& solutions, int modes = 1);

}  // namespace forcegrid
