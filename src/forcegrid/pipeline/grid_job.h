#pragma once
// The St-Surmesh grid from one project (the stress-trajectory paper, §4-5): shell pre-analysis, principal stress
// trajectories, then the trajectory-guided advancing front and its optimisation; the grid measured
// for quality and for alignment with the principal directions. Behind `forcegrid grid`, `run` and
// `demo`.
#include <filesystem>
#include <map>
#include <optional>

#include "forcegrid/meshing/alignment.h"
#include "forcegrid/meshing/coverage.h"
#include "forcegrid/meshing/guided_mesher.h"
#include "forcegrid/meshing/quality.h"
#include "forcegrid/pipeline/frame_job.h"
#include "forcegrid/pipeline/trace_job.h"

namespace forcegrid {

//! The principal layout's own figures: its cells by sides (counted before the braces are taken out;
//! brace = "none": the panels), the cells too wide for a brace that a node inside closes, and the
//! triangles that fill the rest.
struct NetFigures {
  double cell_m = 0;
  Bracing brace = Bracing::diagonal;
  std::map<int, int> cells_by_sides;
  int four_corner_cells = 0;  //!< cells whose outline turns at four of its nodes (cell_corners)
  int centred_cells = 0;
  int fill_triangles = 0;
};

struct GridRun {
  TraceRun trace;
  GuidedMesh guided;
  GridQuality quality;
  AlignmentStats alignment;
  Coverage coverage;              //!< the grid's cover of the face
  std::optional<NetFigures> net;  //!< the principal layout's net, when it made one
  std::optional<FrameRun> frame;  //!< when the run went on to the frame
  double total_s = 0;             //!< the whole job (run_grid_job)
  nlohmann::json report;          //!< the whole report.json
};

//! The principal directions at the FE nodes of an analysis.
PrincipalDirections principal_directions(const Analysis& a);

//! The trajectories as guide curves for the front.
std::vector<GuideCurve> guide_curves(const std::vector<SurfaceCurve>& curves);

//! Analysis, trajectories and guided grid; fills everything but the timings of loading and writing.
GridRun grid_project(const Project& p, const Face& face, Progress& progress);
//! The same on an analysis already made of p on face (the layouts of `compare` share one).
GridRun grid_project(const Project& p, const Face& face, Analysis analysis, Progress& progress);

//! Writes the analysis, trajectory and grid outputs and report.json into out, all or nothing; with
//! with_frame (`forcegrid run`), the frame analysis and sizing too (members.csv with sections and
//! forces, frame.vtu).
GridRun run_grid_job(const Project& p, const std::filesystem::path& out, Progress& progress, bool with_frame);

//! Writes members.csv (with sections and forces) and frame.vtu of a frame run of p, and the exports
//! p asks for (frame.inp, grid.3dm).
void write_frame_files(const Project& p, const Grid& grid, const FrameRun& frame, const class StagedOutput& out,
                       const std::string& prefix = "");

}  // namespace forcegrid
