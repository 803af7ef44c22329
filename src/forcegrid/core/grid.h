#pragma once
// The grid data model that passes between stages: nodes on the surface, panels (triangles, and the
// quadrilaterals and other polygons of quad grids) and the rods (unique edges) that frame them.
#include <array>
#include <cstdint>
#include <string_view>
#include <vector>

#include "forcegrid/core/types.h"

namespace forcegrid {

enum class RodTag : std::uint8_t { interior = 0, boundary = 1, trajectory = 2 };
std::string_view to_string(RodTag tag);

//! The edges of a face's boundary (their Face edge indices) that a grid node lies on, -1 for none:
//! one along an edge, two at a corner, three where an edge too short for a rod was merged into the
//! corner node (see meshing/boundary_division.h).
using NodeEdges = std::array<int, 3>;

//! Where a node lies on its face's boundary: the loop (-1 for none, a node inside) and the edges.
struct BoundaryPlace {
  int loop = -1;
  NodeEdges edges{-1, -1, -1};
};

struct Grid {
  std::vector<Vec3> xyz;                      //!< #nodes positions in model space [m]
  std::vector<Vec2> uv;                       //!< #nodes surface parameters, or empty when unknown
  std::vector<std::array<int, 3>> triangles;  //!< #triangles node indices, counter-clockwise in (u,v)
  std::vector<std::vector<int>> polygons;     //!< panels with 4 or more corners (quad grids), same order
  std::vector<std::array<int, 2>> rods;       //!< #rods node indices, a < b, sorted
  std::vector<RodTag> rod_tags;               //!< #rods
  //! #nodes where each node lies on its face's boundary (the mesher's own, or located afterwards
  //! for another tool's grid: meshing/boundary_selection.h); empty when not known.
  std::vector<BoundaryPlace> on_boundary;

  int node_count() const { return static_cast<int>(xyz.size()); }
};

//! Every panel edge (a, b) in panel order: the triangles' then the polygons'.
std::vector<std::array<int, 2>> panel_edges(const Grid& grid);

//! The triangles and each polygon cut into triangles (ear clipping): for loads, areas and checks.
std::vector<std::array<int, 3>> panel_triangles(const Grid& grid);

//! Rebuilds rods from the panels: every unique edge once, sorted; edges used by one panel only are
//! tagged boundary, the others interior. Keeps the tag of rods that were tagged trajectory before.
void rebuild_rods(Grid& grid);

//! Area-weighted node normals of the grid's panels: #nodes unit vectors (zero where no panel). Each
//! panel's normal is turned to agree with the sum so far, so that a grid whose panels are not
//! consistently oriented (another tool's) still gets its normals.
std::vector<Vec3> node_normals(const Grid& g);

//! The index of the point of xyz nearest to x (the first of equals); -1 when xyz is empty.
int nearest_node(const std::vector<Vec3>& xyz, const Vec3& x);

//! Number of rods meeting at each node: #nodes.
std::vector<int> node_valence(const Grid& grid);

//! The boundary rods: edges (a < b) of exactly one panel, sorted.
std::vector<std::array<int, 2>> boundary_edges(const Grid& grid);

//! Nodes lying on a boundary rod (an edge of exactly one panel): #nodes flags.
std::vector<std::uint8_t> boundary_nodes(const Grid& grid);

//! The smallest box holding every point (min above max when there is none).
Box3 bounding_box(const std::vector<Vec3>& points);

//! Sum of the panel areas in model space [m^2].
double surface_area(const Grid& grid);

}  // namespace forcegrid
