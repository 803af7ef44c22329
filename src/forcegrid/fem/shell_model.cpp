#include "forcegrid/fem/shell_model.h"

#include <algorithm>
#include <chrono>
#include <sstream>

#include <Eigen/CholmodSupport>

#include "forcegrid/core/blas_threads.h"
#include "forcegrid/core/block_assembly.h"
#include "forcegrid/core/errors.h"
#include "forcegrid/core/parallel.h"
#include "forcegrid/core/rigid_motions.h"
#include "forcegrid/core/stopwatch.h"

namespace forcegrid {
namespace {

std::array<Vec3, 3> corners(const ShellModel& m, const std::array<int, 3>& t) {
  return {m.xyz[t[0]], m.xyz[t[1]], m.xyz[t[2]]};
}

}  // namespace

void ShellModel::resize(int nodes) {
  xyz.resize(nodes, Vec3::Zero());
  fixed.assign(6 * nodes, 0);
  load = Eigen::VectorXd::Zero(6 * nodes);
}

std::vector<std::string> free_rigid_motions(const ShellModel& m) {
  std::vector<std::pair<int, Vec3>> skew;
  for (const auto& k : m.skew) skew.push_back({k.node, k.direction});
  return free_rigid_motions(m.xyz, m.fixed, skew);
}

ShellSolution solve_shell(const ShellModel& m) {
  const int n = m.node_count();
  if (auto free = free_rigid_motions(m); !free.empty()) {
    std::string list;
    for (const auto& f : free) list += (list.empty() ? "" : ", ") + f;
    throw InvalidInput("supports leave the shell free to move: " + list);
  }
  auto t0 = Clock::now();
  // Free freedoms get consecutive indices; held ones are eliminated.
  std::vector<int> index(6 * n, -1);
  int dofs = 0;
  for (int i = 0; i < 6 * n; ++i)
    if (!m.fixed[i]) index[i] = dofs++;
  // The element matrices on the machine's cores (each writes its own), assembled in element order.
  std::vector<Mat18> element(m.triangles.size());
  parallel_ranges(m.triangles.size(), 256, [&](size_t begin, size_t end) {
    for (size_t e = begin; e < end; ++e) element[e] = shell_stiffness(corners(m, m.triangles[e]), m.section);
  });
  BlockAssembly assembly(index, dofs, m.triangles);
  double max_diag = 0;
  for (size_t e = 0; e < m.triangles.size(); ++e) {
    assembly.add(m.triangles[e], element[e]);
    for (int a = 0; a < 18; ++a)
      if (index[6 * m.triangles[e][a / 6] + a % 6] >= 0) max_diag = std::max(max_diag, element[e](a, a));
  }
  // Skew supports by a stiff spring along their direction.
  const double penalty = 1e8 * max_diag;
  for (const auto& s : m.skew) {
    Vec3 d = s.direction.normalized();
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b) assembly.add_at_node(s.node, a, b, penalty * d(a) * d(b));
  }
  const Eigen::SparseMatrix<double> K = assembly.take();
  Eigen::VectorXd f(dofs);
  for (int i = 0; i < 6 * n; ++i)
    if (index[i] >= 0) f(index[i]) = m.load(i);
  ShellSolution sol;
  sol.dofs = dofs;
  sol.assemble_s = seconds_since(t0);

  t0 = Clock::now();
  // CHOLMOD's supernodal Cholesky (SuiteSparse): K is symmetric positive definite once the
  // supports hold every rigid motion (checked above).
  use_single_threaded_blas();
  Eigen::CholmodSupernodalLLT<Eigen::SparseMatrix<double>> llt(K);
  if (llt.info() != Eigen::Success)
    throw SolverError("shell stiffness is not positive definite: a part of the shell is not held");
  Eigen::VectorXd x = llt.solve(f);
  if (llt.info() != Eigen::Success || !x.allFinite()) throw SolverError("shell solve failed");
  sol.solve_s = seconds_since(t0);

  sol.u = Eigen::VectorXd::Zero(6 * n);
  for (int i = 0; i < 6 * n; ++i)
    if (index[i] >= 0) sol.u(i) = x(index[i]);
  sol.elements.reserve(m.triangles.size());
  for (const auto& tri : m.triangles) {
    Vec18 ue;
    for (int a = 0; a < 18; ++a) ue(a) = sol.u(6 * tri[a / 6] + a % 6);
    sol.elements.push_back(shell_resultants(corners(m, tri), m.section, ue));
  }
  return sol;
}

}  // namespace forcegrid
