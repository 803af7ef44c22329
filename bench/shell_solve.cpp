// Assembly and solve time of the shell model against its size (Google Benchmark).
// A cylindrical roof (the Scordelis-Lo geometry) on structured meshes from 10k to 400k freedoms.
#include <benchmark/benchmark.h>

#include <cmath>

#include "fem/structured_meshes.h"

namespace {

using namespace forcegrid;

ShellModel roof(int n) {
  const double R = 25, L = 50;
  ShellModel m = testing::grid_model(n, n, [&](double s, double t) {
    double a = (-40 + 80 * t) * M_PI / 180;
    return Vec3(-L / 2 + L * s, R * std::sin(a), R * std::cos(a));
  });
  m.section = {4.32e8, 0.0, 0.25, 1e-3};
  testing::add_area_load(m, Vec3(0, 0, -90));
  for (int j = 0; j <= n; ++j)
    for (int i : {0, n}) {
      m.fix(testing::node(i, j, n), uy);
      m.fix(testing::node(i, j, n), uz);
    }
  m.fix(testing::node(n / 2, n / 2, n), ux);
  return m;
}

void BM_ShellAssembleAndSolve(benchmark::State& state) {
  // (n + 1)^2 nodes x 6 freedoms: n chosen for about state.range(0) freedoms.
  int n = static_cast<int>(std::sqrt(state.range(0) / 6.0)) - 1;
  ShellModel m = roof(n);
  double assemble = 0, solve = 0;
  int dofs = 0;
  for (auto _ : state) {
    ShellSolution s = solve_shell(m);
    benchmark::DoNotOptimize(s.u.data());
    assemble += s.assemble_s;
    solve += s.solve_s;
    dofs = s.dofs;
  }
  state.counters["dofs"] = dofs;
  state.counters["assemble_s"] = assemble / state.iterations();
  state.counters["solve_s"] = solve / state.iterations();
}

BENCHMARK(BM_ShellAssembleAndSolve)
    ->Arg(10000)
    ->Arg(25000)
    ->Arg(50000)
    ->Arg(100000)
    ->Arg(200000)
    ->Arg(400000)
    ->Unit(benchmark::kMillisecond)
    ->Repetitions(3)
    ->ReportAggregatesOnly(true)
    ->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
