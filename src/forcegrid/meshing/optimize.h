#pragma once
// Grid optimisation (seed 1, section 4.4): Laplacian smoothing that accepts a move only when the
// local sum of E(T) decreases, nodes re-projected onto the surface; edge swaps where they improve
// valence without spoiling E(T) or improve E(T) without spoiling valence.
#include <cstdint>
#include <vector>

#include "forcegrid/geometry/face.h"
#include "forcegrid/meshing/advancing_front.h"
#include "forcegrid/meshing/size_field.h"

namespace forcegrid {

struct OptimizeOptions {
  SizeField size;
  int rounds = 4;           //!< smoothing + swapping rounds
  int smoothing_sweeps = 3; //!< smoothing sweeps per round
  bool swaps = true;
};

struct OptimizeResult {
  double et_total_before = 0, et_total_after = 0;  //!< sum of E(T) over the triangles
  int moves = 0, swaps = 0;
};

//! Optimises mesh in place. fixed: #nodes flags of nodes that must not move (boundary, trajectory);
//! locked_edges: node pairs (either order) that must stay rods; no_valence: #nodes flags of nodes
//! whose valence is not a target (the split copies of a pole or seam, merged afterwards).
OptimizeResult optimize_mesh(const Face& face, FrontMesh& mesh, const std::vector<std::uint8_t>& fixed,
                             const std::vector<std::array<int, 2>>& locked_edges,
                             const std::vector<std::uint8_t>& no_valence,
                             const OptimizeOptions& options);

}  // namespace forcegrid
