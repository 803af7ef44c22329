#pragma once
// The St-Surmesh grid from one project (the stress-trajectory paper, §4-5): shell pre-analysis, principal stress
// trajectories, then the trajectory-guided advancing front and its optimisation; the grid measured
// for quality and for alignment with the principal directions. Behind `forcegrid grid`, `run` and
// `demo`.
#include <filesystem>
#include <optional>

#include "forcegrid/meshing/alignment.h"
#include "forcegrid/meshing/guided_mesher.h"
#include "forcegrid/meshing/quality.h"
#include "forcegrid/pipeline/frame_job.h"
#include "forcegrid/pipeline/trace_job.h"

namespace forcegrid {

struct GridRun {
  TraceRun trace;
  GuidedMesh guided;
  GridQuality quality;
  AlignmentStats alignment;
  std::optional<FrameRun> frame;  //!< when the run went on to the frame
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

//! Writes members.csv (with sections and forces) and frame.vtu of a frame run.
void write_frame_files(const Grid& grid, const FrameRun& frame, const class StagedOutput& out,
                       const std::string& prefix = "");

}  // namespace forcegrid
