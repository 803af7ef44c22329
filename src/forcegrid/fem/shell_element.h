#pragma once
// Flat triangular shell element: Allman's membrane triangle with drilling rotations (1984) plus the
// discrete Kirchhoff triangle for bending (Batoz, Bathe & Ho 1980). Both are built the same way: a
// quadratic six-node field (displacements for the membrane, normal rotations for bending) whose
// mid-side values follow from the corner freedoms; strains from that field, integrated exactly by
// the three-point rule. 6 freedoms per node: ux, uy, uz, rx, ry, rz (global axes).
#include <array>

#include <Eigen/Dense>

#include "forcegrid/core/types.h"

namespace forcegrid {

struct ShellSection {
  double E = 2.1e8;        //!< Young's modulus [kN/m^2]
  double nu = 0.3;         //!< Poisson's ratio
  double thickness = 0.1;  //!< [m]
  //! Drilling penalty: k = drilling_factor * E t A on the difference between each corner's
  //! rotation and the element's continuum rotation (removes Allman's spurious mode).
  double drilling_factor = 1e-3;
};

using Mat18 = Eigen::Matrix<double, 18, 18>;
using Vec18 = Eigen::Matrix<double, 18, 1>;

//! Local frame of a triangle: rows e1 (along edge 1-2), e2, e3 (normal, counter-clockwise).
Eigen::Matrix3d triangle_frame(const std::array<Vec3, 3>& x);

//! Element stiffness in global axes, freedoms ordered node by node (ux uy uz rx ry rz) [kN/m, kN].
Mat18 shell_stiffness(const std::array<Vec3, 3>& x, const ShellSection& s);

//! Stress resultants at the centroid in the element frame: membrane forces N = (Nxx, Nyy, Nxy)
//! [kN/m] and moments M = (Mxx, Myy, Mxy) [kN m/m], from the global displacements u (18).
struct ShellResultants {
  Eigen::Vector3d N = Eigen::Vector3d::Zero();
  Eigen::Vector3d M = Eigen::Vector3d::Zero();
  Eigen::Matrix3d frame = Eigen::Matrix3d::Identity();  //!< rows e1, e2, e3
};
ShellResultants shell_resultants(const std::array<Vec3, 3>& x, const ShellSection& s, const Vec18& u);

}  // namespace forcegrid
