#include "forcegrid/io/frame_writers.h"

#include <string>

#include "forcegrid/core/markup.h"
#include "forcegrid/io/text_file.h"

namespace forcegrid {

void write_frame_members_csv(const Grid& grid, const FrameModel& m, const MemberResults& r,
                             const std::filesystem::path& path) {
  TextFile out(path);
  std::fprintf(out.f,
               "id,node_a,node_b,length_m,tag,section,N_kn,My_knm,Mz_knm,T_knm,utilisation,governing,combination\n");
  for (size_t i = 0; i < m.members.size(); ++i) {
    const FrameMember& e = m.members[i];
    const MemberForces& f = r.forces.at(i);
    std::fprintf(out.f, "%zu,%d,%d,%s,%s,%s,%s,%s,%s,%s,%.4f,%s,%s\n", i, e.a, e.b,
                 Num((m.xyz[e.b] - m.xyz[e.a]).norm(), 9).c(), std::string(to_string(grid.rod_tags[i])).c_str(),
                 m.sections[e.section].name.c_str(), Num(f.N, 6).c(), Num(f.My_max, 6).c(), Num(f.Mz_max, 6).c(),
                 Num(f.T, 6).c(), r.utilisation.at(i), i < r.governing_term.size() ? r.governing_term[i].c_str() : "",
                 i < r.combination.size() ? r.combination[i].c_str() : "");
  }
}

void write_frame_vtu(const FrameModel& m, const MemberResults& r, const std::filesystem::path& path) {
  TextFile out(path);
  std::FILE* f = out.f;
  begin_vtu(f, static_cast<size_t>(m.node_count()), m.members.size());
  for (const auto& p : m.xyz) write_xyz(f, "", p, 17);
  begin_vtu_cells(f);
  for (const auto& e : m.members) std::fprintf(f, "%d %d\n", e.a, e.b);
  std::fprintf(f, "</DataArray>\n<DataArray type=\"Int32\" Name=\"offsets\" format=\"ascii\">\n");
  for (size_t i = 0; i < m.members.size(); ++i) std::fprintf(f, "%zu\n", 2 * (i + 1));
  std::fprintf(f, "</DataArray>\n<DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">\n");
  for (size_t i = 0; i < m.members.size(); ++i) std::fprintf(f, "3\n");
  std::fprintf(f, "</DataArray>\n</Cells>\n<PointData Vectors=\"displacement\">\n");
  std::fprintf(f, "<DataArray type=\"Float64\" Name=\"displacement\" NumberOfComponents=\"3\" format=\"ascii\">\n");
  for (int i = 0; i < m.node_count(); ++i) write_xyz(f, "", r.displacement.segment<3>(6 * i), 9);
  std::fprintf(f, "</DataArray>\n</PointData>\n<CellData Scalars=\"utilisation\">\n");
  auto column = [&](const std::string& name, auto value) {
    std::fprintf(f, "<DataArray type=\"Float64\" Name=\"%s\" format=\"ascii\">\n", markup_escape(name).c_str());
    for (size_t i = 0; i < m.members.size(); ++i) std::fprintf(f, "%s\n", Num(value(i), 6).c());
    std::fprintf(f, "</DataArray>\n");
  };
  column("utilisation", [&](size_t i) { return r.utilisation[i]; });
  column("N_kn", [&](size_t i) { return r.forces[i].N; });
  column("My_knm", [&](size_t i) { return r.forces[i].My_max; });
  column("Mz_knm", [&](size_t i) { return r.forces[i].Mz_max; });
  if (r.by_combination.size() > 1) {
    column("combination", [&](size_t i) {
      for (size_t c = 0; c < r.by_combination.size(); ++c)
        if (i < r.combination.size() && r.by_combination[c].first == r.combination[i]) return double(c);
      return -1.0;
    });
    for (const auto& [name, u] : r.by_combination) column("u " + name, [&](size_t i) { return u[i]; });
  }
  column("section_width_mm", [&](size_t i) { return 1e3 * m.sections[m.members[i].section].b; });
  column("section_height_mm", [&](size_t i) { return 1e3 * m.sections[m.members[i].section].h; });
  std::fprintf(f, "</CellData>\n</Piece>\n</UnstructuredGrid>\n</VTKFile>\n");
}

}  // namespace forcegrid
