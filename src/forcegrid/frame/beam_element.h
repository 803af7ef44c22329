#pragma once
// The rigid-jointed 3D beam: Euler-Bernoulli bending about both section axes, axial force and
// Saint-Venant torsion, 12 freedoms (ux uy uz rx ry rz at each end); the geometric stiffness of the
// axial force for linear buckling (McGuire, Gallagher & Ziemian, Matrix Structural Analysis, ch. 9,
// without the Wagner terms of warping).
#include <Eigen/Dense>

#include "forcegrid/core/types.h"
#include "forcegrid/frame/section.h"

namespace forcegrid {

using Mat12 = Eigen::Matrix<double, 12, 12>;
using Vec12 = Eigen::Matrix<double, 12, 1>;

struct BeamMaterial {
  double E = 2.06e8;  //!< Young's modulus [kN/m^2] (steel, 206 GPa)
  double G = 7.92e7;  //!< shear modulus [kN/m^2]
};

//! Local axes of a member from a to b: rows x (along the member), y, z. y is the component of
//! y_hint normal to x (another axis if y_hint is parallel to x). #3 by 3, orthonormal, right-handed.
Eigen::Matrix3d member_axes(const Vec3& a, const Vec3& b, const Vec3& y_hint);

//! Stiffness in local axes [kN/m, kN, kN m]; L the length [m].
Mat12 beam_stiffness_local(const Section& s, const BeamMaterial& m, double L);

//! Geometric stiffness in local axes for axial force N [kN] (tension positive).
Mat12 beam_geometric_stiffness_local(const Section& s, double N, double L);

//! Block-diagonal rotation from global to local freedoms: u_local = T u_global.
Mat12 beam_rotation(const Eigen::Matrix3d& axes);

//! Equivalent nodal loads in local axes of a uniform load q [kN/m] given in local axes.
Vec12 uniform_load_local(const Vec3& q, double L);

}  // namespace forcegrid
