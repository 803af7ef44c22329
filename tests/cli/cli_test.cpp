// End-to-end: runs the real forcegrid binary on real files and checks exit codes, messages and outputs.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "cli/run_cli.h"

namespace {

using namespace forcegrid::testing;

TEST(Cli, MeshWritesEveryOutputAndTheReport) {
  fs::path out = fresh("mesh");
  Result r = run("mesh builtin:hypar --size 2 --min 1.5 --max 3 --out " + out.string());
  ASSERT_EQ(r.code, 0) << r.err;
  for (const char* f : {"grid.obj", "grid.vtu", "nodes.csv", "members.csv", "grid.dxf", "grid.msh", "report.json"})
    EXPECT_TRUE(fs::exists(out / f)) << f;
  auto j = nlohmann::json::parse(slurp(out / "report.json"));
  for (const char* k : {"nodes", "rods", "triangles", "rod_length_m", "rods_in_range", "et_mean", "et_max",
                        "min_angle_deg", "irregular_valence_share", "area_m2", "face_area_m2"})
    EXPECT_TRUE(j["grid"].contains(k)) << k;
  for (const char* k : {"mean", "cv", "min", "max"}) EXPECT_TRUE(j["grid"]["rod_length_m"].contains(k)) << k;
  EXPECT_TRUE(j.contains("surface"));
  EXPECT_TRUE(j["timings"].contains("total_s"));
  EXPECT_NEAR(j["grid"]["area_m2"].get<double>(), j["grid"]["face_area_m2"].get<double>(),
              0.005 * j["grid"]["face_area_m2"].get<double>());
}

TEST(Cli, QualityJudgesAGridFileLikeTheMeshReport) {
  fs::path out = fresh("quality");
  ASSERT_EQ(run("mesh builtin:dome --out " + out.string()).code, 0);
  auto report = nlohmann::json::parse(slurp(out / "report.json"))["grid"];
  for (const char* file : {"grid.obj", "grid.msh"}) {
    Result q = run("quality " + (out / file).string() + " --size 2 --min 1.5 --max 3");
    ASSERT_EQ(q.code, 0) << q.err;
    auto j = nlohmann::json::parse(q.out)["grid"];
    EXPECT_EQ(j["nodes"], report["nodes"]) << file;
    EXPECT_EQ(j["rods"], report["rods"]) << file;
    EXPECT_NEAR(j["et_mean"].get<double>(), report["et_mean"].get<double>(), 1e-9) << file;
    EXPECT_NEAR(j["rod_length_m"]["cv"].get<double>(), report["rod_length_m"]["cv"].get<double>(), 1e-9);
  }
}

TEST(Cli, SameInputGivesByteIdenticalGrids) {
  fs::path a = fresh("det_a"), b = fresh("det_b");
  ASSERT_EQ(run("mesh builtin:canopy-hole --out " + a.string()).code, 0);
  ASSERT_EQ(run("mesh builtin:canopy-hole --out " + b.string()).code, 0);
  for (const char* f : {"grid.obj", "grid.vtu", "nodes.csv", "members.csv", "grid.dxf", "grid.msh"})
    EXPECT_EQ(slurp(a / f), slurp(b / f)) << f;
}

TEST(Cli, ExportListAndMeshAStepFile) {
  fs::path dir = fresh("step");
  fs::create_directories(dir);
  fs::path step = dir / "dome.step";
  ASSERT_EQ(run("export-surface builtin:dome " + step.string()).code, 0);
  Result list = run("surfaces " + step.string());
  ASSERT_EQ(list.code, 0) << list.err;
  EXPECT_NE(list.out.find("#1"), std::string::npos);
  EXPECT_NE(list.out.find("pole"), std::string::npos);
  EXPECT_NE(list.out.find("edge 0"), std::string::npos) << "edges are listed for selection by index";
  EXPECT_EQ(run("mesh " + step.string() + "#1 --out " + (dir / "out").string()).code, 0);
}

struct BadCase {
  std::string args, expected;  // expected: a phrase of the one-line message
};

TEST(Cli, BadInputExitsTwoWithOneLineAndLeavesNothing) {
  fs::path dir = fresh("bad");
  fs::create_directories(dir);
  std::ofstream(dir / "junk.step") << "not a step file\n";
  fs::path single = dir / "one.brep";
  ASSERT_EQ(run("export-surface builtin:plate " + single.string()).code, 0);
  const std::string out_flag = " --out " + (dir / "out").string();
  const std::vector<BadCase> cases = {
      {"mesh " + (dir / "missing.step").string() + out_flag, "no such file"},
      {"mesh " + (dir / "junk.step").string() + out_flag, "not a readable STEP file"},
      {"mesh " + single.string() + "#3" + out_flag, "out of range"},
      {"mesh builtin:nowhere" + out_flag, "unknown built-in surface"},
      {"mesh builtin:plate --size -2" + out_flag, "must be positive"},
      {"mesh builtin:plate --size 0" + out_flag, "must be positive"},
      {"mesh builtin:plate --size nan" + out_flag, "not a finite number"},
      {"mesh builtin:plate --size 500" + out_flag, "larger than the surface"},
      {"mesh builtin:plate --size 2 --min 2.5" + out_flag, "larger than the target"},
      {"mesh builtin:plate --size 1e-9" + out_flag, "1e-6"},
      {"mesh builtin:plate --size abc" + out_flag, "--size"},
      {"mesh" + out_flag, "SURFACE"},
      {"quality " + (dir / "nothing.obj").string(), "no such file"},
      {"quality " + (dir / "nothing.obj").string() + " --size 0", "must be positive"},
      {"quality " + (dir / "nothing.obj").string() + " --size -5", "must be positive"},
      {"quality " + (dir / "nothing.obj").string() + " --size nan", "not a finite number"},
      {"quality " + (dir / "nothing.obj").string() + " --size 2 --min 3", "larger than the target"},
      {"frobnicate", "frobnicate"},
  };
  for (const auto& c : cases) {
    fs::path out = dir / "out";
    Result r = run(c.args);
    EXPECT_EQ(r.code, 2) << c.args << "\n" << r.err;
    EXPECT_EQ(lines(r.err), 1) << c.args << "\n" << r.err;
    EXPECT_NE(r.err.find(c.expected), std::string::npos) << c.args << "\n" << r.err;
    EXPECT_FALSE(fs::exists(out)) << c.args << ": output folder left behind";
  }
}

TEST(Cli, FilesThatCrashedReadersAreOneClearLine) {
  // Found by fuzzing: damaged STEP and IGES files on which OpenCASCADE 7.6's readers segfault
  // (StepGeom_CartesianPoint::NbCoordinates, StepToTopoDS_TranslateVertex::Init,
  // IGESGeom_BSplineSurface::Init); the readers run in a child process. And a project file whose
  // index list held 1e20 (undefined behaviour in the TOML library's conversion).
  const std::string data = std::string(FORCEGRID_SOURCE_DIR) + "/tests/data/fuzz/";
  fs::path out = fresh("crash");
  const std::vector<BadCase> cases = {
      {"mesh " + data + "step_reader_segv.step", "the STEP reader (OpenCASCADE) crashed on it"},
      {"mesh " + data + "step_translate_vertex_segv.step", "the STEP reader (OpenCASCADE) crashed on it"},
      {"mesh " + data + "iges_bspline_surface_segv.igs", "the IGES reader (OpenCASCADE) crashed on it"},
      // Its first fault is now the empty built-in name (line 2); float indices are refused by the
      // property test of input_checks_test.cpp.
      {"grid " + data + "project_float_index.toml", "surface.source: no built-in surface ''"},
  };
  for (const auto& c : cases) {
    Result r = run(c.args + " --out " + out.string());
    EXPECT_EQ(r.code, 2) << c.args << "\n" << r.err;
    EXPECT_EQ(lines(r.err), 1) << r.err;
    EXPECT_NE(r.err.find(c.expected), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(out));
  }
}

TEST(Cli, ACadFileTooLargeForTheMemoryBoundIsOneClearLine) {
#if defined(__SANITIZE_ADDRESS__)
  GTEST_SKIP() << "no memory bound under AddressSanitizer";
#endif
  fs::path dir = fresh("memory");
  fs::create_directories(dir);
  ASSERT_EQ(run("export-surface builtin:sun-valley " + (dir / "sv.step").string()).code, 0);
  Result r = run("surfaces " + (dir / "sv.step").string(), "FORCEGRID_READER_MEMORY_MB=40");
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_EQ(lines(r.err), 1) << r.err;
  EXPECT_NE(r.err.find("40 MiB"), std::string::npos) << r.err;
}

TEST(Cli, StepFilesWithAbsurdCountsAreOneClearLine) {
  // A few MB of valid STEP syntax that OpenCASCADE cannot read in bounded time or stack: one list
  // of 200 000 references to the same point (the reader takes minutes: bounded by CPU time, set to
  // 3 s here), and one entity nested a million lists deep (the reader overflows its stack).
  fs::path dir = fresh("absurd");
  fs::create_directories(dir);
  ASSERT_EQ(run("export-surface builtin:hypar " + (dir / "hypar.step").string()).code, 0);
  const std::string step = slurp(dir / "hypar.step");
  const size_t net = step.find("(#32,#33)"), point = step.find("#35 = CARTESIAN_POINT");
  ASSERT_NE(net, std::string::npos);
  ASSERT_NE(point, std::string::npos);
  std::string refs = "(#32";
  for (int i = 0; i < 200000; ++i) refs += ",#32";
  std::string wide = step;
  wide.replace(net, 9, refs + ")");
  const int depth = 1000000;
  std::string deep = step;
  deep.insert(point, "#999 = CARTESIAN_POINT(''," + std::string(depth, '(') + "0." + std::string(depth, ')') + ");\n");
  struct Absurd {
    const char* name;
    const std::string& text;
    const char* expected;
  };
  for (const Absurd& a : {Absurd{"wide.step", wide, "took more than 3 s of CPU time"},
                          Absurd{"deep.step", deep, "the STEP reader (OpenCASCADE) crashed on it"}}) {
    std::ofstream(dir / a.name) << a.text;
    fs::path out = dir / "out";
    Result r = run("mesh " + (dir / a.name).string() + " --out " + out.string(), "FORCEGRID_READER_SECONDS=3");
    EXPECT_EQ(r.code, 2) << a.name << "\n" << r.err;
    EXPECT_EQ(lines(r.err), 1) << r.err;
    EXPECT_NE(r.err.find(a.expected), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(out));
  }
}

TEST(Cli, QuadgridWritesQuadFacesTheComparisonAndTheFrame) {
  fs::path out = fresh("quadgrid");
  Result r = run("quadgrid " + std::string(FORCEGRID_SOURCE_DIR) + "/examples/canopy_quadgrid.toml --frame --out " +
                 out.string());
  ASSERT_EQ(r.code, 0) << r.err;
  for (const char* f :
       {"grid.obj", "grid.vtu", "grid.msh", "grid.dxf", "nodes.csv", "members.csv", "frame.vtu", "report.json",
        "report.html", "grid_plan.png", "grid_elevation.png", "grid_3d.png", "rod_lengths.png", "quad_angles.png",
        "quad_planarity.png", "frame_utilisation.png", "buckling_mode.png"})
    EXPECT_TRUE(fs::exists(out / f)) << f;
  const auto j = nlohmann::json::parse(slurp(out / "report.json"));
  // report.html: the quad grid's tables, and its panels in the viewer's scene as triangles (a quad
  // gives two, a polygon of n corners n - 2).
  const std::string html = slurp(out / "report.html");
  for (const char* part : {"<h2>Quad grid</h2>", "<h2>Flattening</h2>", "same lattice in (u,v)"})
    EXPECT_NE(html.find(part), std::string::npos) << part;
  size_t panel_triangles = 0;
  std::istringstream faces(slurp(out / "grid.obj"));
  for (std::string line; std::getline(faces, line);)
    if (line.rfind("f ", 0) == 0) panel_triangles += std::count(line.begin(), line.end(), ' ') - 2;
  const std::string marker = "<script type=\"application/json\" id=\"scene\">";
  const size_t scene = html.find(marker) + marker.size();
  ASSERT_NE(scene, std::string::npos + marker.size());
  const auto scene_json = nlohmann::json::parse(html.substr(scene, html.find("</script>", scene) - scene));
  EXPECT_EQ(scene_json["triangles"].size(), 3 * panel_triangles);  // flat: three corners each
  const auto& q = j["quadgrid"];
  for (const char* k : {"nodes", "rods", "quads", "other_cells", "shape_index_mean_deg", "shape_index_max_deg",
                        "rod_length_deviation", "planarity", "distortion"}) {
    EXPECT_TRUE(q["grid"].contains(k)) << k;
    EXPECT_TRUE(q["unflattened"].contains(k)) << k;
  }
  const double s = q["grid"]["shape_index_mean_deg"], s_uv = q["unflattened"]["shape_index_mean_deg"];
  EXPECT_NEAR(q["reduction_percent"]["shape_index_mean"].get<double>(), 100 * (s_uv - s) / s_uv, 1e-9);
  // The fairing (on by default): said in the summary, and its "after" is the grid's own figure.
  EXPECT_NE(r.out.find("fairing: rods evened out on the surface"), std::string::npos) << r.out;
  EXPECT_TRUE(q["fairing"]["on"].get<bool>());
  EXPECT_NEAR(q["fairing"]["rod_length_deviation_after"].get<double>(), q["grid"]["rod_length_deviation"].get<double>(),
              1e-12);
  EXPECT_LT(q["fairing"]["rod_length_deviation_after"].get<double>(),
            q["fairing"]["rod_length_deviation_before"].get<double>());
  // OBJ faces are quadrilaterals (and a few boundary polygons); the frame has a member per rod.
  std::istringstream obj(slurp(out / "grid.obj"));
  int quads = 0;
  for (std::string line; std::getline(obj, line);)
    if (line.rfind("f ", 0) == 0 && std::count(line.begin(), line.end(), ' ') == 4) ++quads;
  EXPECT_EQ(quads, q["grid"]["quads"].get<int>());
  EXPECT_EQ(j["frame"]["members"].get<int>(), q["grid"]["rods"].get<int>());
  // The same project again: the same bytes.
  fs::path again = fresh("quadgrid_again");
  ASSERT_EQ(run("quadgrid " + std::string(FORCEGRID_SOURCE_DIR) + "/examples/canopy_quadgrid.toml --frame --out " +
                again.string())
                .code,
            0);
  for (const char* f : {"grid.obj", "members.csv"}) EXPECT_EQ(slurp(out / f), slurp(again / f)) << f;
}

TEST(Cli, QuadgridNamesABadKey) {
  fs::path dir = fresh("quadgrid_bad");
  fs::create_directories(dir);
  std::ofstream(dir / "p.toml") << "[surface]\nsource = \"builtin:plate\"\n[quadgrid]\nflattening = \"flat\"\n";
  Result r = run("quadgrid " + (dir / "p.toml").string() + " --out " + (dir / "out").string());
  expect_bad_input(r, {"p.toml:4", "quadgrid.flattening"}, dir / "out");
}

TEST(Cli, AnalyzeWritesTheStressFieldAndReport) {
  fs::path out = fresh("analyze");
  Result r = run("analyze " + std::string(FORCEGRID_SOURCE_DIR) + "/examples/dome.toml --out " + out.string());
  ASSERT_EQ(r.code, 0) << r.err;
  for (const char* f : {"stress.vtu", "stress.csv", "fe_mesh.obj", "report.json"})
    EXPECT_TRUE(fs::exists(out / f)) << f;
  auto j = nlohmann::json::parse(slurp(out / "report.json"))["fem"];
  for (const char* k : {"dofs", "elements", "max_displacement_m", "n1_max", "n2_min", "solve_s"})
    EXPECT_TRUE(j.contains(k)) << k;
  EXPECT_LT(j["n2_min"].get<double>(), 0.0) << "a dome under gravity is compressed";
  std::string csv = slurp(out / "stress.csv");
  EXPECT_EQ(csv.substr(0, csv.find('\n')), "x,y,z,u,v,N1,N2,d1x,d1y,d1z,d2x,d2y,d2z,isotropic");
  std::string vtu = slurp(out / "stress.vtu");
  EXPECT_NE(vtu.find("Name=\"M_local\""), std::string::npos) << "element moments are written";
}

TEST(Cli, AnalyzeNamesTheFileLineAndKeyOfABadProject) {
  fs::path dir = fresh("bad_project");
  fs::create_directories(dir);
  std::ofstream(dir / "p.toml") << "[surface]\nsource = \"builtin:dome\"\n[[support]]\nloops = [0]\ntyp = \"fixed\"\n";
  Result r = run("analyze " + (dir / "p.toml").string() + " --out " + (dir / "out").string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("p.toml:5: unknown key 'typ'"), std::string::npos) << r.err;
  EXPECT_EQ(lines(r.err), 1) << r.err;
  EXPECT_FALSE(fs::exists(dir / "out"));
  std::ofstream(dir / "q.toml") << "[surface]\nsource = \"builtin:dome\"\n[[support]]\nwhere = \"z > 100\"\n";
  r = run("analyze " + (dir / "q.toml").string() + " --out " + (dir / "out").string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("q.toml:3 [[support]] where = \"z > 100\": selects no boundary node"), std::string::npos)
      << r.err;
  EXPECT_FALSE(fs::exists(dir / "out"));
}

TEST(Cli, TraceWritesTrajectoriesAndTheReport) {
  fs::path out = fresh("trace");
  Result r = run("trace " + std::string(FORCEGRID_SOURCE_DIR) + "/examples/dome.toml --out " + out.string());
  ASSERT_EQ(r.code, 0) << r.err;
  for (const char* f : {"trajectories.csv", "trajectories.obj", "trajectories.vtu", "stress.vtu", "report.json"})
    EXPECT_TRUE(fs::exists(out / f)) << f;
  auto j = nlohmann::json::parse(slurp(out / "report.json"));
  for (const char* k : {"count", "total_length_m", "spacing_m", "closed", "max_field_deviation_deg"})
    EXPECT_TRUE(j["trajectories"].contains(k)) << k;
  EXPECT_GT(j["trajectories"]["count"].get<int>(), 0);
  std::string csv = slurp(out / "trajectories.csv");
  EXPECT_EQ(csv.substr(0, csv.find('\n')), "curve,family,closed,x,y,z,u,v");
}

TEST(Cli, TraceIsByteIdenticalRunToRun) {
  fs::path a = fresh("trace_a"), b = fresh("trace_b");
  const std::string project = std::string(FORCEGRID_SOURCE_DIR) + "/examples/dome.toml";
  ASSERT_EQ(run("trace " + project + " --out " + a.string()).code, 0);
  ASSERT_EQ(run("trace " + project + " --out " + b.string()).code, 0);
  for (const char* f : {"stress.csv", "stress.vtu", "trajectories.csv", "trajectories.obj", "trajectories.vtu"})
    EXPECT_EQ(slurp(a / f), slurp(b / f)) << f;
}

int count_tag(const std::string& members_csv, const std::string& tag) {
  int n = 0;
  std::istringstream in(members_csv);
  for (std::string line; std::getline(in, line);)
    n += line.size() > tag.size() && line.substr(line.size() - tag.size()) == tag;
  return n;
}

TEST(Cli, GridWritesEveryStageAndOneReport) {
  fs::path out = fresh("grid");
  Result r = run("grid " + std::string(FORCEGRID_SOURCE_DIR) + "/examples/dome.toml --out " + out.string());
  ASSERT_EQ(r.code, 0) << r.err;
  for (const char* f :
       {"grid.obj", "grid.vtu", "nodes.csv", "members.csv", "grid.dxf", "grid.msh", "stress.vtu", "stress.csv",
        "fe_mesh.obj", "trajectories.csv", "trajectories.obj", "trajectories.vtu", "report.json"})
    EXPECT_TRUE(fs::exists(out / f)) << f;
  auto j = nlohmann::json::parse(slurp(out / "report.json"));
  for (const char* s : {"surface", "fem", "trajectories", "grid", "timings"}) EXPECT_TRUE(j.contains(s)) << s;
  const auto& g = j["grid"];
  for (const char* k : {"aligned_share_10deg", "mean_alignment_deg", "rods_in_range", "et_mean", "min_angle_deg"})
    EXPECT_TRUE(g.contains(k)) << k;
  for (const char* k : {"et_total_before", "et_total_after", "et_mean_before", "et_mean_after"})
    EXPECT_TRUE(g["optimization"].contains(k)) << k;
  EXPECT_EQ(g["trajectory"]["rods"], g["trajectory"]["segments"]) << "every trajectory segment is a rod";
  EXPECT_GT(g["trajectory"]["rods"].get<int>(), 0);
  EXPECT_EQ(count_tag(slurp(out / "members.csv"), ",trajectory"), g["trajectory"]["rods"].get<int>());
  for (const char* k : {"load_s", "mesh_s", "solve_s", "trace_s", "grid_s", "write_s", "total_s"})
    EXPECT_TRUE(j["timings"].contains(k)) << k;
  // The same ruler for any grid: quality --field gives the report's alignment.
  Result q = run("quality " + (out / "grid.obj").string() + " --size 2 --field " + (out / "stress.csv").string());
  ASSERT_EQ(q.code, 0) << q.err;
  auto qj = nlohmann::json::parse(q.out)["grid"];
  EXPECT_NEAR(qj["aligned_share_10deg"].get<double>(), g["aligned_share_10deg"].get<double>(), 2e-3);
  EXPECT_NEAR(qj["mean_alignment_deg"].get<double>(), g["mean_alignment_deg"].get<double>(), 1e-3);
}

TEST(Cli, RunAndGridAreByteIdenticalRunToRun) {
  fs::path a = fresh("run_a"), b = fresh("run_b"), g = fresh("grid_c");
  const std::string project = std::string(FORCEGRID_SOURCE_DIR) + "/examples/dome.toml";
  ASSERT_EQ(run("run " + project + " --export inp,saf,s2k,3dm --out " + a.string()).code, 0);
  ASSERT_EQ(run("run " + project + " --export inp,saf,s2k,3dm --out " + b.string()).code, 0);
  ASSERT_EQ(run("grid " + project + " --out " + g.string()).code, 0);
  for (const char* f : {"grid.obj", "members.csv", "frame.vtu", "nodes.csv", "grid.msh", "trajectories.csv",
                        "stress.csv", "frame.inp", "frame_saf.xlsx", "frame.s2k", "grid.3dm"})
    EXPECT_EQ(slurp(a / f), slurp(b / f)) << f;
  for (const char* f : {"grid.obj", "nodes.csv", "grid.msh", "trajectories.csv"})
    EXPECT_EQ(slurp(a / f), slurp(g / f)) << "grid stops after the same grid: " << f;
  EXPECT_FALSE(fs::exists(g / "frame.vtu"));
  // The principal layout too, with OpenBLAS on one thread and on two.
  fs::path p1 = fresh("principal_1"), p2 = fresh("principal_2");
  ASSERT_EQ(run("grid " + project + " --layout principal --out " + p1.string(), "OPENBLAS_NUM_THREADS=1").code, 0);
  ASSERT_EQ(run("grid " + project + " --layout principal --out " + p2.string(), "OPENBLAS_NUM_THREADS=2").code, 0);
  for (const char* f : {"grid.obj", "nodes.csv", "trajectories.csv"}) EXPECT_EQ(slurp(p1 / f), slurp(p2 / f)) << f;
  EXPECT_NE(slurp(p1 / "grid.obj"), slurp(g / "grid.obj")) << "the layout is the principal one";
}

TEST(Cli, OutputsDoNotDependOnTheThreadCount) {
  // A multithreaded BLAS sums in thread-dependent order; forcegrid asks it for one thread. Its own
  // threads (core/parallel.h: the pictures, the buckling analyses of several combinations run in
  // lockstep) each compute results of their own. The dome with three ultimate combinations, so
  // that the lockstep has several eigenproblems to batch.
  fs::path dir = fresh("threads");
  fs::create_directories(dir);
  std::ofstream(dir / "p.toml") << R"toml(
[surface]
source = "builtin:dome"
[grid]
size = 2.5
[[support]]
loops = [0]
type = "pinned"
[[load]]
name = "G"
type = "self_weight"
value = 1.0
[[load]]
name = "S"
type = "snow"
value = 0.8
pattern = "half"
[[combination]]
name = "G"
factors = { G = 1.35 }
[[combination]]
name = "G+S"
factors = { G = 1.35, S = 1.5 }
)toml";
  for (const char* threads : {"1", "2"}) {
    const std::string cmd = std::string("env OPENBLAS_NUM_THREADS=") + threads + " FORCEGRID_THREADS=" + threads + " " +
                            FORCEGRID_BIN + " run " + (dir / "p.toml").string() + " --out " + (dir / threads).string() +
                            " > /dev/null 2>&1";
    ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  }
  const auto j = nlohmann::json::parse(slurp(dir / "2" / "report.json"));
  EXPECT_EQ(j["frame"]["combinations"].size(), 3u) << "G, and G+S on either half";
  for (const char* f : {"grid.obj", "members.csv", "stress.csv", "trajectories.csv", "frame.vtu", "buckling_mode.png"})
    EXPECT_EQ(slurp(dir / "1" / f), slurp(dir / "2" / f)) << f;
}

TEST(Cli, DemoRunsTheWholeChainOnTheSunValley) {
  fs::path out = fresh("demo");
  Result r = run("demo --out " + out.string());
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("alignment:"), std::string::npos) << r.out;
  auto j = nlohmann::json::parse(slurp(out / "report.json"));
  EXPECT_EQ(j["surface"]["source"], "builtin:sun-valley");
  EXPECT_EQ(j["trajectories"]["family"], "dominant");
  EXPECT_EQ(j["trajectories"]["target_spacing_m"], 16.0);
  EXPECT_EQ(j["grid"]["trajectory"]["rods"], j["grid"]["trajectory"]["segments"]);
  EXPECT_EQ(j["frame"]["members"], j["grid"]["rods"]) << "demo runs the whole chain, frame included";
  EXPECT_NE(r.out.find("frame:"), std::string::npos) << r.out;
  // Sized for strength alone the Sun Valley buckles at 0.56 times its design load. Stiffened, the
  // catalogue's stiffest sections (RHS 100x300x6 everywhere: 4.26 with one element per rod) still
  // leave lambda_cr below the 4.2 of the default second-order design, and the imperfect frame's path
  // turns below 4.2 times its design load (JGJ 7-2010 4.3.4): the summary's first line says the design
  // is not safe, and report.json names the failing checks and why the stiffening stopped.
  EXPECT_EQ(r.out.rfind("NOT A SAFE DESIGN: ", 0), 0u) << r.out;
  EXPECT_EQ(j["frame"]["design"]["verdict"], "unsafe");
  const auto& st = j["frame"]["stability"];
  EXPECT_EQ(st["analysis"], "second_order");
  EXPECT_FALSE(st["target_met"].get<bool>());
  EXPECT_NE(j["frame"]["design"]["fails"].get<std::string>().find("no section in the catalogue"), std::string::npos);
  EXPECT_GT(st["steel_added_for_stability_kg"].get<double>(), 0.0);
  const double lambda = j["frame"]["buckling_factor"].get<double>();
  EXPECT_GT(lambda, 1.0);
  EXPECT_LT(lambda, 4.26);
  // The imperfect frame's limit lies below the perfect frame's lambda_cr (an imperfection only lowers it).
  ASSERT_TRUE(st["carries_design_load"].get<bool>());
  const double limit = st["limit_load_factor"].get<double>();
  EXPECT_GT(limit, 1.0);
  EXPECT_LT(limit, lambda);
  bool limit_checked = false;
  for (const auto& c : j["frame"]["design"]["checks"])
    if (c["check"] == "limit_load_factor") {
      limit_checked = true;
      EXPECT_FALSE(c["ok"].get<bool>());
      EXPECT_EQ(c["required"].get<double>(), 4.2);
    }
  EXPECT_TRUE(limit_checked);
  EXPECT_EQ(j["frame"]["failing_members"], 0);
}

TEST(Cli, GridNamesTheFileLineAndKeyOfEveryBadProject) {
  fs::path dir = fresh("bad_grid");
  fs::create_directories(dir);
  const std::string head = "[surface]\nsource = \"builtin:dome\"\n";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {head + "[grid]\nsize = 2.0\nspacing = 3\n", "p.toml:5: unknown key 'spacing' in [grid]"},
      {"[surface]\nsource = \"roof.step\"\n", "p.toml:2: surface.source: no such file"},
      {head + "[[support]]\nwhere = \"z > 100\"\n",
       "p.toml:3 [[support]] where = \"z > 100\": selects no boundary node"},
      {head + "[grid]\nsize = \"two\"\n", "p.toml:4: grid.size must be a number"},
      {head + "[trajectories]\nspacing = [1]\n", "p.toml:4: trajectories.spacing must be a number"},
  };
  for (const auto& [text, expected] : cases) {
    std::ofstream(dir / "p.toml") << text;
    Result r = run("grid " + (dir / "p.toml").string() + " --out " + (dir / "out").string());
    EXPECT_EQ(r.code, 2) << text;
    EXPECT_EQ(lines(r.err), 1) << r.err;
    EXPECT_NE(r.err.find(expected), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(dir / "out")) << text;
  }
}

TEST(Cli, FrameSizesAnyGridAndCompareSetsTwoGridsSideBySide) {
  fs::path dir = fresh("frame");
  const std::string project = std::string(FORCEGRID_SOURCE_DIR) + "/examples/dome.toml";
  ASSERT_EQ(run("mesh builtin:dome --out " + (dir / "plain").string()).code, 0);
  const std::string plain = (dir / "plain" / "grid.msh").string();
  Result r = run("frame " + project + " --grid " + plain + " --out " + (dir / "f").string());
  ASSERT_EQ(r.code, 0) << r.err;
  for (const char* f : {"members.csv", "frame.vtu", "report.json"}) EXPECT_TRUE(fs::exists(dir / "f" / f)) << f;
  std::string csv = slurp(dir / "f" / "members.csv");
  EXPECT_EQ(csv.substr(0, csv.find('\n')),
            "id,node_a,node_b,length_m,tag,section,N_kn,My_knm,Mz_knm,T_knm,utilisation,governing,combination");
  auto j = nlohmann::json::parse(slurp(dir / "f" / "report.json"))["frame"];
  for (const char* k : {"members", "nodes", "n_max_kn", "n_min_kn", "m_max_knm", "width_mm", "height_mm", "steel_kg",
                        "steel_floor_kg", "members_above_floor", "iterations", "failing_members", "max_displacement_m",
                        "max_utilisation", "buckling_factor", "reference"})
    EXPECT_TRUE(j.contains(k)) << k;

  Result c = run("compare " + project + " --against " + plain + " --out " + (dir / "c").string());
  ASSERT_EQ(c.code, 0) << c.err;
  auto cmp = nlohmann::json::parse(slurp(dir / "c" / "report.json"))["compare"];
  EXPECT_NE(slurp(dir / "c" / "report.html").find("<h2>Comparison</h2>"), std::string::npos)
      << "the report shows the table";
  for (const char* side : {"forcegrid", "other"})
    for (const char* k : {"members", "nodes", "steel_kg", "steel_above_floor_kg", "reference"})
      EXPECT_TRUE(cmp[side].contains(k)) << side << " " << k;
  EXPECT_NEAR(cmp["steel_ratio"].get<double>(),
              cmp["forcegrid"]["steel_kg"].get<double>() / cmp["other"]["steel_kg"].get<double>(), 1e-12);
  for (const char* k : {"reference_compliance_knm", "reference_bending_energy_share", "reference_buckling_factor"})
    EXPECT_TRUE(cmp["ratios"][k].is_number()) << k;
  // Every layout, sized the same way: one column each, the project's own (guided) the "forcegrid" row.
  ASSERT_EQ(cmp["layouts"].size(), 3u);
  std::vector<std::string> names;
  for (const auto& row : cmp["layouts"]) names.push_back(row["layout"]);
  EXPECT_EQ(names, (std::vector<std::string>{"plain", "guided", "principal"}));
  EXPECT_EQ(cmp["layouts"][1]["steel_kg"], cmp["forcegrid"]["steel_kg"]);
  EXPECT_TRUE(cmp["other"]["aligned_share_10deg"].is_number());
  // At equal safety: every column under the default second-order checks, its limit load factor and
  // verdict, and the steel for strength plus the steel for stability making up its steel.
  for (const auto& row : {cmp["forcegrid"], cmp["other"], cmp["layouts"][0], cmp["layouts"][2]}) {
    ASSERT_TRUE(row["limit_load_factor"].is_number()) << row["source"];
    EXPECT_GT(row["limit_load_factor"].get<double>(), 1.0) << row["source"];
    EXPECT_TRUE(row["design_verdict"].is_string()) << row["source"];
    EXPECT_NEAR(row["steel_for_strength_kg"].get<double>() + row["steel_added_for_stability_kg"].get<double>(),
                row["steel_kg"].get<double>(), 1e-6 * row["steel_kg"].get<double>())
        << row["source"];
  }
  // The principal column is the grid `grid --layout principal` makes, which follows the field more.
  ASSERT_EQ(run("grid " + project + " --layout principal --out " + (dir / "p").string()).code, 0);
  auto principal = nlohmann::json::parse(slurp(dir / "p" / "report.json"))["grid"];
  EXPECT_EQ(principal["layout"], "principal");
  EXPECT_EQ(cmp["layouts"][2]["members"], principal["rods"]);
  EXPECT_GT(cmp["layouts"][2]["aligned_share_10deg"].get<double>(),
            1.5 * cmp["layouts"][0]["aligned_share_10deg"].get<double>());
  // Bad input: a missing grid, a grid on another surface (no node on the supports' edge).
  Result missing =
      run("frame " + project + " --grid " + (dir / "none.obj").string() + " --out " + (dir / "g").string());
  EXPECT_EQ(missing.code, 2);
  EXPECT_NE(missing.err.find("no such file"), std::string::npos) << missing.err;
  ASSERT_EQ(run("mesh builtin:plate --out " + (dir / "elsewhere").string()).code, 0);
  Result wrong = run("frame " + project + " --grid " + (dir / "elsewhere" / "grid.obj").string() + " --out " +
                     (dir / "g").string());
  EXPECT_EQ(wrong.code, 2);
  EXPECT_NE(wrong.err.find("outside the surface's bounding box"), std::string::npos) << wrong.err;
  EXPECT_EQ(lines(wrong.err), 1) << wrong.err;
  EXPECT_FALSE(fs::exists(dir / "g"));
  // The dome's own grid written in millimetres (a grid exported by another program in its units):
  // refused for frame and compare alike, with the scale named, never sized 1000 times too large.
  {
    std::ifstream in(dir / "plain" / "grid.obj");
    std::ofstream mm(dir / "mm.obj");
    for (std::string line; std::getline(in, line);) {
      std::istringstream words(line);
      std::string kind;
      double x, y, z;
      if (words >> kind && kind == "v" && words >> x >> y >> z)
        mm << "v " << 1000 * x << " " << 1000 * y << " " << 1000 * z << "\n";
      else
        mm << line << "\n";
    }
  }
  for (const std::string& command : {"frame " + project + " --grid ", "compare " + project + " --against "}) {
    Result mm = run(command + (dir / "mm.obj").string() + " --out " + (dir / "g").string());
    EXPECT_EQ(mm.code, 2) << command;
    EXPECT_NE(mm.err.find("about 1000 times as large: written in millimetres?"), std::string::npos) << mm.err;
    EXPECT_EQ(lines(mm.err), 1) << mm.err;
    EXPECT_FALSE(fs::exists(dir / "g"));
  }
  // Half of the dome's grid (the panels whose corners all lie at x < 0): compared, carrying half the
  // loads, but never silently: warned of and reported with its cover.
  {
    std::ifstream in(dir / "plain" / "grid.obj");
    std::ofstream half(dir / "half.obj");
    std::vector<double> x;
    for (std::string line; std::getline(in, line);) {
      std::istringstream words(line);
      std::string kind;
      words >> kind;
      if (kind == "v") {
        double vx;
        words >> vx;
        x.push_back(vx);
      } else if (kind == "f") {
        bool west = true;
        for (std::string corner; words >> corner;) west &= x[std::stoul(corner.substr(0, corner.find('/'))) - 1] < 1e-9;
        if (!west) continue;
      }
      half << line << "\n";
    }
  }
  Result halved =
      run("compare " + project + " --against " + (dir / "half.obj").string() + " --out " + (dir / "h").string());
  ASSERT_EQ(halved.code, 0) << halved.err;
  EXPECT_NE(halved.err.find("the panels of the other grid"), std::string::npos) << halved.err;
  const auto cover = nlohmann::json::parse(slurp(dir / "h" / "report.json"))["compare"]["other"]["cover"];
  EXPECT_NEAR(cover["area_ratio"].get<double>(), 0.5, 0.05) << cover;
  EXPECT_GT(cover["gap_nodes"].get<int>(), 0) << cover;
}

TEST(Cli, ExportInpWritesTheCalculixDeckAndUnknownFormatsAreOneLine) {
  fs::path dir = fresh("export");
  const std::string project = std::string(FORCEGRID_SOURCE_DIR) + "/examples/dome.toml";
  ASSERT_EQ(run("mesh builtin:dome --out " + (dir / "plain").string()).code, 0);
  const std::string plain = (dir / "plain" / "grid.msh").string();
  Result r = run("frame " + project + " --grid " + plain + " --export inp --out " + (dir / "f").string());
  ASSERT_EQ(r.code, 0) << r.err;
  // The deck: a B32R line per element, four per member of members.csv, and one step per load case
  // (G, S), the members' weight and the combination.
  const std::string csv = slurp(dir / "f" / "members.csv"), inp = slurp(dir / "f" / "frame.inp");
  const long members = std::count(csv.begin(), csv.end(), '\n') - 1;
  std::istringstream lines_of(inp);
  long elements = 0, steps = 0;
  bool in_elements = false;
  for (std::string line; std::getline(lines_of, line);) {
    if (line[0] == '*')
      in_elements = line.rfind("*ELEMENT, TYPE=B32R", 0) == 0;
    else if (in_elements)
      ++elements;
    steps += line == "*STEP";
  }
  EXPECT_EQ(elements, 4 * members);
  EXPECT_EQ(steps, 4);

  for (const char* args : {"frame --export sap", "frame --export inp,inp"}) {
    Result bad = run(std::string(args) + " " + project + " --grid " + plain + " --out " + (dir / "bad").string());
    expect_bad_input(bad, {"--export"}, dir / "bad");
  }
  std::ofstream(dir / "p.toml") << "[surface]\nsource = \"builtin:dome\"\n[output]\nexport = [\"xlsx\"]\n";
  Result bad = run("run " + (dir / "p.toml").string() + " --out " + (dir / "bad").string());
  expect_bad_input(bad, {"p.toml:4: output.export: 'xlsx' is not a format forcegrid writes (inp, saf, s2k, 3dm)"},
                   dir / "bad");
}

//! node tools/rhino/read_3dm.js FILE: the Rhino file's layers and objects as JSON.
nlohmann::json read_3dm(const fs::path& file) {
  const std::string cmd = "node " + std::string(FORCEGRID_SOURCE_DIR) + "/tools/rhino/read_3dm.js " + file.string();
  const Result r = capture(cmd);
  EXPECT_EQ(r.code, 0) << cmd;
  return nlohmann::json::parse(r.out);
}

TEST(Cli, Export3dmWritesTheGridForRhinoAndReadsBackWithRhino3dm) {
  fs::path dir = fresh("export_3dm");
  const std::string project = std::string(FORCEGRID_SOURCE_DIR) + "/examples/dome.toml";
  Result r = run("run " + project + " --export 3dm --out " + (dir / "run").string());
  ASSERT_EQ(r.code, 0) << r.err;
  const nlohmann::json rhino = read_3dm(dir / "run" / "grid.3dm");
  EXPECT_EQ(rhino["units"], 4);  // metres
  // members.csv, row for row: a line curve on layer "rods TAG::SECTION" between the rod's nodes,
  // its figures as user text.
  std::istringstream csv(slurp(dir / "run" / "members.csv"));
  std::string line;
  std::getline(csv, line);
  std::vector<std::vector<std::string>> rows;
  while (std::getline(csv, line)) {
    std::vector<std::string> cells;
    std::stringstream s(line);
    for (std::string cell; std::getline(s, cell, ',');) cells.push_back(cell);
    rows.push_back(cells);
  }
  std::istringstream nodes_csv(slurp(dir / "run" / "nodes.csv"));
  std::getline(nodes_csv, line);
  std::vector<std::array<double, 3>> nodes;
  while (std::getline(nodes_csv, line)) {
    std::array<double, 3> x;
    ASSERT_EQ(std::sscanf(line.c_str(), "%*d,%lf,%lf,%lf", &x[0], &x[1], &x[2]), 3) << line;
    nodes.push_back(x);
  }
  std::map<std::string, int> count;
  for (const auto& o : rhino["objects"]) count[o["type"].get<std::string>()]++;
  ASSERT_EQ(count["LineCurve"], int(rows.size()));
  EXPECT_EQ(count["Mesh"], 1);
  EXPECT_GT(count["Point"], 0);
  for (size_t i = 0; i < rows.size(); ++i) {
    const auto& o = rhino["objects"][i];
    const auto& row = rows[i];  // id,node_a,node_b,length_m,tag,section,N_kn,...
    EXPECT_EQ(o["layer"], "rods " + row[4] + "::" + row[5]) << i;
    EXPECT_EQ(o["text"]["section"], row[5]) << i;
    EXPECT_NEAR(std::stod(o["text"]["N_kn"].get<std::string>()), std::stod(row[6]),
                1e-5 * (1 + std::abs(std::stod(row[6]))));
    for (int end = 0; end < 2; ++end)
      for (int d = 0; d < 3; ++d)
        EXPECT_NEAR(o["ends"][end][d].get<double>(), nodes[std::stoi(row[1 + end])][d], 1e-6) << i;
  }
  auto report = nlohmann::json::parse(slurp(dir / "run" / "report.json"));
  for (const auto& o : rhino["objects"]) {
    if (o["type"] == "Mesh") {
      EXPECT_EQ(o["faces"], report["grid"]["triangles"]);
    }
  }

  // Without rhino3dm: one line saying what to install, before any work, and nothing written.
  Result missing = run("run " + project + " --export 3dm --out " + (dir / "missing").string(),
                       "FORCEGRID_RHINO_DIR=" + (dir / "nowhere").string());
  expect_bad_input(missing, {"rhino3dm", "scripts/install-deps"}, dir / "missing");
}

TEST(Cli, A3dmSurfaceInMillimetresIsReadInMetres) {
  fs::path dir = fresh("read_3dm");
  fs::create_directories(dir);
  const fs::path file = dir / "roof.3dm";
  const std::string make = "node " + std::string(FORCEGRID_SOURCE_DIR) + "/tests/cli/make_3dm.js " +
                           std::string(FORCEGRID_SOURCE_DIR) + "/tools/rhino " + file.string();
  ASSERT_EQ(std::system(make.c_str()), 0) << make;
  Result list = run("surfaces " + file.string());
  ASSERT_EQ(list.code, 0) << list.err;
  EXPECT_NE(list.out.find("#6"), std::string::npos) << list.out;  // hypar twice, the disc, the drum's three
  Result more = run("mesh " + file.string() + " --out " + (dir / "m").string());
  EXPECT_EQ(more.code, 2);
  EXPECT_NE(more.err.find("has 6 faces"), std::string::npos) << more.err;
  for (const char* face : {"#1", "#2"}) {
    Result r = run("mesh " + file.string() + face + " --size 0.25 --out " + (dir / face).string());
    ASSERT_EQ(r.code, 0) << r.err;
    // Every node on the hypar z = (x - 1)(y - 1) / 2 over [0, 2]^2, in metres.
    std::istringstream nodes(slurp(dir / face / "nodes.csv"));
    std::string line;
    std::getline(nodes, line);
    int count = 0;
    double x_max = 0, worst = 0;
    while (std::getline(nodes, line)) {
      double x, y, z;
      ASSERT_EQ(std::sscanf(line.c_str(), "%*d,%lf,%lf,%lf", &x, &y, &z), 3) << line;
      worst = std::max(worst, std::abs(z - (x - 1) * (y - 1) / 2));
      x_max = std::max(x_max, x);
      ++count;
    }
    EXPECT_GT(count, 50) << face;
    EXPECT_NEAR(x_max, 2.0, 1e-9) << face;
    EXPECT_LT(worst, 1e-9) << face;
  }
  // Trimmed Brep faces: a plane trimmed by a circle of radius 1.5 m about (0.5, 0, 0), and the
  // drum's caps (radius 2 m at z = 0 and 5 m; the bottom cap's surface faces down, against its
  // edge's turn). Every node inside the circle, the boundary's on it, the face's area pi r^2.
  for (auto [face, cx, r, z] : {std::tuple{"#3", 0.5, 1.5, 0.0}, {"#5", 0.0, 2.0, 0.0}, {"#6", 0.0, 2.0, 5.0}}) {
    Result m = run("mesh " + file.string() + face + " --size 0.25 --out " + (dir / face).string());
    ASSERT_EQ(m.code, 0) << m.err;
    std::istringstream nodes(slurp(dir / face / "nodes.csv"));
    std::string line;
    std::getline(nodes, line);
    double outside = 0, off_edge = 0, off_plane = 0;
    int boundary = 0;
    while (std::getline(nodes, line)) {
      double x, y, zn;
      int on_boundary;
      ASSERT_EQ(std::sscanf(line.c_str(), "%*d,%lf,%lf,%lf,%*f,%*f,%d", &x, &y, &zn, &on_boundary), 4) << line;
      const double d = std::hypot(x - cx, y);
      outside = std::max(outside, d - r);
      off_plane = std::max(off_plane, std::abs(zn - z));
      if (on_boundary) off_edge = std::max(off_edge, std::abs(d - r)), ++boundary;
    }
    EXPECT_LT(outside, 1e-8) << face;
    EXPECT_LT(off_edge, 1e-8) << face;
    EXPECT_LT(off_plane, 1e-9) << face;
    EXPECT_GT(boundary, 30) << face;
    const auto surface = nlohmann::json::parse(slurp(dir / face / "report.json"))["surface"];
    EXPECT_NEAR(surface["area_m2"].get<double>(), M_PI * r * r, 1e-4 * M_PI * r * r) << face;
    EXPECT_EQ(surface["loops"], 1) << face;
  }
  std::ofstream(dir / "junk.3dm") << "not a rhino file\n";
  Result junk = run("mesh " + (dir / "junk.3dm").string() + " --out " + (dir / "j").string());
  expect_bad_input(junk, {"junk.3dm"}, dir / "j");
  Result missing = run("mesh " + file.string() + "#1 --out " + (dir / "x").string(),
                       "FORCEGRID_RHINO_DIR=" + (dir / "nowhere").string());
  expect_bad_input(missing, {"scripts/install-deps"}, dir / "x");
}

TEST(Cli, HelpOnEveryCommand) {
  for (const char* cmd : {"", "mesh ", "quality ", "surfaces ", "export-surface ", "demo ", "analyze ", "trace ",
                          "grid ", "run ", "frame ", "compare "}) {
    Result r = run(std::string(cmd) + "--help");
    EXPECT_EQ(r.code, 0) << cmd;
    EXPECT_NE(r.out.find("--"), std::string::npos) << cmd;
  }
}

}  // namespace
