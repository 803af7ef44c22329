#pragma once
// OpenCASCADE side of Face. Include only from geometry/ and io/.
#include <BRepAdaptor_Curve.hxx>
#include <BRepAdaptor_Surface.hxx>
#include <Geom2d_Curve.hxx>
#include <TopoDS_Face.hxx>

#include "forcegrid/geometry/face.h"

namespace forcegrid {

struct Face::Impl {
  std::string name;
  TopoDS_Face face;
  BRepAdaptor_Surface surface;
  std::vector<BoundaryLoop> loops;
  //! Per loop, per edge: the 3D curve (unused when degenerate), the pcurve, the pole point.
  struct EdgeCurves {
    BRepAdaptor_Curve curve;
    Handle(Geom2d_Curve) pcurve;
    Vec3 pole = Vec3::Zero();
  };
  std::vector<std::vector<EdgeCurves>> curves;
  Vec2 uv_min = Vec2::Zero(), uv_max = Vec2::Zero();
  Vec2 periods = Vec2::Zero();
  double area = 0.0;
  Box3 box;
};

//! Wraps one OpenCASCADE face (healed: a missing seam is added). Throws GeometryError when the face
//! has no usable surface or boundary.
Face make_face(const TopoDS_Face& face, const std::string& name);

//! The face of largest area in a shape (the result of a loft, a revolution or a cut).
TopoDS_Face largest_face(const TopoDS_Shape& shape);

//! The OpenCASCADE face behind a Face, for export.
const TopoDS_Face& occt_face(const Face& face);

}  // namespace forcegrid
