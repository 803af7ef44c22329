#pragma once
// Linear static analysis of a shell of flat triangles: assembly, supports, solve, resultants.
// The FE mesh is handed in by the caller (forcegrid's own mesher on the face, or any triangulation).
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Sparse>

#include "forcegrid/fem/shell_element.h"

namespace forcegrid {

//! Freedom index within a node: translations then rotations.
//! The six freedoms of a node, in the order of its block of the displacement vector.
enum class Dof : int { ux = 0, uy = 1, uz = 2, rx = 3, ry = 4, rz = 5 };

//! Translation of node along direction held at zero (a roller normal to the surface, a skew support).
struct SkewSupport {
  int node = 0;
  Vec3 direction = Vec3::UnitZ();
};

struct ShellModel {
  std::vector<Vec3> xyz;                      //!< #nodes positions [m]
  std::vector<std::array<int, 3>> triangles;  //!< #elements
  ShellSection section;
  std::vector<std::uint8_t> fixed;  //!< 6 #nodes flags: freedom held at zero (empty: none)
  std::vector<SkewSupport> skew;    //!< translations held at zero along a direction
  Eigen::VectorXd load;             //!< 6 #nodes nodal forces [kN] and moments [kN m]

  explicit ShellModel(int nodes = 0) { resize(nodes); }
  void resize(int nodes);
  int node_count() const { return static_cast<int>(xyz.size()); }
  void fix(int node, Dof d) { fixed[6 * node + static_cast<int>(d)] = 1; }
};

struct ShellSolution {
  Eigen::VectorXd u;                      //!< 6 #nodes displacements [m] and rotations [rad]
  std::vector<ShellResultants> elements;  //!< #elements, at centroids
  int dofs = 0;                           //!< free freedoms solved for
  double assemble_s = 0, solve_s = 0;
};

//! Solves K u = f. Throws InvalidInput naming the rigid-body motion the supports leave free, and
//! SolverError if the factorisation fails otherwise.
ShellSolution solve_shell(const ShellModel& model);

//! The rigid-body motions (3 translations, 3 rotations about the centroid) that no support
//! restrains, described in words ("translation along x", ...); empty when the model is stable.
std::vector<std::string> free_rigid_motions(const ShellModel& model);

}  // namespace forcegrid
