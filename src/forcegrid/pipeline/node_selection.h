#pragma once
// The nodes a [[support]] or a line [[load]] acts on: boundary nodes chosen by a predicate, by loop
// or by edge index, or any node by a predicate over all nodes or as the nearest node to a point.
// Loop and edge indices are checked against the face before any grid is made, so that a wrong index
// is refused with the valid range instead of selecting nothing or less than was meant.
#include <array>
#include <vector>

#include "forcegrid/core/grid.h"
#include "forcegrid/geometry/face.h"
#include "forcegrid/io/project_file.h"

namespace forcegrid {

//! InvalidInput naming sel's key if one of its loops or edges is not a boundary loop or boundary
//! edge of face (a seam or a pole is no boundary), with the valid indices in the message.
void check_selection(const Face& face, const BoundarySelection& sel);

//! The nodes of a grid that sel chooses (node_loop, node_edges: #nodes, the loop and the edges
//! each boundary node lies on, -1 for none). InvalidInput naming sel if none is chosen.
//! point_distance: if given, receives the largest distance from one of sel.points to its node [m].
std::vector<int> select_nodes(const Grid& grid, const std::vector<int>& node_loop,
                              const std::vector<NodeEdges>& node_edges, const BoundarySelection& sel,
                              double* point_distance = nullptr);

}  // namespace forcegrid
