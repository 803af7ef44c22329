#include "forcegrid/frame/stiffening.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "forcegrid/frame/refine.h"

namespace forcegrid {
namespace {

//! The strain energy phi^T K_e phi of each element of member i for section s, summed.
double member_mode_energy(const RefinedFrame& r, int i, const Section& s, const Eigen::VectorXd& phi) {
  const FrameModel& f = r.model;
  double u = 0;
  for (int k = 0; k < r.elements_per_member; ++k) {
    const FrameMember& e = f.members[r.element(i, k)];
    const double L = (f.xyz[e.b] - f.xyz[e.a]).norm();
    const Mat12 T = beam_rotation(member_axes(f.xyz[e.a], f.xyz[e.b], e.y_hint));
    Vec12 ug;
    ug << phi.segment<6>(6 * e.a), phi.segment<6>(6 * e.b);
    const Vec12 ul = T * ug;
    u += ul.dot(beam_stiffness_local(s, f.material, L) * ul);
  }
  return u;
}

//! The modes cut to the frame's own nodes (the refined frame's come first, refine.h).
void keep_own_nodes(BucklingResult& b, Eigen::Index own) {
  for (auto& phi : b.modes) phi.conservativeResize(own);
  if (b.mode.size()) b.mode.conservativeResize(own);
}

}  // namespace

BucklingResult refined_buckling(const FrameModel& m, int n, int modes) {
  RefinedFrame r = refine_members(m, n);
  BucklingResult b = buckling_factor(r.model, solve_frame(r.model), modes);
  keep_own_nodes(b, 6 * m.node_count());
  return b;
}

StiffeningResult stiffen_for_buckling(FrameModel& m, SizingResult& sizing, const LoadSet& loads, int combination,
                                      const SizingOptions& so, const std::vector<int>& member_catalogue,
                                      const std::vector<std::vector<int>>& given, const StiffeningOptions& o) {
  StiffeningResult out;
  const std::vector<std::vector<int>> catalogues = sorted_catalogues(m, given);
  const int count = static_cast<int>(m.members.size());
  const std::vector<double> length = member_lengths(m);
  std::vector<int> start(count);
  for (int i = 0; i < count; ++i) start[i] = m.members[i].section;
  for (out.rounds = 1;; ++out.rounds) {
    apply_combination(m, loads, combination, so.member_weight);
    const RefinedFrame r = refine_members(m, o.elements_per_member);
    const FrameSolution solution = solve_frame(r.model);
    out.buckling = buckling_factor(r.model, solution, o.modes);
    const double lambda = out.buckling.factor;
    if (!(lambda < o.buckling_factor_min)) {
      out.met = true;
      break;
    }
    if (!out.buckling.converged || out.buckling.modes.empty()) {
      out.why = "the buckling analysis did not converge";
      break;
    }
    if (out.rounds >= o.max_rounds) {
      char text[160];
      std::snprintf(text, sizeof text, "%d rounds of stiffening reached lambda_cr %.3g", o.max_rounds, lambda);
      out.why = text;
      break;
    }
    // Every mode below the target must rise: mode k by the share need_k = target / lambda_k - 1 of
    // its strain energy U_k. A member's upgrade adds dU_ik / U_k to mode k; the members with the
    // most of those (over the modes still short) per kilogram are taken first.
    std::vector<int> short_modes;
    for (size_t k = 0; k < out.buckling.modes.size(); ++k)
      if (out.buckling.factors[k] < o.buckling_factor_min) short_modes.push_back(static_cast<int>(k));
    const int modes = static_cast<int>(short_modes.size());
    std::vector<double> total(modes, 0.0), need(modes);
    std::vector<std::vector<double>> now_energy(modes, std::vector<double>(count));
    for (int k = 0; k < modes; ++k) {
      need[k] = o.buckling_factor_min / out.buckling.factors[short_modes[k]] - 1.0;
      for (int i = 0; i < count; ++i) {
        now_energy[k][i] =
            member_mode_energy(r, i, m.sections[m.members[i].section], out.buckling.modes[short_modes[k]]);
        total[k] += now_energy[k][i];
      }
    }
    struct Choice {
      int member, section;
      std::vector<double> gain;  //!< dU_ik / U_k per short mode
      double per_kg;
    };
    std::vector<Choice> upgrades;
    for (int i = 0; i < count; ++i) {
      const Section& now = m.sections[m.members[i].section];
      Choice best{i, -1, {}, 0.0};
      for (int c : catalogue_of(catalogues, member_catalogue, i)) {
        const Section& s = m.sections[c];
        if (!(s.A > now.A) || !covers(s, now)) continue;
        std::vector<double> gain(modes);
        double score = 0;
        for (int k = 0; k < modes; ++k) {
          gain[k] = (member_mode_energy(r, i, s, out.buckling.modes[short_modes[k]]) - now_energy[k][i]) / total[k];
          score += gain[k] / need[k];
        }
        const double per_kg = score / ((s.mass_per_m() - now.mass_per_m()) * length[i]);
        if (per_kg > best.per_kg) best = {i, c, gain, per_kg};
      }
      if (best.section >= 0) upgrades.push_back(std::move(best));
    }
    if (upgrades.empty()) {
      out.why = "no section in the catalogue is stiffer than those the lowest modes bend";
      break;
    }
    std::sort(upgrades.begin(), upgrades.end(), [](const Choice& a, const Choice& b) {
      return a.per_kg != b.per_kg ? a.per_kg > b.per_kg : a.member < b.member;
    });
    std::vector<double> gained(modes, 0.0);
    for (const Choice& u : upgrades) {
      bool enough = true;
      for (int k = 0; k < modes; ++k) enough = enough && gained[k] >= need[k];
      if (enough) break;
      m.members[u.member].section = u.section;
      for (int k = 0; k < modes; ++k) gained[k] += u.gain[k];
    }
    // The strength again, sections only growing: stiffer members draw more force.
    std::vector<int> floor(count);
    for (int i = 0; i < count; ++i) floor[i] = m.members[i].section;
    sizing = size_members(m, so, loads, member_catalogue, catalogues, floor);
  }
  apply_combination(m, loads, loads.primary, so.member_weight);
  for (int i = 0; i < count; ++i) out.members_stiffened += m.members[i].section != start[i];
  out.elements_per_member = o.elements_per_member;
  if (!out.buckling.modes.empty()) out.refined_mode = out.buckling.modes[0];
  keep_own_nodes(out.buckling, 6 * m.node_count());
  return out;
}

}  // namespace forcegrid
