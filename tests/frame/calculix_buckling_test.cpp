// Half snow against full snow of the same total on a shallow lattice dome: the asymmetric load
// buckles it sooner (the known sensitivity of shallow shells to unsymmetric load: here at 0.56 of
// the full snow's factor), and the linear critical load factors agree with CalculiX's *BUCKLE (B32
// beams of solid round bars, expanded by ccx into solid elements) within 1.5 %. ccx's quadratic
// elements need eight per member to converge: with two its factors are 14 % higher, with four 3 to
// 5 %, with eight 0.4 and 0.8 % (ours: four cubic elements per member).
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

#include "ccx_job.h"
#include "forcegrid/frame/stiffening.h"
#include "lattice_dome.h"

namespace forcegrid {
namespace {

namespace fs = std::filesystem;

constexpr int kCcxElements = 8;  //!< quadratic B32 elements per member

//! The dome in round bars of 60 mm with a snow of 2 x p on the nodes of the half x < 0 (p on the
//! middle line) or p on every inner node: the same total.
FrameModel snow_dome(bool half) {
  FrameModel m = testing::lattice_dome(0.0);
  m.sections = {solid_round(0.06)};
  const double p = 8.0;  // [kN]
  for (int j = 0; j < m.node_count(); ++j) {
    if (m.fixed[6 * j]) continue;
    const double x = m.xyz[j].x();
    m.load(6 * j + 2) = -(half ? (x < -1e-9 ? 2 * p : x > 1e-9 ? 0.0 : p) : p);
  }
  return m;
}

//! ccx's lowest buckling factor of m: each member in kCcxElements quadratic B32 elements, the loads
//! as CLOADs, the held freedoms as boundary conditions.
double ccx_buckling_factor(const FrameModel& m, const std::string& name) {
  const fs::path dir = testing::fresh_ccx_dir(name);
  {
    std::ofstream inp(dir / "job.inp");
    inp.precision(12);
    inp << "*NODE, NSET=NALL\n";
    for (int i = 0; i < m.node_count(); ++i)
      inp << i + 1 << ", " << m.xyz[i].x() << ", " << m.xyz[i].y() << ", " << m.xyz[i].z() << "\n";
    int next = m.node_count();
    std::ostringstream elements;
    int e = 0;
    for (const FrameMember& b : m.members) {
      std::vector<int> q(2 * kCcxElements + 1);
      q.front() = b.a, q.back() = b.b;
      for (int k = 1; k < 2 * kCcxElements; ++k) {
        q[k] = next++;
        const Vec3 x = m.xyz[b.a] + (m.xyz[b.b] - m.xyz[b.a]) * (k / (2.0 * kCcxElements));
        inp << q[k] + 1 << ", " << x.x() << ", " << x.y() << ", " << x.z() << "\n";
      }
      for (int k = 0; k < kCcxElements; ++k)
        elements << ++e << ", " << q[2 * k] + 1 << ", " << q[2 * k + 1] + 1 << ", " << q[2 * k + 2] + 1 << "\n";
    }
    inp << "*ELEMENT, TYPE=B32, ELSET=EALL\n" << elements.str();
    inp << "*MATERIAL, NAME=STEEL\n*ELASTIC\n" << m.material.E << ", " << m.material.E / (2 * m.material.G) - 1 << "\n";
    const double d = m.sections[0].b;
    inp << "*BEAM SECTION, ELSET=EALL, MATERIAL=STEEL, SECTION=CIRC\n" << d << ", " << d << "\n0.3, 0.5, 0.81\n";
    inp << "*BOUNDARY\n";
    for (int i = 0; i < m.node_count(); ++i)
      if (m.fixed[6 * i]) inp << i + 1 << ", 1, 6\n";
    inp << "*STEP\n*BUCKLE\n2\n*CLOAD\n";
    for (int i = 0; i < m.node_count(); ++i)
      for (int k = 0; k < 3; ++k)
        if (m.load(6 * i + k) != 0) inp << i + 1 << ", " << k + 1 << ", " << m.load(6 * i + k) << "\n";
    inp << "*END STEP\n";
  }
  testing::run_ccx(dir);
  std::ifstream dat(dir / "job.dat");
  std::string line;
  bool table = false;
  while (std::getline(dat, line)) {
    if (line.find("B U C K L I N G") != std::string::npos) table = true;
    std::istringstream s(line);
    int mode;
    double factor;
    if (table && s >> mode >> factor && mode == 1) return factor;
  }
  ADD_FAILURE() << "no buckling factor in " << (dir / "job.dat");
  return 0;
}

TEST(FrameCalculix, HalfSnowBucklesAShallowDomeSoonerThanFullSnowOfTheSameTotal) {
  const FrameModel full = snow_dome(false), half = snow_dome(true);
  EXPECT_NEAR(full.load.sum(), half.load.sum(), 1e-9 * std::abs(full.load.sum()));
  const double ours_full = refined_buckling(full, 4, 1).factor, ours_half = refined_buckling(half, 4, 1).factor;
  const double ccx_full = ccx_buckling_factor(full, "ccx_full_snow"),
               ccx_half = ccx_buckling_factor(half, "ccx_half_snow");
  std::printf("[ value    ] lambda_cr full snow %.4f (ccx %.4f), half snow %.4f (ccx %.4f)\n", ours_full, ccx_full,
              ours_half, ccx_half);
  EXPECT_NEAR(ours_full, ccx_full, 0.015 * ccx_full);
  EXPECT_NEAR(ours_half, ccx_half, 0.015 * ccx_half);
  EXPECT_LT(ours_half, ours_full);
  EXPECT_LT(ccx_half, ccx_full);
}

}  // namespace
}  // namespace forcegrid
