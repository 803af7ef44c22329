#pragma once
// Shell results for ParaView and spreadsheets.
#include <filesystem>
#include <vector>

#include "forcegrid/core/grid.h"
#include "forcegrid/fem/stress_recovery.h"

namespace forcegrid {

//! Point data: N1, N2 [kN/m], d1, d2 (unit vectors), isotropic (0/1), displacement [m]. Cell data
//! (when elements are given, one per triangle): N_local (Nxx, Nyy, Nxy) [kN/m] and M_local (Mxx,
//! Myy, Mxy) [kN m/m] in each element's frame (x along its first side), at the centroid.
void write_stress_vtu(const Grid& mesh, const std::vector<NodalStress>& s, const Eigen::VectorXd& u,
                      const std::filesystem::path& path, const std::vector<ShellResultants>* elements = nullptr);
//! x, y, z, u, v, N1, N2, d1x, d1y, d1z, d2x, d2y, d2z, isotropic per node.
void write_stress_csv(const Grid& mesh, const std::vector<NodalStress>& s, const std::filesystem::path& path);

}  // namespace forcegrid
