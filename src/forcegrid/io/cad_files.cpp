#include "forcegrid/io/cad_files.h"

#include <BRepAdaptor_Surface.hxx>
#include <BRepTools.hxx>
#include <BRep_Builder.hxx>
#include <IFSelect_ReturnStatus.hxx>
#include <IGESControl_Controller.hxx>
#include <IGESControl_Reader.hxx>
#include <IGESControl_Writer.hxx>
#include <Interface_Static.hxx>
#include <Message.hxx>
#include <Message_Messenger.hxx>
#include <Message_PrinterOStream.hxx>
#include <STEPControl_Controller.hxx>
#include <STEPControl_Reader.hxx>
#include <STEPControl_Writer.hxx>
#include <Standard_Failure.hxx>
#include <TopExp.hxx>
#include <BRepBuilderAPI_Transform.hxx>
#include <TopTools_IndexedMapOfShape.hxx>
#include <TopoDS.hxx>
#include <algorithm>
#include <filesystem>
#include <fstream>

#include "forcegrid/core/errors.h"
#include "forcegrid/geometry/builtin_surfaces.h"
#include "forcegrid/geometry/face_occt.h"

namespace forcegrid {
namespace {

std::string lower_extension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return ext;
}

void quiet_occt() {
  static bool done = [] {
    Message::DefaultMessenger()->RemovePrinters(STANDARD_TYPE(Message_PrinterOStream));
    return true;
  }();
  (void)done;
}

TopoDS_Shape read_shape(const std::string& path) {
  quiet_occt();
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) throw InvalidInput("cannot read '" + path + "': no such file");
  if (std::filesystem::is_directory(path, ec)) throw InvalidInput("cannot read '" + path + "': it is a directory");
  if (!std::ifstream(path).good()) throw InvalidInput("cannot read '" + path + "': permission denied");
  const std::string ext = lower_extension(path);
  TopoDS_Shape shape;
  try {
    if (ext == ".step" || ext == ".stp") {
      STEPControl_Controller::Init();
      Interface_Static::SetCVal("xstep.cascade.unit", "M");
      STEPControl_Reader reader;
      if (reader.ReadFile(path.c_str()) != IFSelect_RetDone)
        throw GeometryError("'" + path + "' is not a readable STEP file");
      reader.TransferRoots();
      shape = reader.OneShape();
    } else if (ext == ".igs" || ext == ".iges") {
      IGESControl_Controller::Init();
      Interface_Static::SetCVal("xstep.cascade.unit", "M");
      IGESControl_Reader reader;
      if (reader.ReadFile(path.c_str()) != IFSelect_RetDone)
        throw GeometryError("'" + path + "' is not a readable IGES file");
      reader.TransferRoots();
      shape = reader.OneShape();
    } else if (ext == ".brep" || ext == ".brp") {
      BRep_Builder builder;
      if (!BRepTools::Read(shape, path.c_str(), builder))
        throw GeometryError("'" + path + "' is not a readable BREP file");
    } else {
      throw InvalidInput("'" + path + "': unknown surface file type '" + ext +
                         "' (use .step, .stp, .igs, .iges or .brep)");
    }
  } catch (const Standard_Failure& e) {
    throw GeometryError("'" + path + "': OpenCASCADE failed to read it: " + e.GetMessageString());
  }
  if (shape.IsNull()) throw GeometryError("'" + path + "' holds no shape");
  return shape;
}

std::vector<TopoDS_Face> faces_of(const TopoDS_Shape& shape) {
  TopTools_IndexedMapOfShape map;
  TopExp::MapShapes(shape, TopAbs_FACE, map);
  std::vector<TopoDS_Face> out;
  for (int i = 1; i <= map.Extent(); ++i) out.push_back(TopoDS::Face(map(i)));
  return out;
}

std::string surface_type(const Face& face) {
  switch (BRepAdaptor_Surface(occt_face(face)).GetType()) {
    case GeomAbs_Plane: return "plane";
    case GeomAbs_Cylinder: return "cylinder";
    case GeomAbs_Cone: return "cone";
    case GeomAbs_Sphere: return "sphere";
    case GeomAbs_Torus: return "torus";
    case GeomAbs_BezierSurface: return "bezier";
    case GeomAbs_BSplineSurface: return "bspline";
    case GeomAbs_SurfaceOfRevolution: return "revolution";
    case GeomAbs_SurfaceOfExtrusion: return "extrusion";
    case GeomAbs_OffsetSurface: return "offset";
    default: return "other";
  }
}

}  // namespace

std::vector<FaceInfo> list_faces(const std::string& path) {
  std::vector<TopoDS_Face> faces = faces_of(read_shape(path));
  std::vector<FaceInfo> out;
  for (size_t i = 0; i < faces.size(); ++i) {
    Face f = make_face(faces[i], path + "#" + std::to_string(i + 1));
    FaceInfo info;
    info.index = static_cast<int>(i + 1);
    info.surface = surface_type(f);
    info.area_m2 = f.area();
    info.box = f.bounding_box();
    info.loops = static_cast<int>(f.loops().size());
    info.holes = info.loops - 1;
    for (int l = 0; l < static_cast<int>(f.loops().size()); ++l)
      for (int k = 0; k < static_cast<int>(f.loops()[l].edges.size()); ++k) {
        const auto& e = f.loops()[l].edges[k];
        ++info.edges;
        info.has_seam |= e.seam;
        info.has_pole |= e.degenerate;
        bool listed = false;
        for (const auto& x : info.edge_list) listed |= x.index == e.edge_index;
        if (!listed)
          info.edge_list.push_back({e.edge_index, l, e.length, f.edge_point(l, k, e.t_start),
                                    f.edge_point(l, k, e.t_end), e.seam, e.degenerate});
      }
    std::sort(info.edge_list.begin(), info.edge_list.end(),
              [](const EdgeInfo& a, const EdgeInfo& b) { return a.index < b.index; });
    out.push_back(info);
  }
  return out;
}

Face load_surface(const std::string& spec) {
  const std::string prefix = "builtin:";
  if (spec.rfind(prefix, 0) == 0) return builtin_surface(spec.substr(prefix.size()));
  std::string path = spec;
  int index = 0;
  if (auto hash = spec.rfind('#'); hash != std::string::npos) {
    path = spec.substr(0, hash);
    const std::string number = spec.substr(hash + 1);
    size_t used = 0;
    try {
      index = std::stoi(number, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used != number.size() || number.empty() || index < 1)
      throw InvalidInput("'" + spec + "': face number after '#' must be a whole number from 1");
  }
  std::vector<TopoDS_Face> faces = faces_of(read_shape(path));
  if (faces.empty()) throw GeometryError("'" + path + "' holds no surface (no face)");
  if (index == 0) {
    if (faces.size() > 1)
      throw InvalidInput("'" + path + "' has " + std::to_string(faces.size()) +
                         " faces: pick one as '" + path + "#N' (see 'forcegrid surfaces " + path + "')");
    index = 1;
  }
  if (index > static_cast<int>(faces.size()))
    throw InvalidInput("'" + spec + "': face " + std::to_string(index) + " is out of range (the file has " +
                       std::to_string(faces.size()) + ")");
  return make_face(faces[index - 1], path + "#" + std::to_string(index));
}

void export_surface(const Face& face, const std::string& path) {
  quiet_occt();
  const std::string ext = lower_extension(path);
  const TopoDS_Face& f = occt_face(face);
  bool ok = false;
  try {
    if (ext == ".step" || ext == ".stp") {
      STEPControl_Controller::Init();
      Interface_Static::SetCVal("xstep.cascade.unit", "M");
      Interface_Static::SetCVal("write.step.unit", "M");
      STEPControl_Writer writer;
      ok = writer.Transfer(f, STEPControl_AsIs) == IFSelect_RetDone &&
           writer.Write(path.c_str()) == IFSelect_RetDone;
    } else if (ext == ".igs" || ext == ".iges") {
      IGESControl_Controller::Init();
      Interface_Static::SetCVal("xstep.cascade.unit", "M");
      // OCCT 7.6's IGES writer takes shapes as millimetres whatever xstep.cascade.unit says:
      // hand it the face scaled to millimetres so that the file holds metres.
      gp_Trsf to_mm;
      to_mm.SetScale(gp_Pnt(0, 0, 0), 1000.0);
      TopoDS_Shape scaled = BRepBuilderAPI_Transform(f, to_mm, true).Shape();
      IGESControl_Writer writer("M", 0);
      writer.AddShape(scaled);
      writer.ComputeModel();
      ok = writer.Write(path.c_str());
    } else if (ext == ".brep" || ext == ".brp") {
      ok = BRepTools::Write(f, path.c_str());
    } else {
      throw InvalidInput("'" + path + "': unknown surface file type '" + ext +
                         "' (use .step, .stp, .igs, .iges or .brep)");
    }
  } catch (const Standard_Failure& e) {
    throw MeshingError("writing '" + path + "' failed: " + e.GetMessageString());
  }
  if (!ok) throw InvalidInput("cannot write '" + path + "'");
}

}  // namespace forcegrid
