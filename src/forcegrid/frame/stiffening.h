#pragma once
// Stiffening for stability. After the members are sized for strength, sections grow where the lowest
// buckling modes store their strain energy, the most strain energy per kilogram of steel first, until
// the elastic critical load factor lambda_cr (found with each member cut into elements, refine.h)
// reaches its target. Each round estimates the gain by the Rayleigh quotient of the mode,
//   lambda' ~ lambda (U + sum dU_i) / U,   U = phi^T K phi,   dU_i = phi_i^T (K_i' - K_i) phi_i,
// for every mode below the target (of every combination stiffened for), takes the members with the
// largest sum over those modes of
// dU_i / (U need) per kilogram until every estimate reaches the target, checks
// the strength again (sections only grow) and finds the new lowest mode. The estimate holds the mode
// and the axial forces fixed; it is an upper bound, so the rounds go on until the target is met.
#include <memory>
#include <string>
#include <vector>

#include "forcegrid/frame/buckling.h"
#include "forcegrid/frame/sizing.h"

namespace forcegrid {

struct StiffeningOptions {
  double buckling_factor_min = 10.0;  //!< the target lambda_cr
  int elements_per_member = 2;        //!< in the buckling analyses (refine.h)
  int modes = 6;                      //!< buckling modes found each round (all below the target rise)
  int max_rounds = 30;
};

struct StiffeningResult {
  BucklingResult buckling;  //!< of the final frame under its critical combination, modes over its own nodes
  std::vector<BucklingResult> by_combination;  //!< per combination of the loads (those not stiffened for: empty)
  //! Per combination: the last buckling analysis over the refined frame, every mode (shared: the
  //! results are copied per combination).
  std::shared_ptr<const std::vector<BucklingResult>> refined;
  int critical = -1;  //!< the combination of the lowest lambda_cr
  //! The lowest mode over the refined frame's nodes (refine.h: the frame's nodes, then each member's
  //! interior nodes), largest translation 1: members that buckle between their joints show there.
  Eigen::VectorXd refined_mode;
  int elements_per_member = 1;
  int rounds = 0;    //!< rounds, each beginning with a buckling analysis
  int analyses = 0;  //!< buckling analyses made: the rounds, less the first where it was known
  int members_stiffened = 0;
  bool met = false;        //!< lambda_cr >= target (or nothing is in compression)
  bool exhausted = false;  //!< not met because no section in the catalogue is stiffer where the short modes bend
  std::string why;         //!< when not met: what stopped the stiffening
};

//! What stiffen_for_buckling(m, ..., c, ...) would return for combination c of a frame whose joint stiffening
//! (for several combinations at once, c among them) ended met or exhausted, so that the sections are final for c
//! too. False when the joint one ended otherwise (c alone might then be stiffened further).
bool stiffening_of_one(const StiffeningResult& joint, int c, double target, StiffeningResult& out);

//! The buckling factors of m with each member cut into n elements, under m's loads as they are.
BucklingResult refined_buckling(const FrameModel& m, int n, int modes);

//! Stiffens m (sized for strength in sizing under loads) until lambda_cr under each of the
//! combinations of loads is at least o.buckling_factor_min: each round finds every combination's
//! lowest modes and raises all that are short at once; the strength is checked again for every
//! ultimate combination, and sizing is updated with the final analysis. known: a stiffening of m
//! with its present sections and as many elements per member (for another target, or for several
//! combinations at once), whose last analyses of these combinations stand for the first round's.
StiffeningResult stiffen_for_buckling(FrameModel& m, SizingResult& sizing, const LoadSet& loads,
                                      const std::vector<int>& combinations, const SizingOptions& so,
                                      const std::vector<int>& member_catalogue,
                                      const std::vector<std::vector<int>>& catalogues, const StiffeningOptions& o,
                                      const StiffeningResult* known = nullptr);
//! The same for one combination.
StiffeningResult stiffen_for_buckling(FrameModel& m, SizingResult& sizing, const LoadSet& loads, int combination,
                                      const SizingOptions& so, const std::vector<int>& member_catalogue,
                                      const std::vector<std::vector<int>>& catalogues, const StiffeningOptions& o,
                                      const StiffeningResult* known = nullptr);

}  // namespace forcegrid
