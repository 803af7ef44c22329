#pragma once
// A face as the rest of forcegrid sees it: a parametric surface r(u,v) with its derivatives and its
// boundary loops (outer first, then holes), each loop a chain of edges known both in 3D and in (u,v).
// OpenCASCADE stays behind the pimpl: build a Face with geometry/face_occt.h (geometry/ and io/ only)
// or with builtin_surface().
#include <memory>
#include <string>
#include <vector>

#include "forcegrid/core/types.h"

namespace forcegrid {

//! One edge of a boundary loop, in the order the loop walks it.
struct BoundaryEdge {
  int edge_index = 0;       //!< index of the edge in the face (stable for one file), for selection
  bool degenerate = false;  //!< collapses to one point in 3D (the pole of a surface of revolution)
  bool seam = false;        //!< the seam of a periodic surface: walked twice, once per side
  double t_start = 0.0;     //!< curve parameter where the loop enters the edge
  double t_end = 1.0;       //!< curve parameter where the loop leaves it (may be < t_start)
  double length = 0.0;      //!< 3D length [m]
};

struct BoundaryLoop {
  std::vector<BoundaryEdge> edges;
  bool outer = false;
};

//! The unit normal r_u x r_v / |r_u x r_v| from the tangents; the zero vector at a singular point
//! (a pole, a collapsed edge), where |r_u x r_v| < 1e-9 (|r_u|^2 + |r_v|^2).
Vec3 unit_normal(const Vec3& ru, const Vec3& rv);

class Face {
 public:
  struct Impl;
  explicit Face(std::shared_ptr<const Impl> impl);

  const std::string& name() const;

  Vec3 point(const Vec2& uv) const;
  //! Position and first derivatives r_u, r_v at uv [m, m per unit of u and v].
  void derivatives(const Vec2& uv, Vec3& p, Vec3& ru, Vec3& rv) const;
  //! unit_normal of the tangents at uv.
  Vec3 normal(const Vec2& uv) const;
  //! point(uv) and normal(uv) from one evaluation.
  void point_and_normal(const Vec2& uv, Vec3& p, Vec3& n) const;
  //! The (u,v) of the surface point closest to x, found by Newton steps from guess.
  Vec2 project(const Vec3& x, const Vec2& guess) const;

  //! Periods of the surface in u and v (0 where it is not closed): a closed surface is evaluated
  //! across its seam by wrapping the parameter.
  Vec2 periods() const;
  //! uv wrapped into the face's parameter range where the surface is closed, clamped elsewhere.
  Vec2 wrap(const Vec2& uv) const;

  //! Parameter range of the face: [umin, vmin] and [umax, vmax].
  Vec2 uv_min() const;
  Vec2 uv_max() const;

  //! Boundary loops, outer first. Loops are oriented so that the face lies to their left in (u,v).
  const std::vector<BoundaryLoop>& loops() const;
  //! Edge k of loop l at curve parameter t: 3D point and its (u,v) on this face.
  Vec3 edge_point(int loop, int k, double t) const;
  Vec2 edge_uv(int loop, int k, double t) const;

  double area() const;  //!< surface area [m^2]
  Box3 bounding_box() const;

  const Impl& impl() const { return *impl_; }

 private:
  std::shared_ptr<const Impl> impl_;
};

}  // namespace forcegrid
