#pragma once
// The principal layout's net (docs/principal-grid.md): rods along both families of principal
// stress trajectories, traced at the cell size and crossed into shared nodes; each quadrilateral
// cell braced by one diagonal (the front closes it on the shorter one), or left a quad panel.
#include <array>

#include "forcegrid/core/grid.h"
#include "forcegrid/meshing/size_field.h"

namespace forcegrid {

//! The cell side s of the net: its diagonal s sqrt(2) just inside h_max (kNetDiagonalShare of it),
//! and s within [h_min, h_max].
constexpr double kNetDiagonalShare = 0.95;
double principal_cell_size(const SizeField& size);

//! Where a trajectory of the net stops short of another of its family, as a share of the cell size
//! (TraceOptions::stop_ratio): at kNetSpacingMargin h_min, since the traced lines come to about 0.88
//! of the stop distance before they stop; within [0.5, 0.95].
constexpr double kNetSpacingMargin = 1.13;
double principal_stop_ratio(const SizeField& size);

//! How close, in cells, a line of the net may run to the boundary, a seam or another line before it
//! is cut there (lay_out_guides' clearance; the guided layout keeps 0.6). 0.65 cells, 1.31 m at
//! h = 2 in [1.5, 3]: a line kept closer makes rods shorter than h_min across to the boundary and
//! thin cells. Measured on the Sun Valley (docs/principal-grid.md), 0.6 / 0.65 / 0.7 / 0.75: rods
//! in range 0.952 / 0.954 / 0.955 / 0.957 and aligned 0.501 / 0.501 / 0.501 / 0.499 in the paper's
//! case; min angle 24.1 / 25.1 / 25.1 / 25.1 degrees under the example's combination; on the
//! built-in Sun Valley under self-weight and snow 20.1 / 21.5 / 14.7 degrees (0.6 / 0.65 / 0.7).
constexpr double kNetClearance = 0.65;

//! The cells of a braced net: clusters of triangles joined across interior rods (braces) with no
//! node inside and no reflex corner, outlined by trajectory and boundary rods, of 4 to kMaxCellSides
//! sides. Most have four corners: the other sides are cut by a division of a long side, a line
//! ending on it, or a line cut back (two cells in one). The front closes holes of as many sides.
constexpr int kMaxCellSides = 10;
struct NetCells {
  std::vector<std::vector<int>> cells;           //!< each cell's corners, counter-clockwise in (u,v)
  std::vector<std::vector<int>> cell_triangles;  //!< each cell's triangles (indices into grid.triangles)
  int other_triangles = 0;                       //!< triangles in no cell: the front's fill
  //! Cells too wide for a brace closed by a fan round a node inside (AdvancingFrontOptions::
  //! centre_wide_holes): counted here, their triangles neither in cells nor in other_triangles.
  int centred_cells = 0;
};
NetCells net_cells(const Grid& grid);
//! The same with the grid's node_normals already at hand.
NetCells net_cells(const Grid& grid, const std::vector<Vec3>& normals);

//! How many of a cell's nodes are corners (kMaxSideAngle, meshing/panel_corner.h): four for a quad
//! with nodes on its sides. normals: node_normals(grid).
int cell_corners(const Grid& grid, const std::vector<int>& cell, const std::vector<Vec3>& normals);

//! `brace = "none"`: every net cell becomes one panel (grid.polygons) and its braces go; the other
//! triangles stay. Rods are rebuilt (trajectory tags kept).
void remove_braces(Grid& grid);

}  // namespace forcegrid
