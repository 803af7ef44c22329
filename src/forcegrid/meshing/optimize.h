#pragma once
// Grid optimisation (the stress-trajectory paper, §4.4) on the merged grid, so that it works across seams: Laplacian
// smoothing that accepts a move only when the local sum of E(T) decreases, the node re-projected
// onto the surface; edge swaps where they improve valence without spoiling E(T), or improve E(T)
// without spoiling valence. Orientation is judged in 3D against the surface normal, so triangles
// spanning a seam or touching a pole are judged like any other.
#include <array>
#include <cstdint>
#include <vector>

#include "forcegrid/core/progress.h"
#include "forcegrid/geometry/face.h"
#include "forcegrid/meshing/advancing_front.h"
#include "forcegrid/meshing/size_field.h"

namespace forcegrid {

struct OptimizeOptions {
  SizeField size;
  int rounds = 4;            //!< smoothing + swapping rounds
  int smoothing_sweeps = 3;  //!< smoothing sweeps per round
  bool swaps = true;
  //! No move of the angle polish, and no swap other than one that unfolds a pair or opens a sliver,
  //! takes a rod out of [size.h_min, size.h_max]. (The E(T) smoothing is left free: it evens lengths
  //! already, and held to the range as well it left a 13.8 degree angle on the built-in Sun Valley.)
  bool rods_in_range = false;
};

struct OptimizeResult {
  double et_total_before = 0, et_total_after = 0;  //!< sum of E(T) over the triangles
  int moves = 0, swaps = 0;
  int splits = 0;  //!< nodes added inside slivers that no swap could open
};

//! A boundary node that may slide along its boundary edge: edge k of loop l at parameter t.
struct SlidingNode {
  int loop = -1;  //!< -1: the node does not slide
  int edge = -1;
  double t = 0.0;
};

struct MeshConstraints {
  std::vector<std::uint8_t> fixed;               //!< #nodes flags (or empty): nodes that must not move
  std::vector<std::array<int, 2>> locked_edges;  //!< node pairs that must stay rods (trajectories)
  //! #nodes (or empty): boundary nodes that may move along their edge. Other boundary nodes, and
  //! poles, are fixed whatever `fixed` says.
  std::vector<SlidingNode> sliding;
};

//! Optimises mesh in place (a conforming mesh: seam and pole copies already merged). progress, if
//! given, is updated once per round.
OptimizeResult optimize_mesh(const Face& face, FrontMesh& mesh, const MeshConstraints& constraints,
                             const OptimizeOptions& options, Progress* progress = nullptr);

}  // namespace forcegrid
