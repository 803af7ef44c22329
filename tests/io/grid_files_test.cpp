#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <sstream>

#include "forcegrid/core/errors.h"
#include "forcegrid/geometry/builtin_surfaces.h"
#include "forcegrid/io/cad_files.h"
#include "forcegrid/io/grid_readers.h"
#include "forcegrid/io/grid_writers.h"
#include "forcegrid/meshing/quality.h"
#include "forcegrid/meshing/surface_mesher.h"

namespace forcegrid {
namespace {

std::string temp(const std::string& name) { return ::testing::TempDir() + "/grid_" + name; }

Grid hypar_grid() {
  MeshOptions o;
  o.size = {3.0, 2.25, 4.5, {}};
  Progress quiet;
  return mesh_surface(builtin_surface("hypar"), o, quiet).grid;
}

void expect_same_grid(const Grid& a, const Grid& b) {
  ASSERT_EQ(a.xyz.size(), b.xyz.size());
  ASSERT_EQ(a.triangles, b.triangles);
  ASSERT_EQ(a.rods, b.rods);
  for (size_t i = 0; i < a.xyz.size(); ++i) EXPECT_EQ(a.xyz[i], b.xyz[i]);  // %.17g round-trips
}

TEST(GridFiles, ObjAndMshRoundTrip) {
  Grid g = hypar_grid();
  write_obj(g, temp("a.obj"));
  write_msh(g, temp("a.msh"));
  expect_same_grid(g, read_grid(temp("a.obj")));
  expect_same_grid(g, read_grid(temp("a.msh")));
}

TEST(GridFiles, OtherWritersProduceOneRowPerItem) {
  Grid g = hypar_grid();
  write_nodes_csv(g, temp("nodes.csv"));
  write_members_csv(g, temp("members.csv"));
  write_vtu(g, temp("grid.vtu"));
  write_dxf(g, temp("grid.dxf"));
  auto lines = [](const std::string& p) {
    std::ifstream in(p);
    std::string s;
    int n = 0;
    while (std::getline(in, s)) ++n;
    return n;
  };
  EXPECT_EQ(lines(temp("nodes.csv")), g.node_count() + 1);
  EXPECT_EQ(lines(temp("members.csv")), static_cast<int>(g.rods.size()) + 1);
  std::ifstream vtu(temp("grid.vtu"));
  std::stringstream ss;
  ss << vtu.rdbuf();
  EXPECT_NE(ss.str().find("NumberOfCells=\"" + std::to_string(g.triangles.size() + g.rods.size()) + "\""),
            std::string::npos);
  std::ifstream dxf(temp("grid.dxf"));
  std::stringstream ds;
  ds << dxf.rdbuf();
  size_t count = 0, pos = 0;
  while ((pos = ds.str().find("\nLINE\n", pos)) != std::string::npos) ++count, ++pos;
  EXPECT_EQ(count, g.rods.size());
}

TEST(GridFiles, ReadsAGmshMeshWithTheAreaGmshMeshed) {
  // Gmsh (the independent mesher, from scripts/install-deps) meshes the 20 x 20 m plate; reading its
  // MSH 4.1 and 2.2 output must give a conforming grid of exactly the plate's area.
  std::string step = temp("plate.step");
  export_surface(builtin_surface("plate"), step);
  for (const char* format : {"msh41", "msh22"}) {
    std::string msh = temp(std::string("plate_") + format + ".msh");
    std::string cmd = "gmsh -2 " + step + " -format " + format + " -clmax 2 -setstring Geometry.OCCTargetUnit M -o " +
                      msh + " > /dev/null 2>&1";
    ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
    Grid g = read_grid(msh);
    EXPECT_NEAR(surface_area(g), 400.0, 1e-9) << format;
    // Euler: a disc has V - E + F = 1.
    EXPECT_EQ(g.node_count() - long(g.rods.size()) + long(g.triangles.size()), 1) << format;
  }
}

TEST(GridFiles, MalformedFilesNameTheLine) {
  auto expect_error = [](const std::string& name, const std::string& text, const std::string& where) {
    std::string path = temp(name);
    std::ofstream(path) << text;
    try {
      read_grid(path);
      ADD_FAILURE() << name << ": no error";
    } catch (const InvalidInput& e) {
      EXPECT_NE(std::string(e.what()).find(where), std::string::npos) << e.what();
    }
  };
  expect_error("bad1.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 7\n", "bad1.obj:4");
  expect_error("bad2.obj", "v 0 0\n", "bad2.obj:1");
  expect_error("bad3.obj", "v 0 0 nan\n", "bad3.obj:1");
  expect_error("bad4.obj", "# nothing\n", "not a grid");
  expect_error("bad5.msh", "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n999999999999\n", "bad5.msh:5");
  expect_error("bad6.msh",
               "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n1\n1 0 0 0\n$EndNodes\n"
               "$Elements\n1\n1 2 0 1 2 3\n",
               "unknown node");
  expect_error("bad7.msh", "$MeshFormat\n4.1 1 8\n", "binary");
  expect_error("grid.stl", "solid x\n", "unknown grid file type");
}

}  // namespace
}  // namespace forcegrid
