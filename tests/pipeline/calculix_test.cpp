// Independent peer: CalculiX (ccx, S8R shells) analyses the same face under the same supports and
// loads; the principal membrane directions must agree wherever the field is clearly anisotropic.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "forcegrid/geometry/builtin_surfaces.h"
#include "forcegrid/pipeline/analyze_job.h"

namespace forcegrid {
namespace {

namespace fs = std::filesystem;

struct CcxResult {
  std::vector<Vec3> centre;        //!< per element: centre on the surface
  std::vector<Vec3> normal;        //!< per element: surface normal at the centre
  std::vector<Vec3> axis;          //!< per element: local x of its stresses (along node 1 -> 2)
  std::vector<Eigen::Matrix3d> N;  //!< per element: membrane force tensor t * mean stress
  Vec3 reaction = Vec3::Zero();    //!< total reaction at the supports
};

// Sun Valley, fixed at the bottom ellipse, self-weight 1 kN/m^2 (gravity on density 10 with t 0.1)
// and wind 1 kN/m^2 toward +x as face pressure: a structured S8R mesh of nu x nv cells in (u,v).
CcxResult run_ccx(const Face& face, const fs::path& dir, double pressure_sign) {
  const int nu = 96, nv = 24, I = 2 * nu, J = 2 * nv;  // I columns wrap around the seam
  auto id = [&](int i, int j) { return 1 + (i % I) * (J + 1) + j; };
  auto uv = [&](int i, int j) {
    Vec2 lo = face.uv_min(), hi = face.uv_max();
    return Vec2(lo.x() + (hi.x() - lo.x()) * (i % I) / double(I), lo.y() + (hi.y() - lo.y()) * j / double(J));
  };
  std::ofstream inp(dir / "job.inp");
  inp.precision(12);
  inp << "*NODE\n";
  for (int i = 0; i < I; ++i)
    for (int j = 0; j <= J; ++j) {
      if (i % 2 == 1 && j % 2 == 1) continue;  // cell centres: not a node of S8R
      Vec3 p = face.point(uv(i, j));
      inp << id(i, j) << ", " << p.x() << ", " << p.y() << ", " << p.z() << "\n";
    }
  inp << "*ELEMENT, TYPE=S8R, ELSET=EALL\n";
  CcxResult r;
  std::vector<double> pressure;
  int e = 0;
  for (int a = 0; a < nu; ++a)
    for (int b = 0; b < nv; ++b) {
      int i = 2 * a, j = 2 * b;
      inp << ++e << ", " << id(i, j) << ", " << id(i + 2, j) << ", " << id(i + 2, j + 2) << ", " << id(i, j + 2) << ", "
          << id(i + 1, j) << ", " << id(i + 2, j + 1) << ", " << id(i + 1, j + 2) << ", " << id(i, j + 1) << "\n";
      Vec2 c = uv(i + 1, j + 1);
      Vec3 pc, ru, rv;
      face.derivatives(c, pc, ru, rv);
      r.centre.push_back(pc);
      r.normal.push_back(face.normal(c));
      r.axis.push_back((ru - ru.dot(r.normal.back()) * r.normal.back()).normalized());
      pressure.push_back(pressure_sign * r.normal.back().dot(Vec3::UnitX()));
    }
  inp << "*NSET, NSET=FIXED\n";
  for (int i = 0; i < I; ++i) inp << id(i, 0) << ",\n";
  inp << "*BOUNDARY\nFIXED, 1, 6\n*MATERIAL, NAME=SHELL\n*ELASTIC\n2.1e8, 0.3\n*DENSITY\n10.\n"
         "*SHELL SECTION, ELSET=EALL, MATERIAL=SHELL\n0.1\n*STEP\n*STATIC\n*DLOAD\nEALL, GRAV, 1., 0., 0., -1.\n";
  for (size_t k = 0; k < pressure.size(); ++k) inp << k + 1 << ", P, " << pressure[k] << "\n";
  inp << "*EL PRINT, ELSET=EALL\nS\n*NODE PRINT, NSET=FIXED, TOTALS=ONLY\nRF\n*END STEP\n";
  inp.close();

  std::string cmd = "cd " + dir.string() + " && ccx -i job > ccx.log 2>&1";
  if (std::system(cmd.c_str()) != 0) return r;

  // Stresses at the 8 integration points of each expanded element: their mean is the mid-surface.
  std::ifstream dat(dir / "job.dat");
  std::string line;
  std::map<int, Eigen::Matrix3d> sum;
  std::map<int, int> count;
  enum { none, stress, force } section = none;
  while (std::getline(dat, line)) {
    if (line.find("stresses (elem") != std::string::npos) {
      section = stress;
      continue;
    }
    if (line.find("total force") != std::string::npos) {
      section = force;
      continue;
    }
    std::istringstream s(line);
    if (section == stress) {
      int el, ip;
      double xx, yy, zz, xy, xz, yz;
      if (!(s >> el >> ip >> xx >> yy >> zz >> xy >> xz >> yz)) continue;
      Eigen::Matrix3d S;
      S << xx, xy, xz, xy, yy, yz, xz, yz, zz;
      if (!sum.count(el)) sum[el] = Eigen::Matrix3d::Zero();
      sum[el] += S;
      ++count[el];
    } else if (section == force) {
      double fx, fy, fz;
      if (s >> fx >> fy >> fz) {
        r.reaction = {fx, fy, fz};
        section = none;
      }
    }
  }
  // ccx prints shell stresses in local axes: x the projection of the global x-axis onto the shell
  // (the global z-axis where x is nearly normal to it), z the normal, y = z x x.
  for (int k = 1; k <= e; ++k) {
    Vec3 z = r.normal[k - 1];
    Vec3 x = Vec3::UnitX() - Vec3::UnitX().dot(z) * z;
    if (x.norm() < 1e-3) x = Vec3::UnitZ() - Vec3::UnitZ().dot(z) * z;
    x.normalize();
    Eigen::Matrix3d R;
    R.row(0) = x;
    R.row(1) = z.cross(x);
    R.row(2) = z;
    Eigen::Matrix3d local = count[k] ? Eigen::Matrix3d(0.1 * sum[k] / count[k]) : Eigen::Matrix3d::Zero();
    r.N.push_back(R.transpose() * local * R);
  }
  return r;
}

//! Principal direction of the larger principal force of T in the plane normal to n.
Vec3 major_direction(const Eigen::Matrix3d& T, const Vec3& n, double& n1, double& n2) {
  Vec3 t1 = (std::abs(n.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY()).cross(n).normalized(), t2 = n.cross(t1);
  Eigen::Matrix2d A;
  A << t1.dot(T * t1), t1.dot(T * t2), t2.dot(T * t1), t2.dot(T * t2);
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(0.5 * (A + A.transpose()));
  n1 = eig.eigenvalues()(1);
  n2 = eig.eigenvalues()(0);
  Eigen::Vector2d v = eig.eigenvectors().col(1);
  return (v.x() * t1 + v.y() * t2).normalized();
}

TEST(CalculixPeer, SunValleyPrincipalDirectionsAgree) {
  Face face = builtin_surface("sun-valley");
  Project p;
  p.surface = "builtin:sun-valley";
  p.material = {2.1e8, 0.3, 0.1, 1e-3};
  SupportSpec s;
  s.select.where = NodePredicate{{{{2, "<", 0.01}}}};
  s.select.describe = "bottom";
  p.supports = {s};
  LoadSpec g, w;
  g.name = "G", g.type = LoadType::self_weight, g.value = 1.0;
  w.name = "W", w.type = LoadType::wind, w.value = 1.0, w.direction = Vec3::UnitX();
  p.loads = {g, w};
  Progress quiet;
  Analysis ours = analyze(p, face, quiet);

  fs::path dir = fs::path(::testing::TempDir()) / "ccx_sun_valley";
  fs::remove_all(dir);
  fs::create_directories(dir);
  // The sign of ccx's face pressure relative to f = q (n.d) n was settled by the reaction check
  // below, which fails for the opposite sign: P = q (n.d) with n = r_u x r_v.
  CcxResult ccx = run_ccx(face, dir, 1.0);
  ASSERT_FALSE(ccx.N.empty()) << "ccx did not run: see " << (dir / "ccx.log");

  // Same loads: the supports of both models carry the same resultant (within the discretisation).
  Vec3 applied = Vec3::Zero();
  for (int i = 0; i < ours.model.node_count(); ++i) applied += ours.model.load.segment<3>(6 * i);
  std::printf("[ value    ] load resultant: forcegrid (%.1f, %.1f, %.1f), ccx reaction (%.1f, %.1f, %.1f) kN\n",
              applied.x(), applied.y(), applied.z(), ccx.reaction.x(), ccx.reaction.y(), ccx.reaction.z());
  EXPECT_NEAR(ccx.reaction.x(), -applied.x(), 0.01 * applied.norm());
  EXPECT_NEAR(ccx.reaction.z(), -applied.z(), 0.01 * applied.norm());

  std::vector<double> diff;
  for (size_t e = 0; e < ccx.N.size(); ++e) {
    double c1, c2;
    Vec3 dc = major_direction(ccx.N[e], ccx.normal[e], c1, c2);
    if (!(c1 - c2 >= 0.1 * std::max(std::abs(c1), std::abs(c2)))) continue;  // not clearly anisotropic
    int best = 0;
    double bd = 1e300;
    for (int i = 0; i < ours.model.node_count(); ++i) {
      double d = (ours.model.xyz[i] - ccx.centre[e]).squaredNorm();
      if (d < bd) bd = d, best = i;
    }
    double o1, o2;
    Vec3 dof = major_direction(ours.nodal[best].N, ccx.normal[e], o1, o2);
    diff.push_back(std::acos(std::min(1.0, std::abs(dc.dot(dof)))) * 180 / M_PI);
  }
  ASSERT_GT(diff.size(), ccx.N.size() / 2);
  std::sort(diff.begin(), diff.end());
  double median = diff[diff.size() / 2], p90 = diff[diff.size() * 9 / 10];
  std::printf(
      "[ value    ] principal directions vs CalculiX S8R on %zu anisotropic points: median %.2f deg, "
      "90th percentile %.2f deg\n",
      diff.size(), median, p90);
  EXPECT_LE(median, 3.0);
  EXPECT_LE(p90, 10.0);
}

}  // namespace
}  // namespace forcegrid
