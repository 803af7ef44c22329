#pragma once
// Trajectory exports: CSV (curve, family, closed, x, y, z, u, v), OBJ polylines, VTU poly-lines.
#include <filesystem>
#include <vector>

#include "forcegrid/geometry/face.h"
#include "forcegrid/trajectories/on_surface.h"

namespace forcegrid {

void write_trajectories_csv(const Face& face, const std::vector<SurfaceCurve>& c, const std::filesystem::path& path);
void write_trajectories_obj(const std::vector<SurfaceCurve>& c, const std::filesystem::path& path);
void write_trajectories_vtu(const std::vector<SurfaceCurve>& c, const std::filesystem::path& path);
const char* family_name(Family f);

}  // namespace forcegrid
