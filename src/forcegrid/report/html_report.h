#pragma once
// report.html: one self-contained file (opens from disk, no network) with the pictures, the quality,
// frame and comparison tables of report.json, and an interactive 3D viewer (three.js, bundled) with
// layers for the surface, the FE stress field, the trajectories and the rods by kind, axial force
// or utilisation; orbit, zoom, layer toggles, a legend.
//
// For tests and scripts the page reports on its <body>: data-rods (rods in the scene), data-drawn
// ("yes" after the first frame), data-nonblank (share of sampled canvas pixels that are not the
// background) and data-visible (the visible layers). The FE field starts hidden (it lies on the
// grid's surface); a URL hash "#hide=trajectories,surface&show=fe&rods=force" sets layers and the
// rod colouring at load.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "forcegrid/report/figures.h"

namespace forcegrid {

//! figures: the PNGs (in dir) to embed; report: the run's report.json.
void write_html_report(const FigureData& data, const std::vector<Figure>& figures, const std::string& dir,
                       const nlohmann::json& report, const std::string& path);

}  // namespace forcegrid
