#pragma once
// Geometrically nonlinear analysis of a rigid-jointed frame: the co-rotational form of the 3D beam
// (Crisfield 1990; Battini & Pacoste 2002). Each element carries a frame that follows its chord and
// the mean of its two end triads; relative to that frame the deformations stay small, so the beam of
// beam_element.h applies there, with the axial strain of the shallow-beam theory
//   eps = (l - L) / L + (2 ta^2 - ta tb + 2 tb^2) / 30   (per bending plane, ta, tb end rotations)
// so that one element reproduces the consistent geometric stiffness of the linear buckling analysis.
// Large rotations of the nodes are kept as rotation matrices and updated by the exponential map of
// the spin increments. An element's internal forces are the gradient of its strain energy, written
// out by the chain rule through the co-rotated frame (corotational_element.h; a test checks it
// against automatic differentiation); its tangent stiffness is the central difference of that exact
// gradient, made symmetric (exact at equilibrium for conservative loads), or for large frames the
// linear and geometric stiffness in the co-rotated axes.
#include <vector>

#include <Eigen/Sparse>

#include "forcegrid/frame/frame_model.h"

namespace forcegrid {

//! A deformed configuration: node positions and node rotations from the initial geometry.
struct FrameState {
  std::vector<Vec3> x;
  std::vector<Eigen::Matrix3d> R;
  explicit FrameState(const FrameModel& m);
  //! Displacements and rotation vectors as one 6 #nodes vector (FrameSolution::u).
  Eigen::VectorXd displacements(const FrameModel& m) const;
  //! Moves the nodes by du (6 #nodes: translations and spin increments).
  void advance(const Eigen::VectorXd& du);
};

class CorotationalFrame {
 public:
  explicit CorotationalFrame(const FrameModel& model);
  //! The internal forces (6 #nodes, the work-conjugates of translations and spins) in state s.
  Eigen::VectorXd internal_forces(const FrameState& s) const;
  //! The tangent stiffness (6n by 6n; rollers are held by FreeFreedoms). consistent: the
  //! central difference of the exact gradient; otherwise the linear and geometric stiffness of
  //! beam_element.h in each element's co-rotated axes with its present axial force (twenty times
  //! cheaper; Newton-Raphson then converges linearly, to the same equilibrium).
  Eigen::SparseMatrix<double> tangent(const FrameState& s, bool consistent = true) const;
  //! One element's tangent (12 by 12, freedoms of a then b), as in tangent.
  Mat12 element_tangent(size_t member, const FrameState& s, bool consistent) const;
  //! Each member's forces in state s, in its co-rotated axes (MemberForces as in solve_frame).
  std::vector<MemberForces> member_forces(const FrameState& s) const;
  //! The reference load vector (6 #nodes): nodal loads and the members' uniform loads as end forces.
  const Eigen::VectorXd& reference_load() const { return load_; }
  const FrameModel& model() const { return model_; }

 private:
  const FrameModel& model_;
  Eigen::VectorXd load_;
  std::vector<Vec12> equivalent_;      //!< #members: end forces of the uniform loads, local axes
  std::vector<Eigen::Matrix3d> axes_;  //!< #members: initial axes as columns (x along the member)
  std::vector<double> length_;         //!< #members: initial lengths
};

}  // namespace forcegrid
