#include "forcegrid/io/project_file.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "forcegrid/core/errors.h"

namespace forcegrid {
namespace {

std::string write(const std::string& name, const std::string& text) {
  std::string path = (std::filesystem::path(::testing::TempDir()) / ("project_" + name + ".toml")).string();
  std::ofstream(path) << text;
  return path;
}

std::string error_of(const std::string& text) {
  // A file of its own per call: ctest runs the test cases of this file in parallel.
  static int calls = 0;
  const std::string name =
      std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) + "_" + std::to_string(++calls);
  try {
    read_project(write(name, text));
  } catch (const InvalidInput& e) {
    return e.what();
  }
  return "";
}

TEST(ProjectFile, ReadsTheDesignKeys) {
  Project p = read_project(write("ok", R"(
[surface]
source = "builtin:sun-valley"
[grid]
size = 2.0
min = 1.5
max = 3.0
[material]
E = 2.1e8
nu = 0.3
thickness = 0.1
[[support]]
where = "z < 0.01"
type = "fixed"
[[load]]
name = "W"
type = "wind"
value = 0.6
direction = [1.0, 0.0, 0.0]
[combination]
W = 1.5
)"));
  EXPECT_EQ(p.surface, "builtin:sun-valley");
  EXPECT_DOUBLE_EQ(p.grid.h_max, 3.0);
  ASSERT_EQ(p.supports.size(), 1u);
  ASSERT_TRUE(p.supports[0].select.where.has_value());
  EXPECT_TRUE((*p.supports[0].select.where)(Vec3(5, 5, 0.0)));
  EXPECT_FALSE((*p.supports[0].select.where)(Vec3(5, 5, 0.02)));
  ASSERT_EQ(p.loads.size(), 1u);
  EXPECT_EQ(p.loads[0].type, LoadType::wind);
  ASSERT_EQ(p.combinations.size(), 1u);
  EXPECT_EQ(p.combinations[0].name, "ULS");
  EXPECT_EQ(p.combinations[0].kind, LimitState::ultimate);
  EXPECT_DOUBLE_EQ(p.combinations[0].factors.at("W"), 1.5);
}

TEST(ProjectFile, ErrorsNameFileLineAndKey) {
  std::string e = error_of("[surface]\nsource = \"builtin:dome\"\n[grid]\nsize = 2.0\nsizes = 3\n");
  EXPECT_NE(e.find(":5:"), std::string::npos) << e;
  EXPECT_NE(e.find("unknown key 'sizes'"), std::string::npos) << e;
  e = error_of("[surface]\nsource = \"builtin:dome\"\n[grid]\nsize = \"big\"\n");
  EXPECT_NE(e.find(":4:"), std::string::npos) << e;
  EXPECT_NE(e.find("grid.size must be a number"), std::string::npos) << e;
  e = error_of("[surface]\nsource = \"builtin:dome\"\n[[support]]\nwhere = \"q < 1\"\n");
  EXPECT_NE(e.find(":4:"), std::string::npos) << e;
  EXPECT_NE(e.find("not x, y or z"), std::string::npos) << e;
  e = error_of("[grid]\nsize = 2\n");
  EXPECT_NE(e.find("missing [surface]"), std::string::npos) << e;
  e = error_of("[surface\nsource = 1\n");
  EXPECT_NE(e.find(":1:"), std::string::npos) << e;
  e = error_of("[surface]\nsource = \"builtin:dome\"\n[[load]]\ntype = \"earthquake\"\n");
  EXPECT_NE(e.find("load.type must be"), std::string::npos) << e;
  EXPECT_THROW(read_project("/nonexistent/project.toml"), InvalidInput);
}

TEST(ProjectFile, IndexListsTakeWholeNumbersInRange) {
  // Found by fuzzing (UBSan): `loops = [114, 1e20]` had toml++ convert 1e20 to an integer.
  for (const char* list : {"[114, 1e20]", "[1.5]", "[-1]", "[3000000000]", "[\"a\"]"}) {
    std::string e = error_of(std::string("[surface]\nsource = \"builtin:dome\"\n[[support]]\nloops = ") + list + "\n");
    EXPECT_NE(e.find(":4:"), std::string::npos) << list << ": " << e;
    EXPECT_NE(e.find("support.loops must be a list of whole numbers"), std::string::npos) << list << ": " << e;
  }
}

TEST(ProjectFile, ReadsManualSeedsIn3DAndInUV) {
  Project p = read_project(write("seeds",
                                 "[surface]\nsource = \"builtin:dome\"\n[trajectories]\n"
                                 "family = \"both\"\nseeds = [[1.0, 2.0, 3.0]]\nseeds_uv = [[0.5, 0.7], [1, 1]]\n"));
  EXPECT_EQ(p.trajectory_family, TrajectoryFamilies::both);
  ASSERT_EQ(p.trajectory_seeds.size(), 1u);
  EXPECT_EQ(p.trajectory_seeds[0], Vec3(1, 2, 3));
  ASSERT_EQ(p.trajectory_seeds_uv.size(), 2u);
  EXPECT_EQ(p.trajectory_seeds_uv[1], Vec2(1, 1));
  EXPECT_NE(error_of("[surface]\nsource = \"builtin:dome\"\n[trajectories]\nseeds_uv = [[1, 2, 3]]\n")
                .find("seeds_uv must be a list of [u, v] points"),
            std::string::npos);
  EXPECT_NE(error_of("[surface]\nsource = \"builtin:dome\"\n[trajectories]\nfamily = \"n3\"\n").find("family"),
            std::string::npos);
}

TEST(ProjectFile, RelativeSurfacePathsFollowTheProject) {
  std::ofstream(std::filesystem::path(::testing::TempDir()) / "roof.step") << "not read here\n";
  Project p = read_project(write("rel", "[surface]\nsource = \"roof.step#2\"\n"));
  EXPECT_EQ(p.surface, (std::filesystem::path(::testing::TempDir()) / "roof.step#2").string());
}

TEST(ProjectFile, AMissingSurfaceFileIsNamedWithItsLine) {
  std::string e = error_of("# a roof\n[surface]\nsource = \"no_such_roof.step#1\"\n");
  EXPECT_NE(e.find(":3:"), std::string::npos) << e;
  EXPECT_NE(e.find("surface.source: no such file"), std::string::npos) << e;
  EXPECT_NE(e.find("no_such_roof.step'"), std::string::npos) << e;
}

TEST(ProjectFile, ReadsTheGuidedFrontPriorities) {
  Project p = read_project(write("prio",
                                 "[surface]\nsource = \"builtin:dome\"\n[grid]\nsize = 2.0\n"
                                 "trajectory_priority = 1.0\nboundary_priority = 5.0\nlayer_factor = 4.0\n"));
  EXPECT_DOUBLE_EQ(p.trajectory_priority, 1.0);
  EXPECT_DOUBLE_EQ(p.boundary_priority, 5.0);
  EXPECT_DOUBLE_EQ(p.layer_factor, 4.0);
  std::string e = error_of("[surface]\nsource = \"builtin:dome\"\n[grid]\nlayer_factor = -1.0\n");
  EXPECT_NE(e.find(":4:"), std::string::npos) << e;
  EXPECT_NE(e.find("layer_factor must not be negative"), std::string::npos) << e;
}

}  // namespace
}  // namespace forcegrid
