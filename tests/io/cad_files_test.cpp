#include "forcegrid/io/cad_files.h"

#include <gtest/gtest.h>
#include <BRepBuilderAPI_MakeFace.hxx>
#include <BRepTools.hxx>
#include <BRep_Builder.hxx>
#include <STEPControl_Writer.hxx>
#include <TopoDS_Compound.hxx>
#include <gp_Pln.hxx>

#include <fstream>

#include "forcegrid/core/errors.h"
#include "forcegrid/geometry/builtin_surfaces.h"

namespace forcegrid {
namespace {

std::string temp(const std::string& name) { return ::testing::TempDir() + "/cad_" + name; }

TEST(CadFiles, RoundTripKeepsAreaAndSizeInMetres) {
  for (const char* name : {"sun-valley", "dome", "canopy-hole", "hypar"}) {
    Face original = builtin_surface(name);
    for (const char* ext : {".step", ".igs", ".brep"}) {
      std::string path = temp(std::string(name) + ext);
      export_surface(original, path);
      Face back = load_surface(path);
      EXPECT_NEAR(back.area(), original.area(), 1e-4 * original.area()) << path;
      EXPECT_NEAR(back.bounding_box().diagonal(), original.bounding_box().diagonal(),
                  1e-3 * original.bounding_box().diagonal())
          << path;
      EXPECT_EQ(back.loops().size(), original.loops().size()) << path;
    }
  }
}

TEST(CadFiles, PicksAFaceByNumberAndListsFaces) {
  // A STEP file with two planar faces of 2 x 1 m and 3 x 3 m.
  BRep_Builder builder;
  TopoDS_Compound compound;
  builder.MakeCompound(compound);
  builder.Add(compound, BRepBuilderAPI_MakeFace(gp_Pln(), 0, 2, 0, 1).Face());
  builder.Add(compound, BRepBuilderAPI_MakeFace(gp_Pln(gp_Pnt(0, 0, 5), gp_Dir(0, 0, 1)), 0, 3, 0, 3).Face());
  std::string path = temp("two_faces.brep");
  ASSERT_TRUE(BRepTools::Write(compound, path.c_str()));

  auto faces = list_faces(path);
  ASSERT_EQ(faces.size(), 2u);
  EXPECT_NEAR(faces[0].area_m2, 2.0, 1e-9);
  EXPECT_NEAR(faces[1].area_m2, 9.0, 1e-9);
  EXPECT_EQ(faces[1].surface, "plane");
  EXPECT_NEAR(load_surface(path + "#2").area(), 9.0, 1e-9);
  EXPECT_THROW(load_surface(path), InvalidInput);  // two faces: which one?
  EXPECT_THROW(load_surface(path + "#3"), InvalidInput);
  EXPECT_THROW(load_surface(path + "#0"), InvalidInput);
  EXPECT_THROW(load_surface(path + "#x"), InvalidInput);
}

TEST(CadFiles, BadFilesAreInvalidInput) {
  EXPECT_THROW(load_surface(temp("missing.step")), InvalidInput);
  std::string junk = temp("junk.step");
  std::ofstream(junk) << "this is not ISO-10303-21\n";
  EXPECT_THROW(load_surface(junk), InvalidInput);
  std::string txt = temp("surface.txt");
  std::ofstream(txt) << "x\n";
  EXPECT_THROW(load_surface(txt), InvalidInput);
  EXPECT_THROW(load_surface("builtin:nothing"), InvalidInput);
  std::string empty = temp("empty.igs");
  std::ofstream(empty) << "";
  EXPECT_THROW(load_surface(empty), InvalidInput);
}

}  // namespace
}  // namespace forcegrid
