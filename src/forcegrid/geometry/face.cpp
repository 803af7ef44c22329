#include "forcegrid/geometry/face.h"

#include <BRepAlgoAPI_Cut.hxx>
#include <BRepBndLib.hxx>
#include <BRepBuilderAPI_MakeFace.hxx>
#include <BRepGProp.hxx>
#include <BRepTools.hxx>
#include <BRepTools_WireExplorer.hxx>
#include <BRep_Builder.hxx>
#include <BRep_Tool.hxx>
#include <Bnd_Box.hxx>
#include <GCPnts_AbscissaPoint.hxx>
#include <GProp_GProps.hxx>
#include <Geom_Surface.hxx>
#include <ShapeFix_Face.hxx>
#include <Standard_Failure.hxx>
#include <TopExp.hxx>
#include <TopExp_Explorer.hxx>
#include <TopTools_IndexedMapOfShape.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Compound.hxx>
#include <TopoDS_Vertex.hxx>
#include <TopoDS_Wire.hxx>
#include <algorithm>
#include <cmath>

#include "forcegrid/core/errors.h"
#include "forcegrid/geometry/face_occt.h"

namespace forcegrid {
namespace {

Vec3 to_vec(const gp_Pnt& p) { return {p.X(), p.Y(), p.Z()}; }
Vec3 to_vec(const gp_Vec& v) { return {v.X(), v.Y(), v.Z()}; }

//! Signed area of a loop in (u,v), from samples of its pcurves.
double signed_uv_area(const Face::Impl& impl, size_t loop) {
  std::vector<Vec2> pts;
  const auto& edges = impl.loops[loop].edges;
  for (size_t k = 0; k < edges.size(); ++k) {
    const auto& e = edges[k];
    constexpr int samples = 32;
    for (int i = 0; i < samples; ++i) {
      double t = e.t_start + (e.t_end - e.t_start) * i / samples;
      gp_Pnt2d p = impl.curves[loop][k].pcurve->Value(t);
      pts.emplace_back(p.X(), p.Y());
    }
  }
  double a = 0.0;
  for (size_t i = 0; i < pts.size(); ++i) {
    const Vec2& p = pts[i];
    const Vec2& q = pts[(i + 1) % pts.size()];
    a += p.x() * q.y() - q.x() * p.y();
  }
  return 0.5 * a;
}

void reverse_loop(Face::Impl& impl, size_t loop) {
  auto& edges = impl.loops[loop].edges;
  auto& curves = impl.curves[loop];
  std::reverse(edges.begin(), edges.end());
  std::reverse(curves.begin(), curves.end());
  for (auto& e : edges) std::swap(e.t_start, e.t_end);
}

//! Some files (IGES, say) carry a seam as two distinct edges on the same 3D curve: mark any two
//! edges of a loop whose 3D points coincide as seams, like OCCT's closed edges.
void mark_geometric_seams(Face::Impl& impl) {
  const double tol = 1e-7 * (1.0 + impl.box.diagonal());
  for (size_t l = 0; l < impl.loops.size(); ++l) {
    auto& edges = impl.loops[l].edges;
    auto samples = [&](size_t k) {
      std::vector<Vec3> pts;
      for (int i = 0; i <= 4; ++i) {
        double t = edges[k].t_start + (edges[k].t_end - edges[k].t_start) * i / 4.0;
        pts.push_back(to_vec(impl.curves[l][k].curve.Value(t)));
      }
      return pts;
    };
    for (size_t a = 0; a < edges.size(); ++a)
      for (size_t b = a + 1; b < edges.size(); ++b) {
        if (edges[a].degenerate || edges[b].degenerate || (edges[a].seam && edges[b].seam)) continue;
        if (std::abs(edges[a].length - edges[b].length) > 1e-6 * (1 + edges[a].length)) continue;
        auto pa = samples(a), pb = samples(b);
        bool same = true, reversed = true;
        for (size_t i = 0; i < pa.size(); ++i) {
          same &= (pa[i] - pb[i]).norm() < tol;
          reversed &= (pa[i] - pb[pb.size() - 1 - i]).norm() < tol;
        }
        if (same || reversed) edges[a].seam = edges[b].seam = true;
      }
  }
}

//! A hole of a closed face whose loop crosses the seam (some CAD systems write it so: its pcurve runs
//! past the end of the period) cannot be meshed in one parameter range. Such holes are cut out of
//! the face again by a boolean on the same surface, which splits their loops at the seam as
//! OpenCASCADE's own cuts do; the face is returned unchanged when no hole crosses its seam.
TopoDS_Face split_holes_at_seam(const TopoDS_Face& f) {
  Handle(Geom_Surface) geom = BRep_Tool::Surface(f);
  if (geom.IsNull() || !(geom->IsUPeriodic() || geom->IsVPeriodic())) return f;
  const TopoDS_Wire outer = BRepTools::OuterWire(f);
  if (outer.IsNull()) return f;
  double ou0, ou1, ov0, ov1;
  BRepTools::UVBounds(f, outer, ou0, ou1, ov0, ov1);
  const double tol = 1e-9 * (1 + std::abs(ou1 - ou0) + std::abs(ov1 - ov0));
  BRepBuilderAPI_MakeFace base(geom, outer, true);
  BRep_Builder builder;
  TopoDS_Compound holes;
  builder.MakeCompound(holes);
  bool crossing = false;
  for (TopExp_Explorer ex(f, TopAbs_WIRE); ex.More(); ex.Next()) {
    const TopoDS_Wire w = TopoDS::Wire(ex.Current());
    if (w.IsSame(outer)) continue;
    double u0, u1, v0, v1;
    BRepTools::UVBounds(f, w, u0, u1, v0, v1);
    const bool outside = (geom->IsUPeriodic() && (u0 < ou0 - tol || u1 > ou1 + tol)) ||
                         (geom->IsVPeriodic() && (v0 < ov0 - tol || v1 > ov1 + tol));
    if (!outside) {
      base.Add(w);
      continue;
    }
    crossing = true;
    BRepBuilderAPI_MakeFace hole(geom, TopoDS::Wire(w.Reversed()), true);
    if (!hole.IsDone()) return f;
    builder.Add(holes, hole.Face());
  }
  if (!crossing || !base.IsDone()) return f;
  BRepAlgoAPI_Cut cut(base.Face(), holes);
  if (!cut.IsDone() || cut.HasErrors()) return f;
  TopoDS_Face out;
  int faces = 0;
  for (TopExp_Explorer ex(cut.Shape(), TopAbs_FACE); ex.More(); ex.Next(), ++faces) out = TopoDS::Face(ex.Current());
  if (faces != 1) return f;
  ShapeFix_Face fix(out);
  fix.Perform();
  return fix.Face();
}

//! The face's parameter range and, where it is closed in u or v and spans the whole period, the
//! period.
void read_parameter_range(Face::Impl& impl) {
  const TopoDS_Face& f = impl.face;
  double u0, u1, v0, v1;
  BRepTools::UVBounds(f, u0, u1, v0, v1);
  impl.uv_min = {u0, v0};
  impl.uv_max = {u1, v1};
  Handle(Geom_Surface) geom = BRep_Tool::Surface(f);
  double su0, su1, sv0, sv1;
  geom->Bounds(su0, su1, sv0, sv1);
  // Closed in a direction (periodic, or a closed B-spline) and the face spans the whole period.
  if ((geom->IsUPeriodic() || geom->IsUClosed()) && std::isfinite(su1 - su0) && u1 - u0 > (1 - 1e-9) * (su1 - su0))
    impl.periods.x() = geom->IsUPeriodic() ? geom->UPeriod() : su1 - su0;
  if ((geom->IsVPeriodic() || geom->IsVClosed()) && std::isfinite(sv1 - sv0) && v1 - v0 > (1 - 1e-9) * (sv1 - sv0))
    impl.periods.y() = geom->IsVPeriodic() ? geom->VPeriod() : sv1 - sv0;
}

//! The face's boundary loops (outer first), each edge with its pcurve and 3D curve.
void read_loops(Face::Impl& impl, const std::string& name) {
  const TopoDS_Face& f = impl.face;
  TopTools_IndexedMapOfShape edge_map;
  TopExp::MapShapes(f, TopAbs_EDGE, edge_map);

  TopoDS_Wire outer = BRepTools::OuterWire(f);
  std::vector<TopoDS_Wire> wires;
  if (!outer.IsNull()) wires.push_back(outer);
  for (TopExp_Explorer ex(f, TopAbs_WIRE); ex.More(); ex.Next()) {
    TopoDS_Wire w = TopoDS::Wire(ex.Current());
    if (!w.IsSame(outer)) wires.push_back(w);
  }
  if (wires.empty()) throw GeometryError("face '" + name + "' has no boundary");

  for (size_t wi = 0; wi < wires.size(); ++wi) {
    BoundaryLoop loop;
    loop.outer = (wi == 0);
    std::vector<Face::Impl::EdgeCurves> curves;
    for (BRepTools_WireExplorer we(wires[wi], f); we.More(); we.Next()) {
      const TopoDS_Edge& edge = we.Current();
      Face::Impl::EdgeCurves c;
      double first = 0, last = 0;
      c.pcurve = BRep_Tool::CurveOnSurface(edge, f, first, last);
      if (c.pcurve.IsNull()) throw GeometryError("face '" + name + "': an edge has no curve in (u,v)");
      BoundaryEdge e;
      e.edge_index = edge_map.FindIndex(edge) - 1;
      e.degenerate = BRep_Tool::Degenerated(edge);
      e.seam = BRep_Tool::IsClosed(edge, f);
      bool reversed = edge.Orientation() == TopAbs_REVERSED;
      e.t_start = reversed ? last : first;
      e.t_end = reversed ? first : last;
      if (e.degenerate) {
        c.pole = to_vec(BRep_Tool::Pnt(TopExp::FirstVertex(edge)));
        e.length = 0.0;
      } else {
        c.curve.Initialize(edge);
        e.length = GCPnts_AbscissaPoint::Length(c.curve, std::min(first, last), std::max(first, last));
      }
      loop.edges.push_back(e);
      curves.push_back(c);
    }
    if (loop.edges.empty()) continue;
    impl.loops.push_back(loop);
    impl.curves.push_back(curves);
  }
  if (impl.loops.empty()) throw GeometryError("face '" + name + "' has no boundary edges");
}

}  // namespace

Face make_face(const TopoDS_Face& input, const std::string& name) {
  auto impl = std::make_shared<Face::Impl>();
  impl->name = name;
  try {
    ShapeFix_Face fix(input);
    fix.Perform();
    impl->face = split_holes_at_seam(fix.Face());
    const TopoDS_Face& f = impl->face;
    if (BRep_Tool::Surface(f).IsNull()) throw GeometryError("face '" + name + "' has no surface");
    impl->surface.Initialize(f, true);

    read_parameter_range(*impl);
    read_loops(*impl, name);

    // Orient: the face to the left of every loop in (u,v).
    for (size_t l = 0; l < impl->loops.size(); ++l) {
      double a = signed_uv_area(*impl, l);
      if ((l == 0 && a < 0) || (l > 0 && a > 0)) reverse_loop(*impl, l);
    }

    GProp_GProps props;
    BRepGProp::SurfaceProperties(f, props);
    impl->area = props.Mass();
    Bnd_Box box;
    BRepBndLib::AddOptimal(f, box, false, false);
    double x0, y0, z0, x1, y1, z1;
    box.Get(x0, y0, z0, x1, y1, z1);
    impl->box.min = {x0, y0, z0};
    impl->box.max = {x1, y1, z1};
    mark_geometric_seams(*impl);
  } catch (const Standard_Failure& e) {
    throw GeometryError("face '" + name + "': OpenCASCADE failed: " + e.GetMessageString());
  }
  if (!(impl->area > 0.0) || !std::isfinite(impl->area)) throw GeometryError("face '" + name + "' has no area");
  return Face(impl);
}

const TopoDS_Face& occt_face(const Face& face) { return face.impl().face; }

Face::Face(std::shared_ptr<const Impl> impl) : impl_(std::move(impl)) {}

const std::string& Face::name() const { return impl_->name; }

Vec3 Face::point(const Vec2& uv) const { return to_vec(impl_->surface.Value(uv.x(), uv.y())); }

void Face::derivatives(const Vec2& uv, Vec3& p, Vec3& ru, Vec3& rv) const {
  gp_Pnt P;
  gp_Vec U, V;
  impl_->surface.D1(uv.x(), uv.y(), P, U, V);
  p = to_vec(P);
  ru = to_vec(U);
  rv = to_vec(V);
}

Vec3 Face::normal(const Vec2& uv) const {
  Vec3 p, n;
  point_and_normal(uv, p, n);
  return n;
}

Vec3 unit_normal(const Vec3& ru, const Vec3& rv) {
  Vec3 n = ru.cross(rv);
  double len = n.norm();
  // Singular (a pole, a collapsed edge): r_u or r_v vanishes to rounding.
  return len > 1e-9 * (ru.squaredNorm() + rv.squaredNorm()) ? Vec3(n / len) : Vec3::Zero();
}

void Face::point_and_normal(const Vec2& uv, Vec3& p, Vec3& n) const {
  Vec3 ru, rv;
  derivatives(uv, p, ru, rv);
  n = unit_normal(ru, rv);
}

Vec2 Face::project(const Vec3& x, const Vec2& guess) const {
  Vec2 uv = guess;
  const Vec2 lo = impl_->uv_min, hi = impl_->uv_max;  // for the convergence scale
  for (int it = 0; it < 8; ++it) {
    Vec3 p, ru, rv;
    derivatives(uv, p, ru, rv);
    Vec3 d = x - p;
    Mat2 M;
    M << ru.dot(ru), ru.dot(rv), ru.dot(rv), rv.dot(rv);
    Vec2 g(ru.dot(d), rv.dot(d));
    double det = M.determinant();
    if (!(std::abs(det) > 1e-300)) break;
    Vec2 step = M.inverse() * g;
    uv = wrap(uv + step);
    if (step.norm() < 1e-10 * (hi - lo).norm()) break;
  }
  return uv;
}

Vec2 Face::periods() const { return impl_->periods; }

Vec2 Face::wrap(const Vec2& uv) const {
  Vec2 out = uv;
  for (int k = 0; k < 2; ++k) {
    const double lo = impl_->uv_min[k], hi = impl_->uv_max[k], period = impl_->periods[k];
    if (period > 0) {
      out[k] = lo + std::fmod(out[k] - lo, period);
      if (out[k] < lo) out[k] += period;
    } else {
      out[k] = std::clamp(out[k], lo, hi);
    }
  }
  return out;
}

Vec2 Face::uv_min() const { return impl_->uv_min; }
Vec2 Face::uv_max() const { return impl_->uv_max; }
const std::vector<BoundaryLoop>& Face::loops() const { return impl_->loops; }

Vec3 Face::edge_point(int loop, int k, double t) const {
  const auto& c = impl_->curves[loop][k];
  if (impl_->loops[loop].edges[k].degenerate) return c.pole;
  return to_vec(c.curve.Value(t));
}

Vec2 Face::edge_uv(int loop, int k, double t) const {
  gp_Pnt2d p = impl_->curves[loop][k].pcurve->Value(t);
  return {p.X(), p.Y()};
}

double Face::area() const { return impl_->area; }
Box3 Face::bounding_box() const { return impl_->box; }

}  // namespace forcegrid
