#include "forcegrid/io/trajectory_writers.h"

#include <cstdio>

#include "forcegrid/io/text_file.h"

namespace forcegrid {
const char* family_name(Family f) { return f == Family::n1 ? "n1" : f == Family::n2 ? "n2" : "dominant"; }

void write_trajectories_csv(const Face& face, const std::vector<SurfaceCurve>& curves,
                            const std::filesystem::path& path) {
  TextFile out(path);
  std::fprintf(out.f, "curve,family,closed,x,y,z,u,v\n");
  for (size_t c = 0; c < curves.size(); ++c)
    for (size_t i = 0; i < curves[c].xyz.size(); ++i) {
      const Vec3& p = curves[c].xyz[i];
      Vec2 uv = face.wrap(curves[c].uv[i]);
      std::fprintf(out.f, "%zu,%s,%d,%s,%s,%s,%s,%s\n", c, family_name(curves[c].family), curves[c].closed ? 1 : 0,
                   Num(p.x(), 9).c(), Num(p.y(), 9).c(), Num(p.z(), 9).c(), Num(uv.x(), 12).c(), Num(uv.y(), 12).c());
    }
}

void write_trajectories_obj(const std::vector<SurfaceCurve>& curves, const std::filesystem::path& path) {
  TextFile out(path);
  std::fprintf(out.f, "# forcegrid stress trajectories: %zu curves\n", curves.size());
  for (const auto& c : curves)
    for (const auto& p : c.xyz) write_xyz(out.f, "v ", p, 12);
  size_t base = 1;
  for (const auto& c : curves) {
    std::fprintf(out.f, "l");
    for (size_t i = 0; i < c.xyz.size(); ++i) std::fprintf(out.f, " %zu", base + i);
    std::fprintf(out.f, "\n");
    base += c.xyz.size();
  }
}

void write_trajectories_vtu(const std::vector<SurfaceCurve>& curves, const std::filesystem::path& path) {
  TextFile out(path);
  std::FILE* f = out.f;
  size_t points = 0;
  for (const auto& c : curves) points += c.xyz.size();
  begin_vtu(f, points, curves.size());
  for (const auto& c : curves)
    for (const auto& p : c.xyz) write_xyz(f, "", p, 12);
  begin_vtu_cells(f);
  for (size_t i = 0; i < points; ++i) std::fprintf(f, "%zu\n", i);
  std::fprintf(f, "</DataArray>\n<DataArray type=\"Int32\" Name=\"offsets\" format=\"ascii\">\n");
  size_t offset = 0;
  for (const auto& c : curves) std::fprintf(f, "%zu\n", offset += c.xyz.size());
  std::fprintf(f, "</DataArray>\n<DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">\n");
  for (size_t i = 0; i < curves.size(); ++i) std::fprintf(f, "4\n");
  std::fprintf(f, "</DataArray>\n</Cells>\n<CellData>\n<DataArray type=\"Int32\" Name=\"closed\" format=\"ascii\">\n");
  for (const auto& c : curves) std::fprintf(f, "%d\n", c.closed ? 1 : 0);
  std::fprintf(f, "</DataArray>\n<DataArray type=\"Int32\" Name=\"family\" format=\"ascii\">\n");
  for (const auto& c : curves) std::fprintf(f, "%d\n", static_cast<int>(c.family));
  std::fprintf(f, "</DataArray>\n</CellData>\n</Piece>\n</UnstructuredGrid>\n</VTKFile>\n");
}

}  // namespace forcegrid
