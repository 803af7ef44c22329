#pragma once
// The mesh job behind `forcegrid mesh` and (for now) `forcegrid demo`: load a surface, mesh it,
// measure the grid and write every grid output plus report.json, all or nothing.
#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "forcegrid/core/progress.h"
#include "forcegrid/geometry/face.h"
#include "forcegrid/meshing/coverage.h"
#include "forcegrid/meshing/quality.h"
#include "forcegrid/meshing/surface_mesher.h"

namespace forcegrid {

struct MeshJob {
  std::string surface = "builtin:sun-valley";  //!< path.step#k, builtin:NAME, ...
  MeshOptions mesh;
  std::filesystem::path out = "out";
};

struct MeshJobResult {
  SurfaceMesh mesh;
  GridQuality quality;
  nlohmann::json report;  //!< what was written to report.json
};

MeshJobResult run_mesh_job(const MeshJob& job, Progress& progress);

//! Writes grid.obj, grid.vtu, nodes.csv, members.csv, grid.dxf and grid.msh into a staging folder.
void write_grid_files(const Grid& grid, const class StagedOutput& out);

//! The checks of a grid against its face: its cover (area_ratio, chordal_deficit, gap_nodes:
//! meshing/coverage.h); warns where the grid does not cover the face as it should, or where rods
//! are shorter than half of h_min. off_surface: how far the grid's nodes were moved off the face on
//! purpose (planar quads) [m]; boundary nodes that far off its boundary are no gap. whose: what the
//! warnings call the grid.
Coverage check_grid(const Face& face, const Grid& grid, const QualityOptions& q, Progress& progress,
                    double off_surface = 0, const std::string& whose = "the grid");

//! Quality of any grid file (OBJ or MSH), judged with the same ruler as forcegrid's own grids; with
//! a principal-direction field (stress.csv), its alignment too.
nlohmann::json quality_report(const std::string& grid_path, const QualityOptions& options,
                              const std::string& field_path = "");

}  // namespace forcegrid
