// Independent peer for the frame: CalculiX (ccx, B32 beams of solid round bars, expanded by ccx
// into solid elements; a circle's torsion constant is Iy + Iz, the same J as ours) on a non-planar
// frame of three members under forces and a moment. Joint displacements agree within 2 % of the
// largest (ccx's solid expansion adds shear deformation: 0.9 % on a cantilever L-frame).
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "forcegrid/frame/frame_model.h"

namespace forcegrid {
namespace {

namespace fs = std::filesystem;

TEST(FrameCalculix, SpaceFrameOfRoundBarsAgreesWithCcx) {
  // Weaver's geometry in metres: joints 1 (0,3,0), 2 (6,3,0), 3 (0,0,0) and 4 (9,0,3) clamped.
  const std::vector<Vec3> joint{{0, 3, 0}, {6, 3, 0}, {0, 0, 0}, {9, 0, 3}};
  const std::vector<std::array<int, 2>> bars{{2, 0}, {0, 1}, {1, 3}};
  const int n = 10;  // beam elements per member
  const Section bar = solid_round(0.08);
  // Nodes: joints first, then 2n - 1 inner (quadratic) points per member.
  std::vector<Vec3> xyz = joint;
  std::vector<std::vector<int>> along;  // per member: its 2n + 1 nodes
  for (auto [a, b] : bars) {
    std::vector<int> ids{a};
    for (int k = 1; k < 2 * n; ++k) {
      ids.push_back(static_cast<int>(xyz.size()));
      xyz.push_back(joint[a] + (joint[b] - joint[a]) * (k / (2.0 * n)));
    }
    ids.push_back(b);
    along.push_back(ids);
  }
  const Vec3 F1(2.0, 0.0, -1.5), F2(0.0, -1.0, -2.0);
  const double M2z = -1.2;

  // forcegrid: two-node beams between consecutive nodes.
  FrameModel m(static_cast<int>(xyz.size()));
  m.xyz = xyz;
  m.sections = {bar};
  for (const auto& ids : along)
    for (size_t k = 0; k + 1 < ids.size(); ++k)
      m.members.push_back({ids[k], ids[k + 1], 0, Vec3::UnitZ(), Vec3::Zero()});
  for (int j : {2, 3})
    for (int d = 0; d < 6; ++d) m.fixed[6 * j + d] = 1;
  m.load.segment<3>(0) = F1;
  m.load.segment<3>(6) = F2;
  m.load(6 + 5) = M2z;
  FrameSolution ours = solve_frame(m);

  // CalculiX.
  fs::path dir = fs::path(::testing::TempDir()) / ("ccx_frame_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  {
    std::ofstream inp(dir / "job.inp");
    inp.precision(12);
    inp << "*NODE, NSET=NALL\n";
    for (size_t i = 0; i < xyz.size(); ++i)
      inp << i + 1 << ", " << xyz[i].x() << ", " << xyz[i].y() << ", " << xyz[i].z() << "\n";
    inp << "*ELEMENT, TYPE=B32, ELSET=EALL\n";
    int e = 0;
    for (const auto& ids : along)
      for (size_t k = 0; k + 2 < ids.size(); k += 2)
        inp << ++e << ", " << ids[k] + 1 << ", " << ids[k + 1] + 1 << ", " << ids[k + 2] + 1 << "\n";
    inp << "*MATERIAL, NAME=STEEL\n*ELASTIC\n" << m.material.E << ", " << m.material.E / (2 * m.material.G) - 1 << "\n";
    inp << "*BEAM SECTION, ELSET=EALL, MATERIAL=STEEL, SECTION=CIRC\n0.08, 0.08\n0.3, 0.5, 0.81\n";  // diameters
    inp << "*BOUNDARY\n3, 1, 6\n4, 1, 6\n*STEP\n*STATIC\n*CLOAD\n";
    for (int d = 0; d < 3; ++d) inp << "1, " << d + 1 << ", " << F1(d) << "\n2, " << d + 1 << ", " << F2(d) << "\n";
    inp << "2, 6, " << M2z << "\n*NODE PRINT, NSET=NALL\nU\n*END STEP\n";
  }
  std::string cmd = "cd " + dir.string() + " && ccx job > ccx.log 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << "ccx failed; see " << (dir / "ccx.log");
  std::ifstream dat(dir / "job.dat");
  std::map<int, Vec3> u;
  std::string line;
  bool in_table = false;
  while (std::getline(dat, line)) {
    if (line.find("displacements") != std::string::npos) {
      in_table = true;
      continue;
    }
    std::istringstream s(line);
    int id;
    double x, y, z;
    if (in_table && s >> id >> x >> y >> z) u[id - 1] = Vec3(x, y, z);
  }
  ASSERT_GE(u.size(), xyz.size());
  double largest = 0;
  for (int j = 0; j < 2; ++j) largest = std::max(largest, Vec3(ours.u.segment<3>(6 * j)).norm());
  for (int j = 0; j < 2; ++j) {
    Vec3 mine = ours.u.segment<3>(6 * j);
    std::printf("[ value    ] joint %d: forcegrid (%.5f, %.5f, %.5f), ccx (%.5f, %.5f, %.5f) m\n", j + 1, mine.x(),
                mine.y(), mine.z(), u[j].x(), u[j].y(), u[j].z());
    EXPECT_LT((mine - u[j]).norm(), 0.02 * largest) << "joint " << j + 1;
  }
  // Along the members too.
  double worst = 0;
  for (const auto& ids : along)
    for (int i : ids) worst = std::max(worst, (Vec3(ours.u.segment<3>(6 * i)) - u[i]).norm());
  EXPECT_LT(worst, 0.02 * largest);
}

}  // namespace
}  // namespace forcegrid
