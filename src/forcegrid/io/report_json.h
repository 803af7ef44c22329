#pragma once
// report.json sections (schema in docs/report-json.md).
#include <nlohmann/json.hpp>
#include <filesystem>

#include "forcegrid/geometry/face.h"
#include "forcegrid/meshing/quality.h"

namespace forcegrid {

//! The "grid" section: counts, rod lengths, E(T), angles, valence, areas.
nlohmann::json grid_section(const GridQuality& q, const QualityOptions& o);
//! The "surface" section: name, area, bounding box, loops.
nlohmann::json surface_section(const Face& face);
//! Writes j with two-space indentation and a final newline.
void write_json(const nlohmann::json& j, const std::filesystem::path& path);

}  // namespace forcegrid
