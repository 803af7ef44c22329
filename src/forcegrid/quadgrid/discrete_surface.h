#pragma once
// The discrete surface that the flattening paper flattens: a fine triangulation of the face (forcegrid's own
// surface mesher in (u,v), so trimmed faces, holes and poles come for free), cut open along seams
// so that it is a disc (with holes) that can lie in the plane.
#include <array>
#include <optional>
#include <vector>

#include "forcegrid/core/progress.h"
#include "forcegrid/core/types.h"
#include "forcegrid/geometry/face.h"

namespace forcegrid {

struct DiscreteSurface {
  std::vector<Vec3> xyz;                      //!< #vertices [m]
  std::vector<Vec2> uv;                       //!< #vertices, unwrapped: a vertex on a seam has one copy per side
  std::vector<int> node;                      //!< #vertices: the mesh node each copy comes from (seam copies share it)
  std::vector<std::array<int, 3>> triangles;  //!< counter-clockwise in (u,v)
  //! #vertices: 1 where the vertex lies on a real boundary edge of the face (not a seam, not a pole).
  std::vector<std::uint8_t> on_boundary;
  //! #vertices: 1 where two face edges meet (a corner of the face or an end of its seam).
  std::vector<std::uint8_t> corner;
  //! #vertices: 1 where the vertex lies on a seam (the cut surface has a copy on each side).
  std::vector<std::uint8_t> on_seam;
  //! #vertices: 1 at a pole (a face edge that is one point, where the surface has no normal).
  std::vector<std::uint8_t> pole;
  //! Boundary loops of the cut surface, the surface on their left: seams appear as two chains.
  std::vector<std::vector<int>> loops;
  int vertex_count() const { return static_cast<int>(xyz.size()); }
};

//! Triangulates face with triangles of about cell [m] and cuts the result open along its seams.
DiscreteSurface discrete_surface(const Face& face, double cell, Progress& progress);

//! The cut surface closed again along its seams (one vertex per mesh node; the triangles in the
//! same order, so a triangle located on the cut surface is the same triangle here), when that
//! leaves a surface that can lie in the plane: no handle and at least one boundary loop (a dome
//! whose pole closes it, a funnel or a tube, which flatten to a disc or a ring with nothing cut).
//! Lattice lines then run across where the seam was, with no seam nodes to match. Otherwise (a
//! closed or a handled surface): nullopt, and the cut surface is the one to flatten.
std::optional<DiscreteSurface> seams_closed(const DiscreteSurface& cut);

//! Locates (u,v) points in the cut surface: the triangle holding a point and its barycentric
//! coordinates, trying the point's periodic images too.
class SurfaceLocator {
 public:
  SurfaceLocator(const DiscreteSurface& surface, const Vec2& periods);
  //! Triangle index (-1: outside the surface) and barycentric coordinates.
  int locate(const Vec2& uv, Vec3& bary) const;

 private:
  const DiscreteSurface& s_;
  Vec2 periods_, lo_, cell_;
  int nx_ = 1, ny_ = 1;
  std::vector<std::vector<int>> buckets_;
  int locate_once(const Vec2& uv, Vec3& bary) const;
};

}  // namespace forcegrid
