#include "forcegrid/frame/refine.h"

#include "forcegrid/core/errors.h"

namespace forcegrid {

RefinedFrame refine_members(const FrameModel& m, int n) {
  if (n < 1) throw InvalidInput("elements per member must be at least 1");
  RefinedFrame r;
  r.elements_per_member = n;
  const int nodes = m.node_count(), members = static_cast<int>(m.members.size());
  FrameModel& f = r.model;
  f.resize(nodes + members * (n - 1));
  f.sections = m.sections;
  f.material = m.material;
  f.skew = m.skew;
  for (int i = 0; i < nodes; ++i) f.xyz[i] = m.xyz[i];
  f.fixed.assign(6 * f.node_count(), 0);
  std::copy(m.fixed.begin(), m.fixed.end(), f.fixed.begin());
  f.load.head(m.load.size()) = m.load;
  f.members.reserve(static_cast<size_t>(members) * n);
  for (int i = 0; i < members; ++i) {
    const FrameMember& e = m.members[i];
    int previous = e.a;
    for (int k = 1; k <= n; ++k) {
      int next = e.b;
      if (k < n) {
        next = nodes + i * (n - 1) + (k - 1);
        f.xyz[next] = m.xyz[e.a] + (m.xyz[e.b] - m.xyz[e.a]) * (double(k) / n);
      }
      f.members.push_back({previous, next, e.section, e.y_hint, e.load});
      previous = next;
    }
  }
  return r;
}

LoadSet refine_loads(const LoadSet& loads, const RefinedFrame& r) {
  LoadSet out = loads;
  const Eigen::Index dofs = 6 * r.model.node_count();
  const int n = r.elements_per_member;
  for (LoadCase& c : out.cases) {
    Eigen::VectorXd nodal = Eigen::VectorXd::Zero(dofs);
    nodal.head(c.nodal.size()) = c.nodal;
    c.nodal = std::move(nodal);
    if (c.member_load.empty()) continue;
    std::vector<Vec3> elements(c.member_load.size() * n);
    for (size_t i = 0; i < c.member_load.size(); ++i)
      for (int k = 0; k < n; ++k) elements[i * n + k] = c.member_load[i];
    c.member_load = std::move(elements);
  }
  return out;
}

}  // namespace forcegrid
