#pragma once
// The trajectory-guided grid (the stress-trajectory paper, §4.3.2-4.4): guide curves (stress trajectories) laid
// out by guide_layout.h become front on both of their sides with priority v = 0, the boundary with
// v = 10, layered by n R (R = 10): the rods along the curves are made first and stay rods; their
// nodes are held fixed by the optimisation.
#include <vector>

#include "forcegrid/meshing/guide_layout.h"
#include "forcegrid/meshing/surface_mesher.h"

namespace forcegrid {

struct GuidedMeshOptions {
  MeshOptions mesh;
  double trajectory_kind = 0.0;  //!< v of segments advanced from a trajectory
  double boundary_kind = 10.0;   //!< v of segments advanced from the boundary
  double layer_factor = 10.0;    //!< R [m]
  double clearance = 0.6;        //!< lay_out_guides' clearance [sizes]
  bool cut_free_ends = false;    //!< lay_out_guides' cut_free_ends
};

struct GuidedMesh {
  SurfaceMesh mesh;
  //! Per piece of a guide curve in the grid: its grid nodes in order (a closed piece repeats its
  //! first node at the end); each consecutive pair is a rod tagged trajectory.
  std::vector<std::vector<int>> curve_nodes;
  int crossings = 0, carried_ends = 0, dropped_pieces = 0, boundary_pins = 0;
};

GuidedMesh mesh_surface_guided(const Face& face, const GuidedMeshOptions& options,
                               const std::vector<GuideCurve>& curves, Progress& progress);

}  // namespace forcegrid
