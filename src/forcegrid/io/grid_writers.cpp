#include "forcegrid/io/grid_writers.h"

#include <cstdio>
#include <fstream>
#include <memory>

#include "forcegrid/io/text_file.h"

namespace forcegrid {
namespace {

double rod_length(const Grid& g, size_t i) { return (g.xyz[g.rods[i][1]] - g.xyz[g.rods[i][0]]).norm(); }

}  // namespace

void write_obj(const Grid& grid, const std::filesystem::path& path) {
  TextFile out(path);
  std::fprintf(out.f, "# forcegrid grid: %d nodes, %zu triangles, %zu polygons, %zu rods\n", grid.node_count(),
               grid.triangles.size(), grid.polygons.size(), grid.rods.size());
  for (const auto& p : grid.xyz) write_xyz(out.f, "v ", p, 17);
  for (const auto& t : grid.triangles) std::fprintf(out.f, "f %d %d %d\n", t[0] + 1, t[1] + 1, t[2] + 1);
  for (const auto& p : grid.polygons) {
    std::fprintf(out.f, "f");
    for (int v : p) std::fprintf(out.f, " %d", v + 1);
    std::fprintf(out.f, "\n");
  }
  for (const auto& r : grid.rods) std::fprintf(out.f, "l %d %d\n", r[0] + 1, r[1] + 1);
}

void write_vtu(const Grid& grid, const std::filesystem::path& path) {
  TextFile out(path);
  std::FILE* f = out.f;
  const size_t panels = grid.triangles.size() + grid.polygons.size();
  const size_t cells = panels + grid.rods.size();
  begin_vtu(f, static_cast<size_t>(grid.node_count()), cells);
  for (const auto& p : grid.xyz) write_xyz(f, "", p, 17);
  begin_vtu_cells(f);
  for (const auto& t : grid.triangles) std::fprintf(f, "%d %d %d\n", t[0], t[1], t[2]);
  for (const auto& p : grid.polygons) {
    for (int v : p) std::fprintf(f, "%d ", v);
    std::fprintf(f, "\n");
  }
  for (const auto& r : grid.rods) std::fprintf(f, "%d %d\n", r[0], r[1]);
  std::fprintf(f, "</DataArray>\n<DataArray type=\"Int32\" Name=\"offsets\" format=\"ascii\">\n");
  long offset = 0;
  for (size_t i = 0; i < grid.triangles.size(); ++i) std::fprintf(f, "%ld\n", offset += 3);
  for (const auto& p : grid.polygons) std::fprintf(f, "%ld\n", offset += static_cast<long>(p.size()));
  for (size_t i = 0; i < grid.rods.size(); ++i) std::fprintf(f, "%ld\n", offset += 2);
  std::fprintf(f, "</DataArray>\n<DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">\n");
  for (size_t i = 0; i < grid.triangles.size(); ++i) std::fprintf(f, "5\n");
  for (const auto& p : grid.polygons) std::fprintf(f, "%d\n", p.size() == 4 ? 9 : 7);  // VTK_QUAD, VTK_POLYGON
  for (size_t i = 0; i < grid.rods.size(); ++i) std::fprintf(f, "3\n");
  std::fprintf(f, "</DataArray>\n</Cells>\n<CellData Scalars=\"kind\">\n");
  std::fprintf(f, "<DataArray type=\"Int32\" Name=\"kind\" format=\"ascii\">\n");
  for (size_t i = 0; i < panels; ++i) std::fprintf(f, "0\n");
  for (size_t i = 0; i < grid.rods.size(); ++i) std::fprintf(f, "1\n");
  std::fprintf(f, "</DataArray>\n<DataArray type=\"Int32\" Name=\"tag\" format=\"ascii\">\n");
  for (size_t i = 0; i < panels; ++i) std::fprintf(f, "-1\n");
  for (size_t i = 0; i < grid.rods.size(); ++i) std::fprintf(f, "%d\n", static_cast<int>(grid.rod_tags[i]));
  std::fprintf(f, "</DataArray>\n<DataArray type=\"Float64\" Name=\"length_m\" format=\"ascii\">\n");
  for (size_t i = 0; i < panels; ++i) std::fprintf(f, "0\n");
  for (size_t i = 0; i < grid.rods.size(); ++i) std::fprintf(f, "%s\n", Num(rod_length(grid, i), 9).c());
  std::fprintf(
      f, "</DataArray>\n</CellData>\n<PointData>\n<DataArray type=\"Int32\" Name=\"valence\" format=\"ascii\">\n");
  for (int v : node_valence(grid)) std::fprintf(f, "%d\n", v);
  std::fprintf(f, "</DataArray>\n</PointData>\n</Piece>\n</UnstructuredGrid>\n</VTKFile>\n");
}

void write_nodes_csv(const Grid& grid, const std::filesystem::path& path) {
  TextFile out(path);
  std::vector<int> valence = node_valence(grid);
  std::vector<std::uint8_t> boundary = boundary_nodes(grid);
  std::fprintf(out.f, "id,x,y,z,u,v,boundary,valence\n");
  for (int i = 0; i < grid.node_count(); ++i) {
    const Vec3& p = grid.xyz[i];
    Vec2 uv = i < static_cast<int>(grid.uv.size()) ? grid.uv[i] : Vec2(NAN, NAN);
    std::fprintf(out.f, "%d,%s,%s,%s,%s,%s,%d,%d\n", i, Num(p.x(), 12).c(), Num(p.y(), 12).c(), Num(p.z(), 12).c(),
                 Num(uv.x(), 12).c(), Num(uv.y(), 12).c(), boundary[i], valence[i]);
  }
}

void write_members_csv(const Grid& grid, const std::filesystem::path& path) {
  TextFile out(path);
  std::fprintf(out.f, "id,node_a,node_b,length_m,tag\n");
  for (size_t i = 0; i < grid.rods.size(); ++i)
    std::fprintf(out.f, "%zu,%d,%d,%s,%s\n", i, grid.rods[i][0], grid.rods[i][1], Num(rod_length(grid, i), 9).c(),
                 std::string(to_string(grid.rod_tags[i])).c_str());
}

void write_dxf(const Grid& grid, const std::filesystem::path& path) {
  TextFile out(path);
  std::FILE* f = out.f;
  std::fprintf(f, "0\nSECTION\n2\nENTITIES\n");
  for (size_t i = 0; i < grid.rods.size(); ++i) {
    const Vec3 &a = grid.xyz[grid.rods[i][0]], &b = grid.xyz[grid.rods[i][1]];
    std::string layer = "RODS_" + std::string(to_string(grid.rod_tags[i]));
    std::fprintf(f, "0\nLINE\n8\n%s\n10\n%s\n20\n%s\n30\n%s\n11\n%s\n21\n%s\n31\n%s\n", layer.c_str(),
                 Num(a.x(), 12).c(), Num(a.y(), 12).c(), Num(a.z(), 12).c(), Num(b.x(), 12).c(), Num(b.y(), 12).c(),
                 Num(b.z(), 12).c());
  }
  // 3DFACE has 3 or 4 corners: quads as they are, other panels as fans of triangles.
  std::vector<std::vector<int>> faces;
  for (const auto& t : grid.triangles) faces.push_back({t[0], t[1], t[2]});
  for (const auto& p : grid.polygons) {
    if (p.size() == 4)
      faces.push_back(p);
    else
      for (size_t k = 1; k + 1 < p.size(); ++k) faces.push_back({p[0], p[k], p[k + 1]});
  }
  for (const auto& face : faces) {
    std::fprintf(f, "0\n3DFACE\n8\nPANELS\n");
    for (int k = 0; k < 4; ++k) {
      const Vec3& p = grid.xyz[face[std::min<size_t>(k, face.size() - 1)]];
      std::fprintf(f, "%d\n%s\n%d\n%s\n%d\n%s\n", 10 + k, Num(p.x(), 12).c(), 20 + k, Num(p.y(), 12).c(), 30 + k,
                   Num(p.z(), 12).c());
    }
  }
  std::fprintf(f, "0\nENDSEC\n0\nEOF\n");
}

void write_msh(const Grid& grid, const std::filesystem::path& path) {
  TextFile out(path);
  std::FILE* f = out.f;
  std::fprintf(f, "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n%d\n", grid.node_count());
  for (int i = 0; i < grid.node_count(); ++i)
    std::fprintf(f, "%d %s %s %s\n", i + 1, Num(grid.xyz[i].x(), 17).c(), Num(grid.xyz[i].y(), 17).c(),
                 Num(grid.xyz[i].z(), 17).c());
  // Triangles (type 2), quadrangles (type 3); other polygons as fans of triangles.
  std::vector<std::array<int, 3>> triangles = grid.triangles;
  std::vector<const std::vector<int>*> quads;
  for (const auto& p : grid.polygons) {
    if (p.size() == 4)
      quads.push_back(&p);
    else
      for (size_t k = 1; k + 1 < p.size(); ++k) triangles.push_back({p[0], p[k], p[k + 1]});
  }
  std::fprintf(f, "$EndNodes\n$Elements\n%zu\n", triangles.size() + quads.size());
  size_t id = 0;
  for (const auto& t : triangles) std::fprintf(f, "%zu 2 2 1 1 %d %d %d\n", ++id, t[0] + 1, t[1] + 1, t[2] + 1);
  for (const auto* q : quads)
    std::fprintf(f, "%zu 3 2 1 1 %d %d %d %d\n", ++id, (*q)[0] + 1, (*q)[1] + 1, (*q)[2] + 1, (*q)[3] + 1);
  std::fprintf(f, "$EndElements\n");
}

}  // namespace forcegrid
