// The guided front: every guide-curve segment is a rod of the grid, tagged trajectory; curves that
// run into the boundary end on a boundary node, crossing curves share a node, a curve crossing a
// seam stays one chain of rods, and the grid keeps every invariant.
#include "forcegrid/meshing/guided_mesher.h"

#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "forcegrid/geometry/builtin_surfaces.h"
#include "forcegrid/meshing/quality.h"
#include "meshing/grid_invariants.h"

namespace forcegrid {
namespace {

std::set<std::array<int, 2>> trajectory_rods(const Grid& g) {
  std::set<std::array<int, 2>> out;
  for (size_t r = 0; r < g.rods.size(); ++r)
    if (g.rod_tags[r] == RodTag::trajectory) out.insert(g.rods[r]);
  return out;
}

//! Every consecutive pair of every chain is a trajectory rod, and there are no other trajectory rods.
void expect_chains_are_rods(const GuidedMesh& g) {
  const auto rods = trajectory_rods(g.mesh.grid);
  std::set<std::array<int, 2>> chain_segments;
  for (size_t c = 0; c < g.curve_nodes.size(); ++c) {
    const auto& nodes = g.curve_nodes[c];
    for (size_t k = 0; k + 1 < nodes.size(); ++k) {
      std::array<int, 2> s{std::min(nodes[k], nodes[k + 1]), std::max(nodes[k], nodes[k + 1])};
      EXPECT_TRUE(rods.count(s)) << "chain " << c << " segment " << k << " is not a trajectory rod";
      chain_segments.insert(s);
    }
  }
  EXPECT_EQ(rods.size(), chain_segments.size()) << "100 % of guide segments are rods, and only they";
}

bool on_boundary(const Vec3& p) {  // of the 20 x 20 plate
  return std::min({p.x(), p.y(), 20 - p.x(), 20 - p.y()}) < 1e-9;
}

TEST(GuidedMesher, CurvesEndOnTheBoundaryAndCrossingsAreShared) {
  Face plate = builtin_surface("plate");  // 20 x 20 m, (u,v) = (x,y)
  GuideCurve wave, cross, circle;
  // A wave from edge to edge (it runs into x = 0 and x = 20), a line across it, a circle inside.
  for (int i = 0; i <= 400; ++i) wave.uv.emplace_back(20.0 * i / 400.0, 6.0 + 2.0 * std::sin(i / 60.0));
  for (int i = 0; i <= 200; ++i) cross.uv.emplace_back(9.0 + 0.5 * i / 200.0, 0.3 + 10.0 * i / 200.0);
  for (int i = 0; i < 300; ++i)
    circle.uv.emplace_back(13 + 4 * std::cos(2 * M_PI * i / 300), 14 + 4 * std::sin(2 * M_PI * i / 300));
  circle.uv.push_back(circle.uv.front());
  circle.closed = true;
  GuidedMeshOptions o;
  o.mesh.size = {1.0, 0.75, 1.5, {}};
  Progress quiet;
  GuidedMesh g = mesh_surface_guided(plate, o, {wave, cross, circle}, quiet);

  for (const auto& p : testing::check_grid(plate, g.mesh.grid, 1.0)) ADD_FAILURE() << p;
  expect_chains_are_rods(g);
  EXPECT_EQ(g.crossings, 1);
  EXPECT_EQ(g.dropped_pieces, 0);
  // One chain per curve; the line starts 0.3 m from y = 0, inside the 0.6 h clearance and heading
  // into the edge, so it is carried onto it.
  ASSERT_EQ(g.curve_nodes.size(), 3u);
  const Grid& grid = g.mesh.grid;
  int ends_on_boundary = 0;
  std::map<int, int> node_use;
  for (const auto& nodes : g.curve_nodes) {
    ends_on_boundary += on_boundary(grid.xyz[nodes.front()]) + on_boundary(grid.xyz[nodes.back()]);
    for (int v : std::set<int>(nodes.begin(), nodes.end())) ++node_use[v];
  }
  EXPECT_EQ(ends_on_boundary, 3) << "the wave at x = 0 and x = 20, the line at y = 0";
  int shared = 0;
  for (auto [v, n] : node_use) shared += n == 2;  // the crossing is a node of the wave and the line
  EXPECT_EQ(shared, 1);
  // Nodes held fixed by the optimisation: still on their curves.
  for (const auto& nodes : g.curve_nodes) {
    if (nodes.front() != nodes.back()) continue;
    for (int v : nodes) EXPECT_NEAR((Vec2(grid.xyz[v].x(), grid.xyz[v].y()) - Vec2(13, 14)).norm(), 4.0, 0.01);
  }
  GridQuality q = measure_quality(grid, {1.0, 0.75, 1.5});
  std::printf("[ value    ] guided plate: %d rods, %.1f %% in range, cv %.3f, mean E(T) %.3f, min angle %.1f deg\n",
              q.rods, 100 * q.rods_in_range, q.rod_length.cv, q.et_mean, q.min_angle_deg);
  EXPECT_GE(q.min_angle_deg, 25.0);
  EXPECT_GE(q.rods_in_range, 0.98);
}

TEST(GuidedMesher, CurvesAcrossTheSeamStayChainsOfRods) {
  Face funnel = builtin_surface("sun-valley");  // periodic in u with period 1, v from bottom to top
  ASSERT_GT(funnel.periods().x(), 0.0);
  // A hoop at mid height that goes once round (across the seam), and a meridian-like spiral from
  // the bottom edge that crosses the seam on its way up.
  GuideCurve hoop, spiral;
  for (int i = 0; i <= 600; ++i) hoop.uv.emplace_back(0.3 + double(i) / 600, 0.5);
  hoop.closed = true;
  for (int i = 0; i <= 300; ++i) spiral.uv.emplace_back(0.9 + 0.2 * i / 300, 0.4 * i / 300);
  GuidedMeshOptions o;
  o.mesh.size = {2.0, 1.5, 3.0, {}};
  Progress quiet;
  GuidedMesh g = mesh_surface_guided(funnel, o, {hoop, spiral}, quiet);

  for (const auto& p : testing::check_grid(funnel, g.mesh.grid, 2.0)) ADD_FAILURE() << p;
  expect_chains_are_rods(g);
  EXPECT_EQ(g.crossings, 0);
  // The hoop is one closed chain through the seam; the spiral is two chains meeting on the seam
  // (the seam node is shared), the first starting on the bottom edge.
  int closed = 0, bottom_starts = 0;
  std::map<int, int> ends;
  for (const auto& nodes : g.curve_nodes) {
    if (nodes.front() == nodes.back()) {
      ++closed;
      continue;
    }
    bottom_starts += std::abs(g.mesh.grid.xyz[nodes.front()].z()) < 1e-6;
    ++ends[nodes.front()];
    ++ends[nodes.back()];
  }
  EXPECT_EQ(closed, 1);
  EXPECT_EQ(bottom_starts, 1);
  int joined = 0;
  for (auto [v, n] : ends) joined += n == 2;
  EXPECT_EQ(joined, 1) << "the spiral's two pieces meet at one seam node";
  GridQuality q = measure_quality(g.mesh.grid, {2.0, 1.5, 3.0});
  std::printf("[ value    ] guided funnel: %d rods, %.1f %% in range, cv %.3f, mean E(T) %.3f, min angle %.1f deg\n",
              q.rods, 100 * q.rods_in_range, q.rod_length.cv, q.et_mean, q.min_angle_deg);
  EXPECT_GE(q.min_angle_deg, 25.0);
}

}  // namespace
}  // namespace forcegrid
