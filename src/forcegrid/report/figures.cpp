#include "forcegrid/report/figures.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <functional>
#include <map>
#include <optional>

#include "forcegrid/core/parallel.h"
#include "forcegrid/report/picture.h"

namespace forcegrid {
namespace {

constexpr int W = 1200, H = 900;
const Rgb kTrajectory{0.85, 0.1, 0.1}, kBoundary{0.1, 0.1, 0.1}, kInterior{0.35, 0.42, 0.62};

std::map<std::pair<int, int>, size_t> rod_index(const Grid& g) {
  std::map<std::pair<int, int>, size_t> m;
  for (size_t i = 0; i < g.rods.size(); ++i) m[{g.rods[i][0], g.rods[i][1]}] = i;
  return m;
}

Rgb categorical(int k) {
  static const std::vector<Rgb> c{{0.12, 0.47, 0.71}, {1.0, 0.5, 0.05},   {0.17, 0.63, 0.17}, {0.84, 0.15, 0.16},
                                  {0.58, 0.4, 0.74},  {0.55, 0.34, 0.29}, {0.89, 0.47, 0.76}, {0.5, 0.5, 0.5},
                                  {0.74, 0.74, 0.13}, {0.09, 0.75, 0.81}};
  return c[k % c.size()];
}

//! The pictures to draw: each a job, drawn in parallel (cairo surfaces are independent) and listed
//! in the order they were added. A job may refer to the FigureData and the RodIndex, which outlive
//! run(); anything else it needs it holds by value.
class Jobs {
 public:
  explicit Jobs(std::string dir) : dir_(std::move(dir)) {}
  void add(const std::string& file, const std::string& title, std::function<void(const std::string&)> draw) {
    figures_.push_back({file, title});
    jobs_.push_back([draw, path = (std::filesystem::path(dir_) / file).string()] { draw(path); });
  }
  //! Draws in parallel (core/parallel.h); the first failure is rethrown here.
  std::vector<Figure> run() {
    parallel_for(jobs_.size(), [&](size_t j) { jobs_[j](); });
    return figures_;
  }

 private:
  std::string dir_;
  std::vector<Figure> figures_;
  std::vector<std::function<void()>> jobs_;
};

using RodIndex = std::map<std::pair<int, int>, size_t>;

//! The rod between nodes a and b, or -1 when they are no rod (a diagonal cutting a panel).
long rod_of(const RodIndex& index, int a, int b) {
  const auto it = index.find({std::min(a, b), std::max(a, b)});
  return it == index.end() ? -1 : static_cast<long>(it->second);
}

//! The grid in plan, elevation and 3D, rods by kind.
void add_grid_pictures(const FigureData& d, const RodIndex& index, Jobs& jobs) {
  const Grid& g = d.grid;
  auto tag_colour = [&g, &index](int a, int b) -> std::optional<Rgb> {
    const long r = rod_of(index, a, b);
    if (r < 0) return std::nullopt;
    RodTag t = g.rod_tags[r];
    return t == RodTag::trajectory ? kTrajectory : t == RodTag::boundary ? kBoundary : kInterior;
  };
  const std::vector<std::pair<std::string, Rgb>> tags{
      {"trajectory rod", kTrajectory}, {"boundary rod", kBoundary}, {"interior rod", kInterior}};
  for (View v : {View::plan(), View::elevation(), View::perspective()}) {
    v.title = "grid, " + v.title + " (" + std::to_string(g.rods.size()) + " rods)";
    std::string name = v.elevation_deg == 90  ? "grid_plan.png"
                       : v.elevation_deg == 0 ? "grid_elevation.png"
                                              : "grid_3d.png";
    jobs.add(name, v.title, [&d, &g, tag_colour, tags, v](const std::string& path) {
      Picture p(W, H, v, g.xyz, true);
      p.surface(g.xyz, d.panel_triangles, {}, tag_colour, 1.2);
      p.key(tags);
      p.caption("rods by kind; panels shaded by their slope to the view");
      p.write_png(path);
    });
  }
}

//! E(T) of the panels and the histogram of rod lengths.
void add_quality_pictures(const FigureData& d, Jobs& jobs) {
  const Grid& g = d.grid;
  if (d.triangle_et.size() == g.triangles.size() && !g.triangles.empty())
    jobs.add("quality_et.png", "element quality E(T)", [&d, &g](const std::string& path) {
      ColourScale s{1.0, 1.3, false, "E(T), 1: ideal"};
      Picture p(W, H, {-35, 30, "element quality E(T)"}, g.xyz, true);
      p.surface(
          g.xyz, g.triangles, [&](size_t t) { return s.at(d.triangle_et[t]); }, {}, 1.0);
      p.legend(s);
      p.caption("E(T) of the stress-trajectory paper, eq. (6); colour clipped at 1.3");
      p.write_png(path);
    });
  jobs.add("rod_lengths.png", "rod lengths", [&d, &g](const std::string& path) {
    std::vector<double> lengths;
    for (const auto& r : g.rods) lengths.push_back((g.xyz[r[1]] - g.xyz[r[0]]).norm());
    histogram_png(lengths, d.h_min, d.h_max, "rod length [m]",
                  "rod lengths (target " + std::to_string(d.h).substr(0, 4) + " m)", path);
  });
}

//! The quadrilateral cells coloured by how far their corners are from right angles and by their
//! non-planarity; the other cells grey.
void add_cell_pictures(const FigureData& d, const RodIndex& index, Jobs& jobs) {
  const Grid& g = d.grid;
  if (g.polygons.empty() || d.cell_corner_off_deg.size() != g.polygons.size()) return;
  // Each panel triangle's cell: the triangles first (no quad), then each polygon's n - 2 ears.
  auto cell_value = [&g](const std::vector<double>& per_polygon) {
    std::vector<double> v(g.triangles.size(), std::nan(""));
    for (size_t q = 0; q < g.polygons.size(); ++q) v.insert(v.end(), g.polygons[q].size() - 2, per_polygon[q]);
    return v;
  };
  auto draw = [&d, &g, &index](const std::string& path, const std::string& title, const std::vector<double>& value,
                               const ColourScale& s, const std::string& caption) {
    Picture p(W, H, {-35, 30, title}, g.xyz, true);
    p.surface(
        g.xyz, d.panel_triangles,
        [&](size_t t) {
          return std::isnan(value[t]) ? Rgb{0.8, 0.8, 0.8} : s.at(value[t]);
        },
        [&index](int a, int b) -> std::optional<Rgb> {
          if (rod_of(index, a, b) < 0) return std::nullopt;
          return Rgb{0.2, 0.2, 0.2};
        },
        0.8);
    p.legend(s);
    p.caption(caption);
    p.write_png(path);
  };
  jobs.add("quad_angles.png", "quadrilateral cells by corner angle",
           [draw, value = cell_value(d.cell_corner_off_deg)](const std::string& path) {
             draw(path, "quadrilateral cells by corner angle", value, {0, 30, false, "|corner - 90| [deg]"},
                  "each quad's mean corner angle off 90 deg, its shape index (clipped at 30 deg); other cells grey");
           });
  std::vector<double> percent;
  for (double x : d.cell_non_planarity) percent.push_back(100 * x);
  const double top = std::max(0.1, percent.empty() ? 0.0 : *std::max_element(percent.begin(), percent.end()));
  jobs.add(
      "quad_planarity.png", "quadrilateral cells by non-planarity",
      [draw, top, value = cell_value(percent)](const std::string& path) {
        draw(path, "quadrilateral cells by non-planarity", value, {0, top, false, "non-planarity [%]"},
             "mean distance of a quad's corners to their best-fit plane, % of half its perimeter; other cells grey");
      });
}

//! The trajectories over the principal-force field of the shell analysis.
void add_field_picture(const FigureData& d, Jobs& jobs) {
  if (d.fe_force.empty()) return;
  jobs.add("trajectories.png", "trajectories over the principal-force field", [&d](const std::string& path) {
    ColourScale s{0, *std::max_element(d.fe_force.begin(), d.fe_force.end()), false, "max(|N1|, |N2|) [kN/m]"};
    Picture p(W, H, {-35, 30, "principal stress trajectories over the membrane force"}, d.fe_xyz, true);
    p.surface(
        d.fe_xyz, d.fe_triangles,
        [&](size_t t) {
          const auto& tri = d.fe_triangles[t];
          return s.at((d.fe_force[tri[0]] + d.fe_force[tri[1]] + d.fe_force[tri[2]]) / 3.0);
        },
        {}, 1.0);
    std::vector<std::array<Vec3, 2>> lines;
    for (const auto& c : d.trajectories)
      for (size_t i = 1; i < c.size(); ++i) lines.push_back({c[i - 1], c[i]});
    p.segments(lines, std::vector<Rgb>(lines.size(), Rgb{0.05, 0.05, 0.05}), 2.5);
    p.legend(s);
    p.caption(std::to_string(d.trajectories.size()) + " trajectories (black) on the shell analysis");
    p.write_png(path);
  });
}

//! The grid in 3D on a pale surface, each rod in the colour of its member.
void frame_picture(const FigureData& d, const RodIndex& index, const std::string& path, const std::string& title,
                   const std::function<Rgb(size_t)>& colour, const std::function<void(Picture&)>& legend) {
  const Grid& g = d.grid;
  Picture p(W, H, {-35, 30, title}, g.xyz, true);
  p.surface(
      g.xyz, d.panel_triangles,
      [](size_t) {
        return Rgb{0.95, 0.95, 0.95};
      },
      [&](int a, int b) -> std::optional<Rgb> {
        const long r = rod_of(index, a, b);
        if (r < 0) return std::nullopt;
        return colour(static_cast<size_t>(r));
      },
      2.0);
  legend(p);
  p.write_png(path);
}

//! The frame's rods by axial force, by utilisation and by section.
void add_frame_pictures(const FigureData& d, const RodIndex& index, Jobs& jobs) {
  const Grid& g = d.grid;
  if (d.rod_axial_kn.size() == g.rods.size() && !g.rods.empty())
    jobs.add("frame_axial.png", "rods by axial force", [&d, &index](const std::string& path) {
      auto [lo, hi] = std::minmax_element(d.rod_axial_kn.begin(), d.rod_axial_kn.end());
      ColourScale s{*lo, *hi, true, "N [kN], tension +"};
      frame_picture(
          d, index, path, "rods by axial force", [&](size_t r) { return s.at(d.rod_axial_kn[r]); },
          [&](Picture& p) { p.legend(s); });
    });
  if (d.rod_utilisation.size() == g.rods.size() && !g.rods.empty())
    jobs.add("frame_utilisation.png", "rods by utilisation", [&d, &index](const std::string& path) {
      double top = std::max(1.0, *std::max_element(d.rod_utilisation.begin(), d.rod_utilisation.end()));
      ColourScale s{0, top, false, "utilisation u"};
      frame_picture(
          d, index, path, "rods by utilisation", [&](size_t r) { return s.at(d.rod_utilisation[r]); },
          [&](Picture& p) { p.legend(s); });
    });
  if (d.rod_section.size() == g.rods.size() && !g.rods.empty())
    jobs.add("frame_sections.png", "rods by section", [&d, &index](const std::string& path) {
      // Sections in use, most used first, each its colour.
      std::map<int, int> used;
      for (int s : d.rod_section) ++used[s];
      std::vector<std::pair<int, int>> by_use(used.begin(), used.end());
      std::stable_sort(by_use.begin(), by_use.end(), [](auto a, auto b) { return a.second > b.second; });
      std::map<int, Rgb> colour;
      std::vector<std::pair<std::string, Rgb>> key;
      for (size_t k = 0; k < by_use.size(); ++k) {
        colour[by_use[k].first] = categorical(static_cast<int>(k));
        key.push_back({d.section_names.at(by_use[k].first) + " (" + std::to_string(by_use[k].second) + ")",
                       colour[by_use[k].first]});
      }
      frame_picture(
          d, index, path, "rods by section", [&](size_t r) { return colour.at(d.rod_section[r]); },
          [&](Picture& p) { p.key(key); });
    });
  if (d.combination_names.size() > 1 && d.rod_combination.size() == g.rods.size() && !g.rods.empty())
    jobs.add(
        "frame_combinations.png", "rods by the combination that governs them", [&d, &index](const std::string& path) {
          std::vector<int> count(d.combination_names.size(), 0);
          for (int c : d.rod_combination) ++count.at(c);
          std::vector<std::pair<std::string, Rgb>> key;
          for (size_t c = 0; c < count.size(); ++c)
            if (count[c] > 0)
              key.push_back(
                  {d.combination_names[c] + " (" + std::to_string(count[c]) + ")", categorical(static_cast<int>(c))});
          frame_picture(
              d, index, path, "rods by the combination that governs them",
              [&](size_t r) { return categorical(d.rod_combination[r]); }, [&](Picture& p) { p.key(key); });
        });
}

//! The lowest buckling mode drawn on the grid moved along it (largest offset a twentieth of the
//! grid's extent), rods coloured by how far the mode moves them; and the load path.
void add_stability_pictures(const FigureData& d, Jobs& jobs) {
  const Grid& g = d.grid;
  if (d.rod_mode.size() == g.rods.size() && !g.rods.empty())
    jobs.add("buckling_mode.png", "lowest buckling mode", [&d, &g](const std::string& path) {
      ColourScale s{0, 1, false, "mode translation"};
      std::vector<std::array<Vec3, 2>> lines;
      std::vector<Rgb> colours;
      std::vector<Vec3> bounds = g.xyz;
      const std::vector<std::vector<Vec3>> moved = mode_polylines(d);
      for (size_t r = 0; r < moved.size(); ++r)
        for (size_t k = 1; k < moved[r].size(); ++k) {
          lines.push_back({moved[r][k - 1], moved[r][k]});
          colours.push_back(s.at(0.5 * (d.rod_mode[r][k - 1].norm() + d.rod_mode[r][k].norm())));
          bounds.push_back(moved[r][k]);
        }
      Picture p(W, H, {-35, 30, "lowest buckling mode, lambda_cr " + number(d.buckling_factor)}, bounds, true);
      p.segments(lines, colours, 1.5);
      p.legend(s);
      p.caption("the grid moved along the mode (largest offset 5 % of its extent, not to the load's scale)");
      p.write_png(path);
    });
  if (d.load_path.size() >= 2)
    jobs.add("load_path.png", "load-displacement path", [&d](const std::string& path) {
      curve_png(d.load_path, d.limit_index, d.limit_target, "largest node displacement [m]", "load factor",
                "imperfect frame: load factor against displacement", path);
    });
}

}  // namespace

std::vector<std::vector<Vec3>> mode_polylines(const FigureData& d) {
  const Grid& g = d.grid;
  std::vector<std::vector<Vec3>> out;
  if (d.rod_mode.size() != g.rods.size() || g.xyz.empty()) return out;
  const double scale = 0.05 * bounding_box(g.xyz).diagonal();
  for (size_t r = 0; r < g.rods.size(); ++r) {
    const std::vector<Vec3>& phi = d.rod_mode[r];
    const Vec3 a = g.xyz[g.rods[r][0]], b = g.xyz[g.rods[r][1]];
    const int n = static_cast<int>(phi.size()) - 1;
    std::vector<Vec3> line;
    for (int k = 0; k <= n; ++k) line.push_back(a + (b - a) * (double(k) / n) + scale * phi[k]);
    out.push_back(std::move(line));
  }
  return out;
}

std::vector<Figure> write_figures(const FigureData& d, const std::string& dir) {
  const RodIndex index = rod_index(d.grid);
  Jobs jobs(dir);
  add_grid_pictures(d, index, jobs);
  add_quality_pictures(d, jobs);
  add_cell_pictures(d, index, jobs);
  add_field_picture(d, jobs);
  add_frame_pictures(d, index, jobs);
  add_stability_pictures(d, jobs);
  return jobs.run();
}

}  // namespace forcegrid
