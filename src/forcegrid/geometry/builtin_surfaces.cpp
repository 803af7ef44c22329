#include "forcegrid/geometry/builtin_surfaces.h"

#include <BRepAlgoAPI_Common.hxx>
#include <BRepAlgoAPI_Cut.hxx>
#include <BRepBuilderAPI_MakeEdge.hxx>
#include <BRepBuilderAPI_MakeFace.hxx>
#include <BRepBuilderAPI_MakeWire.hxx>
#include <BRepGProp.hxx>
#include <BRepOffsetAPI_ThruSections.hxx>
#include <BRepPrimAPI_MakeCylinder.hxx>
#include <GProp_GProps.hxx>
#include <GeomAPI_PointsToBSplineSurface.hxx>
#include <Geom_BSplineSurface.hxx>
#include <Geom_BezierSurface.hxx>
#include <Geom_CylindricalSurface.hxx>
#include <Geom_SphericalSurface.hxx>
#include <TColgp_Array2OfPnt.hxx>
#include <TopExp_Explorer.hxx>
#include <TopoDS.hxx>
#include <cmath>
#include <functional>

#include "forcegrid/core/errors.h"
#include "forcegrid/geometry/face_occt.h"

namespace forcegrid {
namespace {

constexpr double kTol = 1e-6;

// Sun Valley of the Expo 2010 Axis (the stress-trajectory paper, §5): a trumpet 41 m high whose horizontal
// sections are ellipses, 21 x 15 m at the bottom and 90 x 70 m at the top. Profile: the semi-axes
// grow as a(z) = a0 + (a1 - a0) s^3, b(z) likewise, s = z / 41: walls vertical at the foot, flaring
// to about 22 degrees from the horizontal at the rim. Lofted (B-spline) through 9 ellipses.
TopoDS_Face sun_valley() {
  const double H = 41.0, a0 = 10.5, b0 = 7.5, a1 = 45.0, b1 = 35.0;
  BRepOffsetAPI_ThruSections loft(false, false, kTol);
  loft.CheckCompatibility(false);
  constexpr int sections = 9;
  for (int k = 0; k < sections; ++k) {
    double s = double(k) / (sections - 1);
    double g = s * s * s;
    double a = a0 + (a1 - a0) * g, b = b0 + (b1 - b0) * g;
    gp_Elips e(gp_Ax2(gp_Pnt(0, 0, H * s), gp_Dir(0, 0, 1), gp_Dir(1, 0, 0)), a, b);
    loft.AddWire(BRepBuilderAPI_MakeWire(BRepBuilderAPI_MakeEdge(e)).Wire());
  }
  loft.Build();
  return largest_face(loft.Shape());
}

// Spherical cap with its pole at the top: R = 20 m, from latitude 30 degrees to the pole,
// base circle of radius 17.32 m on z = 0, rise 10 m. Degenerate edge at the pole, seam meridian.
TopoDS_Face dome() {
  const double R = 20.0, lat0 = M_PI / 6.0;
  Handle(Geom_SphericalSurface) s =
      new Geom_SphericalSurface(gp_Ax3(gp_Pnt(0, 0, -R * std::sin(lat0)), gp_Dir(0, 0, 1)), R);
  return BRepBuilderAPI_MakeFace(s, 0.0, 2.0 * M_PI, lat0, M_PI / 2.0, kTol).Face();
}

// Doubly curved canopy 40 x 30 m, a B-spline through a 9 x 7 net (rise 4 m, slight tilt), trimmed
// by a circular opening of radius 5 m centred off-axis at (6, 3): a trimmed B-spline face with a hole.
TopoDS_Face canopy_hole() {
  TColgp_Array2OfPnt net(1, 9, 1, 7);
  for (int i = 1; i <= 9; ++i)
    for (int j = 1; j <= 7; ++j) {
      double x = -20.0 + 40.0 * (i - 1) / 8.0, y = -15.0 + 30.0 * (j - 1) / 6.0;
      double z = 4.0 * (1 - (x / 20) * (x / 20)) * (1 - (y / 15) * (y / 15)) + 0.5 * x / 20.0;
      net.SetValue(i, j, gp_Pnt(x, y, z));
    }
  GeomAPI_PointsToBSplineSurface fit(net);
  TopoDS_Face face = BRepBuilderAPI_MakeFace(fit.Surface(), kTol).Face();
  TopoDS_Shape cylinder = BRepPrimAPI_MakeCylinder(gp_Ax2(gp_Pnt(6, 3, -10), gp_Dir(0, 0, 1)), 5.0, 30.0).Shape();
  BRepAlgoAPI_Cut cut(face, cylinder);
  if (!cut.IsDone()) throw MeshingError("built-in canopy-hole: boolean cut failed");
  return largest_face(cut.Shape());
}

// Hyperbolic paraboloid over a 30 x 30 m square, corners alternately 5 m up and down (a saddle).
TopoDS_Face hypar() {
  TColgp_Array2OfPnt poles(1, 2, 1, 2);
  poles.SetValue(1, 1, gp_Pnt(-15, -15, 5));
  poles.SetValue(2, 1, gp_Pnt(15, -15, -5));
  poles.SetValue(1, 2, gp_Pnt(-15, 15, -5));
  poles.SetValue(2, 2, gp_Pnt(15, 15, 5));
  Handle(Geom_BezierSurface) s = new Geom_BezierSurface(poles);
  return BRepBuilderAPI_MakeFace(s, kTol).Face();
}

// Saddle over a circular plan (as the Calgary Saddledome): the hyperbolic paraboloid
// z = 8 (x^2 - y^2) / 20^2 over a 40 x 40 m square, cut by a vertical cylinder of radius 18 m: a
// trimmed saddle whose edge is not an iso-line of its surface.
TopoDS_Face saddle() {
  TColgp_Array2OfPnt poles(1, 3, 1, 3);
  for (int i = 1; i <= 3; ++i)
    for (int j = 1; j <= 3; ++j) {
      const double x = -20.0 + 20.0 * (i - 1), y = -20.0 + 20.0 * (j - 1);
      // Quadratic Bezier control net of z = 8 (x^2 - y^2) / 400: the middle row/column at -z of the ends.
      const double zx = i == 2 ? -8.0 : 8.0, zy = j == 2 ? -8.0 : 8.0;
      poles.SetValue(i, j, gp_Pnt(x, y, zx - zy));
    }
  Handle(Geom_BezierSurface) s = new Geom_BezierSurface(poles);
  TopoDS_Face face = BRepBuilderAPI_MakeFace(s, kTol).Face();
  TopoDS_Shape cylinder = BRepPrimAPI_MakeCylinder(gp_Ax2(gp_Pnt(0, 0, -30), gp_Dir(0, 0, 1)), 18.0, 60.0).Shape();
  BRepAlgoAPI_Common common(face, cylinder);
  if (!common.IsDone()) throw MeshingError("built-in saddle: boolean common failed");
  return largest_face(common.Shape());
}

// Barrel vault: half a cylinder of radius 10 m, 30 m long, springing from z = 0 (developable:
// it flattens without distortion into a 31.42 x 30 m rectangle).
TopoDS_Face vault() {
  Handle(Geom_CylindricalSurface) s =
      new Geom_CylindricalSurface(gp_Ax3(gp_Pnt(0, 0, 0), gp_Dir(0, 1, 0), gp_Dir(-1, 0, 0)), 10.0);
  return BRepBuilderAPI_MakeFace(s, 0.0, M_PI, 0.0, 30.0, kTol).Face();
}

// Planar square 20 x 20 m in z = 0.
TopoDS_Face plate() { return BRepBuilderAPI_MakeFace(gp_Pln(gp_Pnt(0, 0, 0), gp_Dir(0, 0, 1)), 0, 20, 0, 20).Face(); }

struct Builtin {
  BuiltinInfo info;
  std::function<TopoDS_Face()> make;
};

const std::vector<Builtin>& registry() {
  static const std::vector<Builtin> all = {
      {{"sun-valley", "Expo 2010 Sun Valley trumpet, 41 m high, ellipses 21x15 m to 90x70 m (seam)"}, sun_valley},
      {{"dome", "spherical cap R 20 m from latitude 30 deg to the pole (pole, seam)"}, dome},
      {{"canopy-hole", "doubly curved B-spline canopy 40x30 m with a 10 m opening (hole)"}, canopy_hole},
      {{"hypar", "hyperbolic paraboloid 30x30 m, corners +-5 m (saddle)"}, hypar},
      {{"saddle", "hyperbolic paraboloid over a circle of radius 18 m, rise +-6.5 m (trimmed saddle)"}, saddle},
      {{"vault", "barrel vault: half cylinder R 10 m, 30 m long (developable)"}, vault},
      {{"plate", "planar square 20x20 m (planar)"}, plate},
  };
  return all;
}

}  // namespace

TopoDS_Face largest_face(const TopoDS_Shape& shape) {
  TopoDS_Face best;
  double best_area = -1.0;
  for (TopExp_Explorer ex(shape, TopAbs_FACE); ex.More(); ex.Next()) {
    GProp_GProps props;
    BRepGProp::SurfaceProperties(ex.Current(), props);
    if (props.Mass() > best_area) {
      best_area = props.Mass();
      best = TopoDS::Face(ex.Current());
    }
  }
  if (best.IsNull()) throw MeshingError("built-in surface: construction produced no face");
  return best;
}

std::vector<BuiltinInfo> builtin_surfaces() {
  std::vector<BuiltinInfo> out;
  for (const auto& b : registry()) out.push_back(b.info);
  return out;
}

Face builtin_surface(std::string_view name) {
  for (const auto& b : registry())
    if (b.info.name == name) return make_face(b.make(), "builtin:" + b.info.name);
  std::string known;
  for (const auto& b : registry()) known += (known.empty() ? "" : ", ") + b.info.name;
  throw InvalidInput("unknown built-in surface '" + std::string(name) + "' (known: " + known + ")");
}

}  // namespace forcegrid
