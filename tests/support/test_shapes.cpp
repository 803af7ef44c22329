#include "support/test_shapes.h"

#include <BRepAlgoAPI_Cut.hxx>
#include <BRepBuilderAPI_MakeFace.hxx>
#include <BRepBuilderAPI_MakePolygon.hxx>
#include <BRepPrimAPI_MakeCylinder.hxx>
#include <BRepTools.hxx>
#include <Geom_CylindricalSurface.hxx>
#include <Geom_ToroidalSurface.hxx>
#include <TopExp_Explorer.hxx>
#include <TopoDS.hxx>
#include <gp_Ax3.hxx>
#include <gp_Pln.hxx>

#include <cmath>
#include <stdexcept>

#include "forcegrid/geometry/face_occt.h"

namespace forcegrid::testing {
namespace {

void write(const TopoDS_Shape& shape, const std::string& path) {
  if (!BRepTools::Write(shape, path.c_str())) throw std::runtime_error("cannot write " + path);
}

TopoDS_Face polygon_face(const std::vector<gp_Pnt>& corners) {
  BRepBuilderAPI_MakePolygon polygon;
  for (const gp_Pnt& p : corners) polygon.Add(p);
  polygon.Close();
  return BRepBuilderAPI_MakeFace(polygon.Wire(), true).Face();
}

}  // namespace

void write_cylinder_with_seam_holes(const std::string& path, double R, double L, double r) {
  Handle(Geom_CylindricalSurface) surface = new Geom_CylindricalSurface(gp_Ax3(gp::Origin(), gp::DZ()), R);
  TopoDS_Shape shape = BRepBuilderAPI_MakeFace(surface, 0, 2 * M_PI, 0, L, 1e-7).Face();
  for (double z : {L / 3, 2 * L / 3}) {
    // A drill along x through the seam line (x = R, y = 0).
    TopoDS_Shape drill = BRepPrimAPI_MakeCylinder(gp_Ax2(gp_Pnt(0, 0, z), gp::DX()), r, 2 * R).Shape();
    shape = BRepAlgoAPI_Cut(shape, drill).Shape();
  }
  write(largest_face(shape), path);
}

void write_tilted_plate(const std::string& path, double a) {
  gp_Ax3 frame(gp::Origin(), gp_Dir(1, 2, 3));
  write(BRepBuilderAPI_MakeFace(gp_Pln(frame), 0, a, 0, a).Face(), path);
}

void write_plate_with_chamfer(const std::string& path, double a, double c) {
  const double d = c / std::sqrt(2.0);
  write(polygon_face({gp_Pnt(0, 0, 0), gp_Pnt(a, 0, 0), gp_Pnt(a, a - d, 0), gp_Pnt(a - d, a, 0), gp_Pnt(0, a, 0)}), path);
}

void write_torus(const std::string& path, double R, double r) {
  Handle(Geom_ToroidalSurface) surface = new Geom_ToroidalSurface(gp_Ax3(gp::Origin(), gp::DZ()), R, r);
  write(BRepBuilderAPI_MakeFace(surface, 1e-7).Face(), path);
}

void write_small_square(const std::string& path, double s, double z) {
  write(polygon_face({gp_Pnt(0, 0, z), gp_Pnt(s, 0, z), gp_Pnt(s, s, z), gp_Pnt(0, s, z)}), path);
}

}  // namespace forcegrid::testing
