#pragma once
// Guide curves (stress trajectories) laid out for the guided front (the stress-trajectory paper, §4.3.2): cut
// where they cross a seam, trimmed where they come closer than 0.6 h to the boundary, ended on the
// boundary where they run into it (the meeting point becomes a pin of the boundary division), their
// crossings made nodes of both, a free end that stops within 0.5 h of another curve carried onto it,
// and divided by 3D arc length into chains of about one size each.
#include <vector>

#include "forcegrid/geometry/face.h"
#include "forcegrid/meshing/boundary_division.h"
#include "forcegrid/meshing/size_field.h"

namespace forcegrid {

struct GuideCurve {
  std::vector<Vec2> uv;  //!< #points in the face's (u,v) domain, or continuous across its seam
  bool closed = false;   //!< the curve returns to its first point
};

struct GuideNode {
  Vec2 uv = Vec2::Zero();
  Vec3 xyz = Vec3::Zero();
  int pin = -1;  //!< index into GuideLayout::pins where the node lies on the boundary, else -1
};

struct GuideLayout {
  std::vector<BoundaryPin> pins;  //!< required points of the boundary division
  std::vector<GuideNode> nodes;
  //! Per piece of a guide curve inside the domain: its nodes in order; a closed piece repeats its
  //! first node at the end. Consecutive nodes are one rod apart.
  std::vector<std::vector<int>> chains;
  int crossings = 0;       //!< crossings of two curves made shared nodes
  int carried_ends = 0;    //!< free ends within 0.5 h of another curve, carried onto it
  int dropped_pieces = 0;  //!< pieces left out: shorter than 0.75 h, or crossing an earlier piece
};

//! clearance: how close, in sizes, a curve may run to the boundary, along a seam or alongside an
//! earlier curve before it is cut there. cut_free_ends: an end that meets nothing (no other curve
//! within 0.5 h) is cut back to the last node before it (the principal net: no line ends inside a
//! cell), else it stays a free end and the front meshes round it.
GuideLayout lay_out_guides(const Face& face, const SizeField& size, const std::vector<GuideCurve>& curves,
                           double clearance = 0.6, bool cut_free_ends = false);

}  // namespace forcegrid
