#pragma once
// Membrane forces at the nodes and their principal values and directions in the tangent plane.
#include <vector>

#include "forcegrid/fem/shell_model.h"

namespace forcegrid {

struct NodalStress {
  Eigen::Matrix3d N = Eigen::Matrix3d::Zero();  //!< membrane force tensor in 3D [kN/m]
  Vec3 normal = Vec3::UnitZ();                  //!< tangent-plane normal (area-weighted)
  double N1 = 0, N2 = 0;                        //!< principal forces, N1 >= N2 [kN/m]
  Vec3 d1 = Vec3::UnitX(), d2 = Vec3::UnitY();  //!< their unit directions (d1 x d2 = normal)
  //! No direction: N1 - N2 at or below isotropic_tolerance max(|N1|, |N2|), or at or below the
  //! absolute floor [kN/m] (a force small against the load scale).
  bool isotropic = false;
};

//! Principal membrane forces of each element at its centroid: #elements.
std::vector<NodalStress> element_principal(const ShellModel& m, const ShellSolution& s,
                                           double isotropic_tolerance = 0.05, double floor = 0.0);

//! Nodal recovery: the element tensors averaged by area over the elements around each node, then
//! projected onto the node's tangent plane: #nodes.
std::vector<NodalStress> nodal_stress(const ShellModel& m, const ShellSolution& s, double isotropic_tolerance = 0.05,
                                      double floor = 0.0);

}  // namespace forcegrid
