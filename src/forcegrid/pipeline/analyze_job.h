#pragma once
// Shell pre-analysis of a project (seed 1, section 4.1): FE mesh of the face at h_fe (default h/2),
// supports and loads from the project, linear solve, membrane forces recovered at the nodes.
#include <filesystem>

#include <nlohmann/json.hpp>

#include "forcegrid/fem/shell_model.h"
#include "forcegrid/fem/stress_recovery.h"
#include "forcegrid/geometry/face.h"
#include "forcegrid/io/project_file.h"
#include "forcegrid/meshing/surface_mesher.h"

namespace forcegrid {

class StagedOutput;

struct Analysis {
  SurfaceMesh fe;                     //!< the FE mesh
  ShellModel model;                   //!< supports and combined loads applied
  ShellSolution solution;
  std::vector<NodalStress> nodal;     //!< #FE nodes
  nlohmann::json report;              //!< the "fem" section
};

//! h_fe: the project's [fem] size, or half the grid size (seed 1).
double fe_mesh_size(const Project& p);

//! Writes stress.vtu, stress.csv and fe_mesh.obj, and fills report's "fem" and "timings".
void write_analysis_files(const Analysis& a, const StagedOutput& out, nlohmann::json& report);

//! Boundary nodes of a grid chosen by sel (node_loop, node_edges: #nodes, as SurfaceMesh's);
//! InvalidInput naming sel if none is.
std::vector<int> select_boundary_nodes(const Grid& grid, const std::vector<int>& node_loop,
                                       const std::vector<std::array<int, 2>>& node_edges, const BoundarySelection& sel);
//! The same on the FE mesh.
std::vector<int> select_boundary_nodes(const SurfaceMesh& fe, const BoundarySelection& sel);

Analysis analyze(const Project& p, const Face& face, Progress& progress);

//! `forcegrid analyze`: analysis plus stress.vtu, stress.csv, fe_mesh.obj and report.json in out.
Analysis run_analyze_job(const Project& p, const std::filesystem::path& out, Progress& progress);

}  // namespace forcegrid
