#include "forcegrid/io/stress_writers.h"

#include <cstdio>

#include "forcegrid/io/text_file.h"

namespace forcegrid {
void write_stress_vtu(const Grid& g, const std::vector<NodalStress>& s, const Eigen::VectorXd& u,
                      const std::filesystem::path& path, const std::vector<ShellResultants>* elements) {
  TextFile out(path);
  std::FILE* f = out.f;
  begin_vtu(f, static_cast<size_t>(g.node_count()), g.triangles.size());
  for (const auto& p : g.xyz) write_xyz(f, "", p, 12);
  begin_vtu_cells(f);
  for (const auto& t : g.triangles) std::fprintf(f, "%d %d %d\n", t[0], t[1], t[2]);
  std::fprintf(f, "</DataArray>\n<DataArray type=\"Int32\" Name=\"offsets\" format=\"ascii\">\n");
  for (size_t i = 0; i < g.triangles.size(); ++i) std::fprintf(f, "%zu\n", 3 * (i + 1));
  std::fprintf(f, "</DataArray>\n<DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">\n");
  for (size_t i = 0; i < g.triangles.size(); ++i) std::fprintf(f, "5\n");
  std::fprintf(f, "</DataArray>\n</Cells>\n<PointData Scalars=\"N1\" Vectors=\"d1\">\n");
  auto scalar = [&](const char* name, auto get) {
    std::fprintf(f, "<DataArray type=\"Float64\" Name=\"%s\" format=\"ascii\">\n", name);
    for (const auto& n : s) std::fprintf(f, "%s\n", Num(double(get(n)), 9).c());
    std::fprintf(f, "</DataArray>\n");
  };
  auto vector = [&](const char* name, auto get) {
    std::fprintf(f, "<DataArray type=\"Float64\" Name=\"%s\" NumberOfComponents=\"3\" format=\"ascii\">\n", name);
    for (size_t i = 0; i < s.size(); ++i) {
      write_xyz(f, "", get(i), 9);
    }
    std::fprintf(f, "</DataArray>\n");
  };
  scalar("N1", [](const NodalStress& n) { return n.N1; });
  scalar("N2", [](const NodalStress& n) { return n.N2; });
  scalar("isotropic", [](const NodalStress& n) { return n.isotropic ? 1.0 : 0.0; });
  vector("d1", [&](size_t i) { return s[i].d1; });
  vector("d2", [&](size_t i) { return s[i].d2; });
  vector("displacement", [&](size_t i) { return Vec3(u.segment<3>(6 * i)); });
  std::fprintf(f, "</PointData>\n");
  if (elements && elements->size() == g.triangles.size()) {
    std::fprintf(f, "<CellData>\n");
    for (const char* name : {"N_local", "M_local"}) {
      std::fprintf(f, "<DataArray type=\"Float64\" Name=\"%s\" NumberOfComponents=\"3\" format=\"ascii\">\n", name);
      for (const auto& e : *elements) {
        const Eigen::Vector3d& v = name[0] == 'N' ? e.N : e.M;
        write_xyz(f, "", v, 9);
      }
      std::fprintf(f, "</DataArray>\n");
    }
    std::fprintf(f, "</CellData>\n");
  }
  std::fprintf(f, "</Piece>\n</UnstructuredGrid>\n</VTKFile>\n");
}

void write_stress_csv(const Grid& g, const std::vector<NodalStress>& s, const std::filesystem::path& path) {
  TextFile out(path);
  std::fprintf(out.f, "x,y,z,u,v,N1,N2,d1x,d1y,d1z,d2x,d2y,d2z,isotropic\n");
  for (int i = 0; i < g.node_count(); ++i) {
    const Vec3& p = g.xyz[i];
    Vec2 uv = i < int(g.uv.size()) ? g.uv[i] : Vec2(NAN, NAN);
    const NodalStress& n = s[i];
    std::fprintf(out.f, "%s,%s,%s,%s,%s,%s,%s,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%d\n", Num(p.x(), 9).c(), Num(p.y(), 9).c(),
                 Num(p.z(), 9).c(), Num(uv.x(), 9).c(), Num(uv.y(), 9).c(), Num(n.N1, 9).c(), Num(n.N2, 9).c(),
                 n.d1.x(), n.d1.y(), n.d1.z(), n.d2.x(), n.d2.y(), n.d2.z(), n.isotropic ? 1 : 0);
  }
}

}  // namespace forcegrid
