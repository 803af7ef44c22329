#pragma once
// Division of a face's boundary loops into front nodes by 3D arc length and the size field
// (the stress-trajectory paper, §4.3.2). A degenerate edge (a pole) gets as many (u,v) segments as the ring of
// rods around the pole needs; its nodes are one point in 3D and are merged after meshing.
#include <vector>

#include "forcegrid/geometry/face.h"
#include "forcegrid/meshing/size_field.h"

namespace forcegrid {

struct BoundaryNode {
  Vec2 uv = Vec2::Zero();
  Vec3 xyz = Vec3::Zero();
  int loop = 0;            //!< loop index in Face::loops()
  int edge = 0;            //!< edge position in that loop
  double t = 0.0;          //!< parameter on that edge
  bool at_vertex = false;  //!< the first node of its edge: a vertex of the face, never moved
  bool on_degenerate = false;
  bool pinned = false;  //!< a required point (where a trajectory meets the boundary): never moved
  //! Position in the loop of an edge shorter than half h_min merged into this corner node (its
  //! other end dropped, so that it makes no rod), or -1.
  int merged_edge = -1;
};

//! A point the division must contain: edge k of loop l at curve parameter t. Both sides of a seam
//! need the pin (with the same t) to stay identical.
struct BoundaryPin {
  int loop = 0, edge = 0;
  double t = 0.0;
};

struct BoundaryDivision {
  std::vector<BoundaryNode> nodes;      //!< #nodes
  std::vector<std::vector<int>> loops;  //!< per loop, node indices in loop order (closed implicitly)
  std::vector<int> pin_nodes;           //!< #pins: the node each pin became
};

//! Divides every loop of face so that each segment is about size.at(x) long in 3D. Each pin splits
//! its edge there (the stress-trajectory paper, §4.3.2); a pin closer than half a size to a vertex or to another
//! pin becomes that node. An edge shorter than half of size.h_min (a CAD sliver) makes no segment of
//! its own: one of its end nodes is dropped and the other stands for both corners (merged_edge),
//! unless both ends are fixed (a pin, a seam's or a pole's end), when it stays.
BoundaryDivision divide_boundary(const Face& face, const SizeField& size, const std::vector<BoundaryPin>& pins = {});

//! Divides one curve, given by samples of its parameter t, 3D point and size, into n segments of
//! equal size-weighted arc length. Returns the n+1 parameters, first and last included.
//! t, x: #samples parameters and points (increasing t); segments: n >= 1.
std::vector<double> divide_by_arc_length(const std::vector<double>& t, const std::vector<Vec3>& x,
                                         const std::vector<double>& h, int segments);

}  // namespace forcegrid
