// The co-rotational frame analysis and its path following against closed forms and published
// benchmarks: the linear stiffness at rest (an invariant), Mattiasson's elastica cantilever, an
// imperfect pin-ended column against the amplification 1 / (1 - P / P_cr), Lee's frame (limit load and
// the path past it, and the same limit in steps of 0.1 %), a perfect column's bifurcation at Euler's
// load, an imperfect column's rising path past P_cr (no limit point).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "forcegrid/frame/buckling.h"
#include "forcegrid/frame/corotational.h"
#include "forcegrid/frame/load_path.h"

namespace forcegrid {
namespace {

//! A straight member from a to b cut into n elements, nodes first..first+n.
void add_line(FrameModel& m, const Vec3& a, const Vec3& b, int n, int first, const Vec3& hint) {
  for (int k = 0; k <= n; ++k) m.xyz[first + k] = a + (b - a) * (double(k) / n);
  for (int k = 0; k < n; ++k) m.members.push_back({first + k, first + k + 1, 0, hint, Vec3::Zero()});
}

//! Holds every node in the x-z plane: no y translation, no rotation about x or z.
void hold_in_plane(FrameModel& m) {
  for (int i = 0; i < m.node_count(); ++i)
    for (int d : {1, 3, 5}) m.fixed[6 * i + d] = 1;
}

//! A pin-ended column of a 50 mm round bar, L long, in n elements along z, bowed by bow sin(pi z / L)
//! in x, held in the x-z plane, its top free to move along its axis; load(6 n + 2) is its end load.
FrameModel pin_ended_column(double L, int n, double bow) {
  FrameModel m(n + 1);
  m.sections = {solid_round(0.05)};
  add_line(m, {0, 0, 0}, {0, 0, L}, n, 0, Vec3::UnitY());
  for (int k = 0; k <= n; ++k) m.xyz[k].x() = bow * std::sin(M_PI * k / n);
  hold_in_plane(m);
  for (int d : {0, 2}) m.fixed[d] = 1;
  m.fixed[6 * n] = 1;
  return m;
}

//! Euler's load of the column.
double euler_load(const FrameModel& m, double L) { return M_PI * M_PI * m.material.E * m.sections[0].Iy / (L * L); }

TEST(Corotational, AtRestTheTangentIsTheLinearStiffness) {
  FrameModel m(4);
  m.xyz = {{0, 0, 0}, {3, 0, 1}, {3, 4, 2}, {0, 5, 0}};
  m.sections = {rhs(0.08, 0.2, 0.006)};
  m.members = {{0, 1, 0, Vec3::UnitZ(), Vec3::Zero()},
               {1, 2, 0, Vec3(1, 0, 1), Vec3::Zero()},
               {2, 3, 0, Vec3::UnitZ(), Vec3::Zero()}};
  CorotationalFrame frame(m);
  FrameState s(m);
  EXPECT_LT(frame.internal_forces(s).norm(), 1e-9);
  const Eigen::MatrixXd K = Eigen::MatrixXd(frame_stiffness(m)), T = Eigen::MatrixXd(frame.tangent(s));
  const double error = (K - T).norm() / K.norm();
  std::printf("[ value    ] |K_T - K| / |K| = %.2e at rest\n", error);
  EXPECT_LT(error, 1e-6);
}

TEST(Corotational, UnderAxialForceTheTangentGainsTheGeometricStiffness) {
  // A slender bar along x in equilibrium under compression: across the bar (the transverse
  // translations and the bending rotations of the free end) K_T = K + K_G(N) of the linear buckling
  // analysis, within the O(N / EA) the linear theory leaves out.
  FrameModel m(2);
  m.xyz = {{0, 0, 0}, {3, 0, 0}};
  m.sections = {solid_round(0.05)};
  m.members = {{0, 1, 0, Vec3::UnitZ(), Vec3::Zero()}};
  for (int d = 0; d < 6; ++d) m.fixed[d] = 1;
  m.load(6) = -20.0;
  CorotationalFrame frame(m);
  FrameState s = solve_at(frame, 1.0, 1);
  const Eigen::MatrixXd KG = Eigen::MatrixXd(frame_geometric_stiffness(m, solve_frame(m)));
  const Eigen::MatrixXd expected = Eigen::MatrixXd(frame_stiffness(m)) + KG;
  const Eigen::MatrixXd T = Eigen::MatrixXd(frame.tangent(s));
  double error = 0, scale = 0;
  for (int a : {7, 8, 10, 11})
    for (int b : {7, 8, 10, 11}) {
      error = std::max(error, std::abs(T(a, b) - expected(a, b)));
      scale = std::max(scale, std::abs(KG(a, b)));
    }
  std::printf("[ value    ] max |K_T - (K + K_G)| / max |K_G| = %.4f across the bar\n", error / scale);
  EXPECT_LT(error / scale, 0.01);
  EXPECT_NEAR(frame.member_forces(s)[0].N, -20.0, 1e-6);
}

TEST(Corotational, CantileverFollowsMattiassonsElastica) {
  // Mattiasson (1981), elliptic-integral solution of a cantilever with a tip load P: tip deflections
  // (u, w) / L for P L^2 / EI = 1, 2, 5, 10.
  const double L = 10, P[] = {1, 2, 5, 10};
  const double u_ref[] = {0.05643, 0.16064, 0.38763, 0.55500}, w_ref[] = {0.30172, 0.49346, 0.71379, 0.81061};
  const int n = 20;
  FrameModel m(n + 1);
  m.sections = {rhs(0.06, 0.18, 0.006)};
  add_line(m, {0, 0, 0}, {L, 0, 0}, n, 0, Vec3::UnitY());
  hold_in_plane(m);
  for (int d = 0; d < 6; ++d) m.fixed[d] = 1;
  const double EI = m.material.E * m.sections[0].Iy;
  for (int k = 0; k < 4; ++k) {
    m.load = Eigen::VectorXd::Zero(6 * m.node_count());
    m.load(6 * n + 2) = -P[k] * EI / (L * L);
    CorotationalFrame frame(m);
    FrameState s = solve_at(frame, 1.0, 10);
    const double u = (L - s.x[n].x()) / L, w = -s.x[n].z() / L;
    std::printf("[ value    ] PL^2/EI = %4.1f: u/L %.5f (%.5f), w/L %.5f (%.5f)\n", P[k], u, u_ref[k], w, w_ref[k]);
    EXPECT_NEAR(u, u_ref[k], 0.005 * u_ref[k] + 2e-4);
    EXPECT_NEAR(w, w_ref[k], 0.005 * w_ref[k]);
  }
}

TEST(Corotational, ImperfectColumnAmplifiesItsBowByOneOverOneMinusPOverPcr) {
  // A pin-ended column bowed by e0 sin(pi x / L): under P its bow grows to e0 / (1 - P / P_cr). The
  // linear theory neglects the column's shortening, O(P / EA): a slender bar (L / i = 480) keeps
  // that below 1e-4.
  const double L = 6, e0 = L / 1000;
  const int n = 16;
  FrameModel m = pin_ended_column(L, n, e0);
  const double Pcr = euler_load(m, L);
  for (double ratio : {0.3, 0.6, 0.9}) {
    m.load = Eigen::VectorXd::Zero(6 * m.node_count());
    m.load(6 * n + 2) = -ratio * Pcr;
    CorotationalFrame frame(m);
    FrameState s = solve_at(frame, 1.0, 4);
    const double bow = s.x[n / 2].x(), expected = e0 / (1 - ratio);
    std::printf("[ value    ] P/Pcr %.1f: bow %.6f m, e0/(1 - P/Pcr) %.6f m\n", ratio, bow, expected);
    EXPECT_NEAR(bow / expected, 1.0, 0.01);
  }
}

TEST(Corotational, ARollerHoldsItsDirectionAlongThePath) {
  // A skew member clamped at one end, its tip on a roller along a skew direction d, under a small
  // load: the co-rotational equilibrium is the linear one to the second-order effect (measured
  // 1.1e-3 of the largest displacement, 1.1e-2 at ten times the load: proportional to it), and the
  // tip never moves along d — the roller's freedom is removed, not a spring.
  FrameModel m(5);
  add_line(m, Vec3(0, 0, 0), Vec3(4, 0.5, 1), 4, 0, Vec3(0.1, -0.2, 1));
  m.sections = {rhs(0.06, 0.18, 0.006)};
  for (int d = 0; d < 6; ++d) m.fixed[d] = 1;
  const Vec3 d = Vec3(0.3, 0.2, 1.0).normalized();
  m.skew.push_back({4, d});
  m.load.segment<3>(12) = 0.1 * Vec3(1, -2, -5);
  m.load.segment<3>(27) = 0.1 * Vec3(0.2, 0.4, -0.1);
  const FrameSolution linear = solve_frame(m);
  const double largest = linear.u.cwiseAbs().maxCoeff();
  const CorotationalFrame frame(m);
  const FrameState s = solve_at(frame, 1.0, 2);
  std::printf("[ value    ] co-rotational against linear: %.3e of the largest displacement\n",
              (s.displacements(m) - linear.u).cwiseAbs().maxCoeff() / largest);
  EXPECT_LT((s.displacements(m) - linear.u).cwiseAbs().maxCoeff(), 2e-3 * largest);
  EXPECT_LT(std::abs((s.x[4] - m.xyz[4]).dot(d)), 1e-12 * largest);
  EXPECT_GT((s.x[4] - m.xyz[4]).norm(), 0.1 * largest);
}

//! Lee's frame (Lee, Manuel & Rossow 1968): an L of two 120 cm members in ten elements each,
//! clamp-pinned, E = 720 kN/cm^2, A = 6 cm^2, I = 2 cm^4, a downward load of 1 kN 24 cm from the
//! corner (node Lee::loaded). Limit load 1.85 kN (Schweizerhof & Wriggers 1986; Battini & Pacoste
//! 2002), after which the path falls.
struct Lee {
  static constexpr int n = 10;
  static constexpr int loaded = n + 2;  // 24 cm from the corner
  static FrameModel frame() {
    FrameModel m(2 * n + 1);
    Section s;
    s.name = "Lee";
    s.A = 6e-4, s.Iy = 2e-8, s.Iz = 2e-8, s.J = 4e-8, s.Wy = s.Wz = 1e-6, s.b = s.h = 0.03;
    m.sections = {s};
    m.material.E = 720e4;  // kN/m^2
    m.material.G = m.material.E / 2.6;
    add_line(m, {0, 0, 0}, {0, 0, 1.2}, n, 0, Vec3::UnitY());  // the column, nodes 0..n
    // The beam from the corner (node n) to (1.2, 0, 1.2).
    for (int k = 1; k <= n; ++k) {
      m.xyz[n + k] = Vec3(1.2 * k / n, 0, 1.2);
      m.members.push_back({n + k - 1, n + k, 0, Vec3::UnitY(), Vec3::Zero()});
    }
    hold_in_plane(m);
    for (int d : {0, 2}) m.fixed[d] = 1;                // the column's foot pinned
    for (int d : {0, 2}) m.fixed[6 * (2 * n) + d] = 1;  // the beam's end pinned
    m.load(6 * loaded + 2) = -1.0;
    return m;
  }
};

TEST(LoadPath, LeesFramePassesItsLimitLoad) {
  const FrameModel m = Lee::frame();
  const int loaded = Lee::loaded;
  PathOptions o;
  o.stop_factor = 40;
  o.first_increment = 2;
  o.watch_node = loaded;
  o.steps_past_limit = 6;
  PathResult r = follow_path(m, o);
  std::printf("[ value    ] Lee's frame: limit load %.3f kN after %zu points (%s)\n", r.limit_factor, r.path.size(),
              r.stopped.c_str());
  ASSERT_TRUE(r.limit_point);
  EXPECT_NEAR(r.limit_factor, 1.85, 0.01 * 1.85);
  EXPECT_LT(r.path.back().lambda, r.limit_factor);  // followed past the limit
  EXPECT_GT(r.path.back().negative_pivots, 0);      // with a tangent no longer positive definite
}

TEST(LoadPath, APerfectColumnMeetsItsBifurcationAtEulersLoad) {
  // Straight and loaded along its axis, a pin-ended column stays straight past P_cr: the path keeps
  // rising while its tangent loses positive definiteness at P_cr, a bifurcation.
  const double L = 6;
  const int n = 8;
  FrameModel m = pin_ended_column(L, n, 0.0);
  m.load(6 * n + 2) = -euler_load(m, L);
  PathOptions o;
  o.stop_factor = 1.2;
  o.first_increment = 0.05;
  o.max_increment = 0.05;
  PathResult r = follow_path(m, o);
  std::printf("[ value    ] bifurcation between %.4f and %.4f P_cr (%zu points, %s)\n", r.bifurcation_factor,
              r.bifurcation_above, r.path.size(), r.stopped.c_str());
  ASSERT_TRUE(r.bifurcation);
  EXPECT_FALSE(r.limit_point);
  EXPECT_TRUE(r.reached_stop);
  // The last point before the tangent's first negative pivot and the first after it bracket Euler's
  // load (eight elements put the discrete P_cr 0.003 % above it).
  EXPECT_LE(r.bifurcation_factor, 1.0 + 1e-4);
  EXPECT_GE(r.bifurcation_above, 1.0);
  EXPECT_LT(r.bifurcation_above - r.bifurcation_factor, 0.051);
}

TEST(LoadPath, ASlowlyRisingPathIsNotTakenForALimitPoint) {
  // An imperfect pin-ended column has no limit point: its load creeps up to P_cr while the bow grows,
  // and rises on past it along the elastica's stable branch (P / P_cr = 1.02 at a bow of 0.13 L).
  // Near P_cr the steps add little load each; the path must keep going, not call the top found.
  const double L = 6;
  const int n = 16;
  FrameModel m = pin_ended_column(L, n, L / 300);
  m.load(6 * n + 2) = -euler_load(m, L);
  PathOptions o;
  o.stop_factor = 1.02;
  o.first_increment = 0.1;
  o.max_steps = 200;
  const PathResult r = follow_path(m, o);
  std::printf("[ value    ] imperfect column: lambda %.4f after %zu points (%s)\n", r.path.back().lambda, r.path.size(),
              r.stopped.c_str());
  EXPECT_FALSE(r.limit_point);
  EXPECT_TRUE(r.reached_stop);
}

TEST(LoadPath, LeesFramesLimitLoadDoesNotDependOnTheStepSize) {
  // Lee's frame in steps that each add less than 0.1 % of the limit load: the path must not take a
  // run of small steps for the top, and its limit must be the one found in large steps, within 0.1 %.
  const FrameModel m = Lee::frame();
  PathOptions coarse;
  coarse.stop_factor = 40;
  coarse.first_increment = 0.5;
  coarse.steps_past_limit = 1;
  PathOptions fine = coarse;
  fine.first_increment = fine.max_increment = 0.0015;
  fine.max_steps = 2000;
  const PathResult a = follow_path(m, coarse), b = follow_path(m, fine);
  std::printf("[ value    ] Lee's frame: limit %.5f kN in %zu points, %.5f kN in %zu points (%s)\n", a.limit_factor,
              a.path.size(), b.limit_factor, b.path.size(), b.stopped.c_str());
  ASSERT_TRUE(a.limit_point && b.limit_point);
  EXPECT_NEAR(b.limit_factor / a.limit_factor, 1.0, 1e-3);
}

}  // namespace
}  // namespace forcegrid
