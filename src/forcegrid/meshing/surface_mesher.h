#pragma once
// The plain surface mesher: boundary division, advancing front, optimisation, then the split copies
// of seam and pole nodes merged into one node each.
#include "forcegrid/core/grid.h"
#include "forcegrid/core/progress.h"
#include "forcegrid/geometry/face.h"
#include "forcegrid/meshing/advancing_front.h"
#include "forcegrid/meshing/boundary_division.h"
#include "forcegrid/meshing/optimize.h"

namespace forcegrid {

struct MeshOptions {
  SizeField size;
  //! Front priority rho = v + l + min(n, layer_cap) R with R = layer_factor_per_h * h: the default
  //! meshes the row along the boundary first, then always the shortest segment (plain grid).
  double layer_factor_per_h = 1.0;
  int layer_cap = 1;
  double boundary_kind = 10.0;  //!< v of the boundary's segments
  bool optimize = true;
  int optimize_rounds = 4;
  bool close_holes = false;        //!< see AdvancingFrontOptions::close_holes
  int max_hole_sides = 6;          //!< see AdvancingFrontOptions::max_hole_sides
  bool centre_wide_holes = false;  //!< see AdvancingFrontOptions::centre_wide_holes
  bool braces_any_length = false;  //!< see AdvancingFrontOptions::braces_any_length
  bool rods_in_range = false;      //!< see OptimizeOptions::rods_in_range
};

struct MeshTimings {
  double divide_s = 0, front_s = 0, optimize_s = 0, merge_s = 0;
};

struct SurfaceMesh {
  Grid grid;  //!< with on_boundary: the loop and the face edges (BoundaryEdge::edge_index) of each node
  std::vector<int> constraint_nodes;  //!< grid node of each FrontConstraints node
  OptimizeResult optimization;
  MeshTimings timings;
  int boundary_nodes = 0;
};

//! Triangular grid on face with rods of about options.size.h. Throws InvalidInput for a size that
//! does not fit the face, MeshingError if meshing fails.
SurfaceMesh mesh_surface(const Face& face, const MeshOptions& options, Progress& progress);

//! Interior constraint curves for the front: nodes and the segments between them (indices into
//! these nodes). Each segment becomes front on both of its sides with priority kind (v), stays a
//! rod (tagged trajectory) and its nodes are held fixed by the optimisation.
struct FrontConstraints {
  std::vector<Vec2> uv;   //!< #constraint nodes
  std::vector<Vec3> xyz;  //!< #constraint nodes [m]
  std::vector<std::array<int, 2>> segments;
  double kind = 0.0;
  //! #constraint nodes (or empty): the boundary node (index into the division) a constraint node
  //! is, where a curve ends on the boundary; -1 for a node inside.
  std::vector<int> boundary_node;
};

//! The same with constraint curves (the guided grid builds on this).
SurfaceMesh mesh_surface(const Face& face, const MeshOptions& options, const FrontConstraints& guide,
                         Progress& progress);
//! The same on a given boundary division (one with pins where the curves end on the boundary).
SurfaceMesh mesh_surface(const Face& face, const MeshOptions& options, const BoundaryDivision& division,
                         const FrontConstraints& guide, Progress& progress);

//! Checks a size field against a face: finite, positive, ordered, not below 1e-6 of the face's
//! extent and not larger than the face. Throws InvalidInput naming the offending value.
void check_size(const Face& face, const SizeField& size);
//! The checks that need no face: finite, positive, min <= h <= max.
void check_size(const SizeField& size);

//! Merges nodes that coincide in 3D (within tol [m]) and drops the triangles that collapse.
//! Returns the old-to-new node map.
std::vector<int> merge_coincident_nodes(FrontMesh& mesh, const std::vector<int>& candidates, double tol);

}  // namespace forcegrid
