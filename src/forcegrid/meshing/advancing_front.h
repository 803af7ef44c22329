#pragma once
// Advancing-front triangulation of a face in its parameter plane, with lengths measured on the
// surface (the stress-trajectory paper, §4.3.3; Lee & Hobbs 1998; Tristano, Owen & Canann 1998).
//
// The front is a set of directed segments with the unmeshed region on their left in (u,v). The base
// segment is the one of least priority rho = v + l + min(n, n_cap) R (the stress-trajectory paper, eq. 5, with n_cap =
// inf): v the kind of the segment (0 advanced from a trajectory, 10 from the boundary), l its 3D length [m], n its
// layer (generations from the starting front), R an amplification factor. From the base a triangle is made with either
// a new node, placed so that its two new rods have the target length on the surface, or an existing front node,
// whichever makes the better element by the stress-trajectory paper's E(T); then the front is updated.
#include <array>
#include <vector>

#include "forcegrid/core/progress.h"
#include "forcegrid/geometry/face.h"
#include "forcegrid/meshing/size_field.h"

namespace forcegrid {

struct FrontSegment {
  int a = 0, b = 0;    //!< node indices; the unmeshed region is to the left of a -> b in (u,v)
  double kind = 10.0;  //!< v in rho = v + l + n R
  int layer = 0;       //!< n in rho
  //! A constraint (trajectory) segment: give it in both directions with both_sides set, so that
  //! the pair does not cancel and both sides are meshed.
  bool both_sides = false;
};

struct AdvancingFrontOptions {
  SizeField size;
  double layer_factor = 10.0;  //!< R in rho = v + l + n R [m]
  //! n is counted up to this layer: 1 makes the boundary row first and then shortest-first.
  int layer_cap = 1 << 30;
  //! Existing front nodes within this multiple of the target size of the base midpoint are candidates.
  double search_radius = 1.6;
  //! A base that bounds a small hole of the front (4 to max_hole_sides sides: a cell of the principal
  //! net) closes it with triangles on its corners, the diagonals as short as can be and none above
  //! h_max (a quadrilateral: its shorter diagonal, one brace per cell).
  bool close_holes = false;
  int max_hole_sides = 6;
  //! A small hole with no such brace (its diagonals longer than h_max) gets a node inside, joined to
  //! every corner by a rod within [h_min, h_max], where one can be placed (else the front fills it).
  bool centre_wide_holes = false;
  //! The braces are taken out afterwards (the principal net's brace = "none"): a small hole is closed
  //! on its corners whatever the length of its diagonals, so that it stays one panel, never filled.
  bool braces_any_length = false;
};

struct FrontMesh {
  std::vector<Vec2> uv;                       //!< #nodes
  std::vector<Vec3> xyz;                      //!< #nodes [m]
  std::vector<std::array<int, 3>> triangles;  //!< #triangles, counter-clockwise in (u,v)
};

//! Meshes the region enclosed by front. uv, xyz: the #nodes the segments refer to (kept in the
//! result in the same order; new nodes follow). Throws MeshingError if the front cannot be closed.
FrontMesh advance_front(const Face& face, std::vector<Vec2> uv, std::vector<Vec3> xyz,
                        const std::vector<FrontSegment>& front, const AdvancingFrontOptions& options,
                        Progress& progress);

}  // namespace forcegrid
