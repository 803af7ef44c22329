#pragma once
// The trajectory-guided grid (seed 1, sections 4.3.2-4.3.3): guide curves (stress trajectories) are
// divided by the size field and become front on both of their sides with priority v = 0, the
// boundary with v = 10, layered by n R (R = 10): the rods along the curves are made first and stay
// rods; their nodes are held fixed by the optimisation (section 4.4).
//
// This first version takes curves that lie inside the (u,v) domain; curves that end on the boundary
// are trimmed half a size short of it, and curves that cross a seam are not yet split there.
#include <vector>

#include "forcegrid/meshing/surface_mesher.h"

namespace forcegrid {

struct GuideCurve {
  std::vector<Vec2> uv;  //!< #points in the face's (u,v) domain
  bool closed = false;
};

struct GuidedMeshOptions {
  MeshOptions mesh;
  double trajectory_kind = 0.0;  //!< v of segments advanced from a trajectory
  double boundary_kind = 10.0;   //!< v of segments advanced from the boundary
  double layer_factor = 10.0;    //!< R
};

struct GuidedMesh {
  SurfaceMesh mesh;
  std::vector<std::vector<int>> curve_nodes;  //!< per curve, its grid nodes in order
};

GuidedMesh mesh_surface_guided(const Face& face, const GuidedMeshOptions& options,
                               const std::vector<GuideCurve>& curves, Progress& progress);

}  // namespace forcegrid
