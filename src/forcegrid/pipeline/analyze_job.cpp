#include "forcegrid/pipeline/analyze_job.h"

#include <chrono>
#include <set>

#include "forcegrid/core/errors.h"
#include "forcegrid/fem/loads.h"
#include "forcegrid/io/cad_files.h"
#include "forcegrid/io/grid_writers.h"
#include "forcegrid/io/output_dir.h"
#include "forcegrid/io/report_json.h"
#include "forcegrid/io/stress_writers.h"

namespace forcegrid {

double fe_mesh_size(const Project& p) { return p.fe_size > 0 ? p.fe_size : 0.5 * p.grid.h; }

void write_analysis_files(const Analysis& a, const StagedOutput& out, nlohmann::json& report) {
  write_stress_vtu(a.fe.grid, a.nodal, a.solution.u, out.path("stress.vtu"), &a.solution.elements);
  write_stress_csv(a.fe.grid, a.nodal, out.path("stress.csv"));
  write_obj(a.fe.grid, out.path("fe_mesh.obj"));
  report["fem"] = a.report;
  report["timings"]["mesh_s"] = a.report["mesh_s"];
  report["timings"]["assemble_s"] = a.report["assemble_s"];
  report["timings"]["solve_s"] = a.report["solve_s"];
}

std::vector<int> select_boundary_nodes(const Grid& grid, const std::vector<int>& node_loop,
                                       const std::vector<std::array<int, 2>>& node_edges, const BoundarySelection& sel) {
  std::vector<std::uint8_t> on_boundary = boundary_nodes(grid);
  std::vector<int> out;
  for (int i = 0; i < grid.node_count(); ++i) {
    if (!on_boundary[i]) continue;
    bool chosen = false;
    if (sel.where) chosen |= (*sel.where)(grid.xyz[i]);
    for (int l : sel.loops) chosen |= node_loop[i] == l;
    for (int e : sel.edges) chosen |= node_edges[i][0] == e || node_edges[i][1] == e;
    if (chosen) out.push_back(i);
  }
  if (out.empty()) throw InvalidInput(sel.describe + ": selects no boundary node of the surface");
  return out;
}

std::vector<int> select_boundary_nodes(const SurfaceMesh& fe, const BoundarySelection& sel) {
  return select_boundary_nodes(fe.grid, fe.node_loop, fe.node_edges, sel);
}

Analysis analyze(const Project& p, const Face& face, Progress& progress) {
  using clock = std::chrono::steady_clock;
  auto seconds = [](clock::time_point t0) { return std::chrono::duration<double>(clock::now() - t0).count(); };
  Analysis a;
  auto t0 = clock::now();
  MeshOptions mo;
  const double h = fe_mesh_size(p);
  mo.size = {h, 0.75 * h, 1.5 * h, {}};
  a.fe = mesh_surface(face, mo, progress);
  const double mesh_s = seconds(t0);

  ShellModel& m = a.model;
  m.resize(a.fe.grid.node_count());
  m.xyz = a.fe.grid.xyz;
  m.triangles = a.fe.grid.triangles;
  m.section = p.material;

  // Supports.
  std::vector<Vec3> normal(m.node_count(), Vec3::Zero());
  for (const auto& t : m.triangles) {
    Vec3 n = (m.xyz[t[1]] - m.xyz[t[0]]).cross(m.xyz[t[2]] - m.xyz[t[0]]);
    for (int k : t) normal[k] += n;
  }
  for (const auto& s : p.supports) {
    for (int node : select_boundary_nodes(a.fe, s.select)) {
      if (!s.dofs.empty()) {
        static const std::map<std::string, Dof> by_name{{"ux", ux}, {"uy", uy}, {"uz", uz},
                                                         {"rx", rx}, {"ry", ry}, {"rz", rz}};
        for (const auto& d : s.dofs) m.fix(node, by_name.at(d));
      } else if (s.type == "roller") {
        // Normal to the exact surface (the mesh's averaged normal would leave a spurious restraint).
        Vec3 n = face.normal(a.fe.grid.uv[node]);
        m.skew.push_back({node, n.squaredNorm() > 0 ? n : Vec3(normal[node].normalized())});
      } else {
        for (int d = 0; d < (s.type == "fixed" ? 6 : 3); ++d) m.fix(node, Dof(d));
      }
    }
  }

  // Loads, combined with their factors.
  Vec3 centroid = Vec3::Zero();
  for (const auto& x : m.xyz) centroid += x;
  centroid /= std::max(1, m.node_count());
  nlohmann::json cases = nlohmann::json::array();
  for (const auto& l : p.loads) {
    double factor = p.combination.count(l.name) ? p.combination.at(l.name) : (p.combination.empty() ? 1.0 : 0.0);
    Eigen::VectorXd f = Eigen::VectorXd::Zero(6 * m.node_count());
    if (l.type == "self_weight") add_self_weight(m, l.value, f);
    else if (l.type == "snow") add_snow(m, l.value, f);
    else if (l.type == "wind") add_wind(m, l.value, l.direction, f);
    else if (l.type == "point") {
      int best = 0;
      for (int i = 1; i < m.node_count(); ++i)
        if ((m.xyz[i] - l.point).norm() < (m.xyz[best] - l.point).norm()) best = i;
      f.segment<3>(6 * best) += l.vector;
    } else if (l.type == "line") {
      std::vector<int> nodes = select_boundary_nodes(a.fe, l.select);
      std::set<int> chosen(nodes.begin(), nodes.end());
      std::vector<std::array<int, 2>> edges;
      for (size_t r = 0; r < a.fe.grid.rods.size(); ++r)
        if (a.fe.grid.rod_tags[r] == RodTag::boundary && chosen.count(a.fe.grid.rods[r][0]) &&
            chosen.count(a.fe.grid.rods[r][1]))
          edges.push_back(a.fe.grid.rods[r]);
      add_line_load(m, edges, l.vector, l.radial, centroid, f);
    }
    m.load += factor * f;
    Vec3 total = Vec3::Zero();
    for (int i = 0; i < m.node_count(); ++i) total += f.segment<3>(6 * i);
    cases.push_back({{"name", l.name}, {"type", l.type}, {"factor", factor},
                     {"resultant_kn", {total.x(), total.y(), total.z()}}});
  }

  progress.begin("shell analysis");
  a.solution = solve_shell(m);
  a.nodal = nodal_stress(m, a.solution);
  progress.end();

  double umax = 0, n1 = -1e300, n2 = 1e300;
  int isotropic = 0;
  for (int i = 0; i < m.node_count(); ++i) {
    umax = std::max(umax, a.solution.u.segment<3>(6 * i).norm());
    n1 = std::max(n1, a.nodal[i].N1);
    n2 = std::min(n2, a.nodal[i].N2);
    isotropic += a.nodal[i].isotropic;
  }
  a.report = {{"dofs", a.solution.dofs},
              {"elements", m.triangles.size()},
              {"nodes", m.node_count()},
              {"fe_size_m", h},
              {"element", "flat triangle: Allman drilling membrane + DKT bending"},
              {"max_displacement_m", umax},
              {"n1_max", n1},
              {"n2_min", n2},
              {"isotropic_nodes", isotropic},
              {"load_cases", cases},
              {"mesh_s", mesh_s},
              {"assemble_s", a.solution.assemble_s},
              {"solve_s", a.solution.solve_s}};
  return a;
}

Analysis run_analyze_job(const Project& p, const std::filesystem::path& out_dir, Progress& progress) {
  Face face = load_surface(p.surface);
  check_size(face, p.grid);
  StagedOutput out(out_dir);
  Analysis a = analyze(p, face, progress);
  nlohmann::json report;
  report["surface"] = surface_section(face);
  write_analysis_files(a, out, report);
  write_json(report, out.path("report.json"));
  out.commit();
  return a;
}

}  // namespace forcegrid
