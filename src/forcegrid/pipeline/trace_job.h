#pragma once
// `forcegrid trace`: shell analysis, then evenly spaced principal stress trajectories of the chosen
// family (n1, n2, dominant or both) carried onto the exact surface.
#include <filesystem>

#include "forcegrid/pipeline/analyze_job.h"
#include "forcegrid/trajectories/on_surface.h"

namespace forcegrid {

struct TraceRun {
  Analysis analysis;
  std::vector<SurfaceCurve> curves;
  nlohmann::json report;  //!< the "trajectories" section
};

TraceRun trace_project(const Project& p, const Face& face, Progress& progress);
//! Writes the analysis files and trajectories.csv/.obj/.vtu; fills report's "fem", "trajectories"
//! and their "timings".
void write_trace_files(const Face& face, const TraceRun& run, const StagedOutput& out, nlohmann::json& report);

TraceRun run_trace_job(const Project& p, const std::filesystem::path& out, Progress& progress);

}  // namespace forcegrid
