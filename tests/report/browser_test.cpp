// The report a person opens: headless Chromium (Debian's chromium, SwiftShader WebGL) loads
// report.html of a small run from disk, the viewer draws (canvas not blank, every rod of the grid
// in the scene), a layer toggled from the URL is hidden, and a screenshot is saved and not blank.
// The PNG pictures of the run are checked alike.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cairo.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

namespace {

namespace fs = std::filesystem;

std::string run(const std::string& cmd) {
  std::string out;
  FILE* p = popen((cmd + " 2>/dev/null").c_str(), "r");
  std::array<char, 4096> buf;
  size_t n;
  while ((n = fread(buf.data(), 1, buf.size(), p)) > 0) out.append(buf.data(), n);
  pclose(p);
  return out;
}

//! Share of pixels that are not white (a blank picture gives 0).
double ink(const fs::path& png) {
  cairo_surface_t* s = cairo_image_surface_create_from_png(png.c_str());
  if (cairo_surface_status(s) != CAIRO_STATUS_SUCCESS) {
    cairo_surface_destroy(s);
    return -1;
  }
  const int w = cairo_image_surface_get_width(s), h = cairo_image_surface_get_height(s),
            stride = cairo_image_surface_get_stride(s);
  const unsigned char* data = cairo_image_surface_get_data(s);
  long inked = 0;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const unsigned char* p = data + y * stride + 4 * x;
      inked += p[0] < 245 || p[1] < 245 || p[2] < 245;
    }
  cairo_surface_destroy(s);
  return double(inked) / (double(w) * h);
}

std::string attribute(const std::string& dom, const std::string& name) {
  const std::string key = name + "=\"";
  size_t at = dom.find(key);
  if (at == std::string::npos) return "";
  at += key.size();
  const size_t end = dom.find('"', at);
  if (end == std::string::npos) return "";
  return std::string(dom.begin() + static_cast<std::ptrdiff_t>(at), dom.begin() + static_cast<std::ptrdiff_t>(end));
}

struct DomeRun {
  fs::path dir;
  nlohmann::json report;
};

DomeRun run_project(const std::string& project, const std::string& name) {
  DomeRun x;
  x.dir = fs::path(::testing::TempDir()) / (name + "_" + std::to_string(::getpid()));
  fs::remove_all(x.dir);
  run(std::string(FORCEGRID_BIN) + " -q run " + project + " --out " + x.dir.string());
  std::ifstream in(x.dir / "report.json");
  std::stringstream s;
  s << in.rdbuf();
  x.report = nlohmann::json::parse(s.str(), nullptr, false);
  return x;
}

const DomeRun& dome_run() {
  static DomeRun r = run_project(std::string(FORCEGRID_SOURCE_DIR) + "/examples/dome.toml", "report");
  return r;
}

std::string chromium(const DomeRun& r, const std::string& extra, const std::string& hash) {
  const fs::path profile = r.dir.parent_path() / ("chromium_profile_" + std::to_string(::getpid()));
  return run(
      "chromium --headless --no-sandbox --disable-gpu --use-angle=swiftshader --enable-unsafe-swiftshader "
      "--user-data-dir=" +
      profile.string() + " --window-size=1280,900 --virtual-time-budget=8000 " + extra + " 'file://" +
      (r.dir / "report.html").string() + hash + "'");
}

TEST(Report, PicturesAreWrittenAndNotBlank) {
  const DomeRun& r = dome_run();
  ASSERT_TRUE(r.report.is_object()) << "the run failed";
  for (const char* f : {"grid_plan.png", "grid_elevation.png", "grid_3d.png", "quality_et.png", "rod_lengths.png",
                        "trajectories.png", "frame_axial.png", "frame_utilisation.png", "frame_sections.png"}) {
    double share = ink(r.dir / f);
    EXPECT_GT(share, 0.05) << f << " is blank or unreadable";
    EXPECT_LT(share, 0.95) << f << " is all ink";
  }
}

TEST(Report, TheViewerDrawsEveryRodAndTogglesALayer) {
  const DomeRun& r = dome_run();
  ASSERT_TRUE(r.report.is_object()) << "the run failed";
  const std::string dom = chromium(r, "--dump-dom", "#hide=trajectories");
  ASSERT_FALSE(dom.empty()) << "chromium printed nothing";
  EXPECT_EQ(attribute(dom, "data-drawn"), "yes") << "the viewer did not draw";
  EXPECT_EQ(attribute(dom, "data-rods"), std::to_string(r.report["grid"]["rods"].get<int>()));
  const std::string nonblank = attribute(dom, "data-nonblank");
  EXPECT_GT(nonblank.empty() ? 0.0 : std::stod(nonblank), 0.05) << "the canvas is blank";
  const std::string visible = attribute(dom, "data-visible");
  EXPECT_EQ(visible.find("trajectories"), std::string::npos) << visible;
  EXPECT_NE(visible.find("rods"), std::string::npos) << visible;
  EXPECT_NE(visible.find("surface"), std::string::npos) << visible;

  const fs::path shot = r.dir.parent_path() / ("report_screenshot_" + std::to_string(::getpid()) + ".png");
  chromium(r, "--screenshot=" + shot.string(), "#rods=force&show=fe");
  EXPECT_GT(ink(shot), 0.05) << "screenshot " << shot << " is blank";
  std::printf("[ value    ] screenshot saved to %s\n", shot.c_str());
}

TEST(Report, TheViewerShowsEachCombinationsUtilisationAndTheGoverningOne) {
  // The dome under full and half snow: three ultimate combinations, each a rod colouring of its own,
  // and a table of them.
  std::ifstream in(std::string(FORCEGRID_SOURCE_DIR) + "/examples/dome.toml");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string one = "[combination]\nG = 1.35\nS = 1.5\n";
  ASSERT_NE(text.find(one), std::string::npos);
  text.replace(text.find(one), one.size(),
               "[[load]]\nname = \"Sh\"\ntype = \"snow\"\nvalue = 0.8\npattern = \"half\"\n"
               "[[combination]]\nname = \"G+S\"\nfactors = { G = 1.35, S = 1.5 }\n"
               "[[combination]]\nname = \"G+Sh\"\nfactors = { G = 1.35, Sh = 1.5 }\n");
  const fs::path project =
      fs::path(::testing::TempDir()) / ("dome_combinations_" + std::to_string(::getpid()) + ".toml");
  std::ofstream(project) << text;
  const DomeRun r = run_project(project.string(), "report_combinations");
  ASSERT_TRUE(r.report.is_object()) << "the run failed";
  EXPECT_EQ(r.report["frame"]["combinations"].size(), 3u);
  EXPECT_GT(ink(r.dir / "frame_combinations.png"), 0.05);
  const std::string dom = chromium(r, "--dump-dom", "#rods=governs");
  EXPECT_EQ(attribute(dom, "data-drawn"), "yes") << "the viewer did not draw";
  EXPECT_EQ(attribute(dom, "data-rod-modes"), "kind,force,utilisation,governs,u0,u1,u2");
  EXPECT_NE(dom.find("<h2>Combinations</h2>"), std::string::npos);
  EXPECT_NE(dom.find("G+Sh (Sh/x-)"), std::string::npos);
}

}  // namespace
