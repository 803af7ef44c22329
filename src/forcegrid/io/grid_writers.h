#pragma once
// Grid exports: OBJ (v, f, l), VTU (ParaView), CSV node and member tables, DXF (CAD), Gmsh MSH 2.2.
#include <filesystem>

#include "forcegrid/core/grid.h"

namespace forcegrid {

void write_obj(const Grid& grid, const std::filesystem::path& path);
//! Triangles and rods as cells; cell data: kind (0 panel, 1 rod), tag, length_m; point data: valence.
void write_vtu(const Grid& grid, const std::filesystem::path& path);
//! id, x, y, z, u, v, boundary, valence
void write_nodes_csv(const Grid& grid, const std::filesystem::path& path);
//! id, node_a, node_b, length_m, tag
void write_members_csv(const Grid& grid, const std::filesystem::path& path);
//! R12 ASCII DXF: rods as LINE on layer RODS_<tag>, panels as 3DFACE on layer PANELS.
void write_dxf(const Grid& grid, const std::filesystem::path& path);
//! Gmsh MSH 2.2 ASCII: nodes and triangles.
void write_msh(const Grid& grid, const std::filesystem::path& path);

}  // namespace forcegrid
