#include "forcegrid/frame/stiffening.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>

#include "forcegrid/frame/refine.h"

namespace forcegrid {
namespace {

//! The strain energy phi^T K_e phi of member i's elements, summed, split by the section property it
//! is proportional to (the element stiffness is linear in A, Iy, Iz and J): a section's energy is
//! A parts[0] + Iy parts[1] + Iz parts[2] + J parts[3].
using EnergyParts = std::array<double, 4>;
EnergyParts member_mode_energy(const RefinedFrame& r, int i, const Eigen::VectorXd& phi) {
  const FrameModel& f = r.model;
  static const std::array<Section, 4> unit = [] {
    std::array<Section, 4> u;
    u[0].A = u[1].Iy = u[2].Iz = u[3].J = 1;
    return u;
  }();
  EnergyParts parts{};
  for (int k = 0; k < r.elements_per_member; ++k) {
    const FrameMember& e = f.members[r.element(i, k)];
    const double L = (f.xyz[e.b] - f.xyz[e.a]).norm();
    const Mat12 T = beam_rotation(member_axes(f.xyz[e.a], f.xyz[e.b], e.y_hint));
    Vec12 ug;
    ug << phi.segment<6>(6 * e.a), phi.segment<6>(6 * e.b);
    const Vec12 ul = T * ug;
    for (int p = 0; p < 4; ++p) parts[p] += ul.dot(beam_stiffness_local(unit[p], f.material, L) * ul);
  }
  return parts;
}

double energy_of(const EnergyParts& parts, const Section& s) {
  return s.A * parts[0] + s.Iy * parts[1] + s.Iz * parts[2] + s.J * parts[3];
}

//! The modes cut to the frame's own nodes (the refined frame's come first, refine.h).
void keep_own_nodes(BucklingResult& b, Eigen::Index own) {
  for (auto& phi : b.modes) phi.conservativeResize(own);
  if (b.mode.size()) b.mode.conservativeResize(own);
}

//! The modes below the target, of every combination, and the share need_k = target / lambda_k - 1
//! of its strain energy each must gain.
struct ShortModes {
  std::vector<const Eigen::VectorXd*> modes;
  std::vector<double> need;
};

ShortModes short_modes(const std::vector<BucklingResult>& by_combination, const std::vector<int>& combinations,
                       double target) {
  ShortModes s;
  for (int c : combinations)
    for (size_t k = 0; k < by_combination[c].modes.size(); ++k)
      if (by_combination[c].factors[k] < target) {
        s.modes.push_back(&by_combination[c].modes[k]);
        s.need.push_back(target / by_combination[c].factors[k] - 1.0);
      }
  return s;
}

//! The strain energy each short mode has in each member, split by section property, and in all.
struct ModeEnergies {
  std::vector<std::vector<EnergyParts>> parts;  //!< [mode][member]
  std::vector<std::vector<double>> now;         //!< [mode][member] with the member's section
  std::vector<double> total;                    //!< [mode]
  //! The share dU_ik / U_k of mode k's energy that member i adds by taking section s.
  double gain(int k, int i, const Section& s) const { return (energy_of(parts[k][i], s) - now[k][i]) / total[k]; }
};

ModeEnergies mode_energies(const FrameModel& m, const RefinedFrame& refined, const ShortModes& short_of) {
  const int count = static_cast<int>(m.members.size());
  const int modes = static_cast<int>(short_of.modes.size());
  ModeEnergies e{std::vector<std::vector<EnergyParts>>(modes, std::vector<EnergyParts>(count)),
                 std::vector<std::vector<double>>(modes, std::vector<double>(count)), std::vector<double>(modes, 0.0)};
  for (int k = 0; k < modes; ++k)
    for (int i = 0; i < count; ++i) {
      e.parts[k][i] = member_mode_energy(refined, i, *short_of.modes[k]);
      e.now[k][i] = energy_of(e.parts[k][i], m.sections[m.members[i].section]);
      e.total[k] += e.now[k][i];
    }
  return e;
}

//! Takes the upgrades in order until every short mode has gained its need.
void take_upgrades(FrameModel& m, const std::vector<Upgrade>& upgrades, const ModeEnergies& e,
                   const std::vector<double>& need) {
  std::vector<double> gained(need.size(), 0.0);
  for (const Upgrade& u : upgrades) {
    bool enough = true;
    for (size_t k = 0; k < need.size(); ++k) enough = enough && gained[k] >= need[k];
    if (enough) break;
    m.members[u.member].section = u.section;
    for (size_t k = 0; k < need.size(); ++k) gained[k] += e.gain(static_cast<int>(k), u.member, m.sections[u.section]);
  }
}

}  // namespace

BucklingResult refined_buckling(const FrameModel& m, int n, int modes) {
  RefinedFrame r = refine_members(m, n);
  BucklingResult b = buckling_factor(r.model, solve_frame(r.model), modes);
  keep_own_nodes(b, 6 * m.node_count());
  return b;
}

bool stiffening_of_one(const StiffeningResult& joint, int c, double target, StiffeningResult& out) {
  if (!joint.met && !joint.exhausted) return false;
  out = joint;
  out.critical = c;
  out.buckling = joint.by_combination[c];
  out.refined_mode = (*joint.refined)[c].mode;
  out.met = !(out.buckling.factor < target);
  out.exhausted = !out.met;
  if (out.met) out.why.clear();
  return true;
}

StiffeningResult stiffen_for_buckling(FrameModel& m, SizingResult& sizing, const LoadSet& loads, int combination,
                                      const SizingOptions& so, const std::vector<int>& member_catalogue,
                                      const std::vector<std::vector<int>>& catalogues, const StiffeningOptions& o,
                                      const StiffeningResult* known) {
  return stiffen_for_buckling(m, sizing, loads, std::vector<int>{combination}, so, member_catalogue, catalogues, o,
                              known);
}

StiffeningResult stiffen_for_buckling(FrameModel& m, SizingResult& sizing, const LoadSet& loads,
                                      const std::vector<int>& combinations, const SizingOptions& so,
                                      const std::vector<int>& member_catalogue,
                                      const std::vector<std::vector<int>>& given, const StiffeningOptions& o,
                                      const StiffeningResult* known) {
  StiffeningResult out;
  const std::vector<std::vector<int>> catalogues = sorted_catalogues(m, given);
  const int count = static_cast<int>(m.members.size());
  const std::vector<double> length = member_lengths(m);
  std::vector<int> start(count);
  for (int i = 0; i < count; ++i) start[i] = m.members[i].section;
  out.by_combination.assign(loads.combinations.size(), {});
  for (out.rounds = 1;; ++out.rounds) {
    // Each combination's lowest modes (one factorisation for the linear analyses, one for the
    // eigenproblems); the one of the lowest lambda_cr is the frame's.
    const RefinedFrame refined = refine_members(m, o.elements_per_member);
    std::vector<BucklingResult> found;
    const bool reuse =
        out.rounds == 1 && known && known->refined && known->elements_per_member == o.elements_per_member &&
        std::all_of(combinations.begin(), combinations.end(),
                    [&](int c) { return static_cast<int>((*known->refined)[c].modes.size()) >= std::max(1, o.modes); });
    if (reuse) {
      for (int c : combinations) found.push_back((*known->refined)[c]);
    } else {
      const std::vector<FrameSolution> states =
          solve_combinations(refined.model, refine_loads(loads, refined), so.member_weight);
      std::vector<const FrameSolution*> chosen;
      for (int c : combinations) chosen.push_back(&states[c]);
      found = buckling_factors(refined.model, chosen, o.modes);
      ++out.analyses;
    }
    bool converged = true;
    out.critical = -1;
    for (size_t k = 0; k < combinations.size(); ++k) {
      const int c = combinations[k];
      out.by_combination[c] = found[k];
      converged = converged && found[k].converged && !found[k].modes.empty();
      if (out.critical < 0 || found[k].factor < out.by_combination[out.critical].factor) out.critical = c;
    }
    out.buckling = out.by_combination[out.critical];
    const double lambda = out.buckling.factor;
    if (!(lambda < o.buckling_factor_min)) {
      out.met = true;
      break;
    }
    if (!converged) {
      out.why = "the buckling analysis did not converge";
      break;
    }
    if (out.rounds >= o.max_rounds) {
      char text[160];
      std::snprintf(text, sizeof text, "%d rounds of stiffening reached lambda_cr %.3g", o.max_rounds, lambda);
      out.why = text;
      break;
    }
    // Every mode below the target, of every combination, must rise: mode k by the share
    // need_k = target / lambda_k - 1 of its strain energy U_k.
    const ShortModes short_of = short_modes(out.by_combination, combinations, o.buckling_factor_min);
    // A member's upgrade adds dU_ik / U_k to mode k; its value is the sum of those over the short
    // modes, each against its need. The energies depend on the sections alone, not on the loads.
    const ModeEnergies energies = mode_energies(m, refined, short_of);
    auto value = [&](int i, const Section& s) {
      double score = 0;
      for (size_t k = 0; k < short_of.need.size(); ++k)
        score += energies.gain(static_cast<int>(k), i, s) / short_of.need[k];
      return score;
    };
    const std::vector<Upgrade> upgrades = upgrades_by_value(m, catalogues, member_catalogue, length, value);
    if (upgrades.empty()) {
      out.why = "no section in the catalogue is stiffer than those the lowest modes bend";
      out.exhausted = true;
      break;
    }
    take_upgrades(m, upgrades, energies, short_of.need);
    // The strength again, sections only growing: stiffer members draw more force.
    std::vector<int> floor(count);
    for (int i = 0; i < count; ++i) floor[i] = m.members[i].section;
    sizing = size_members(m, so, loads, member_catalogue, catalogues, floor);
  }
  apply_combination(m, loads, loads.primary, so.member_weight);
  for (int i = 0; i < count; ++i) out.members_stiffened += m.members[i].section != start[i];
  out.elements_per_member = o.elements_per_member;
  out.refined = std::make_shared<const std::vector<BucklingResult>>(out.by_combination);
  for (int c : combinations) keep_own_nodes(out.by_combination[c], 6 * m.node_count());
  out.refined_mode = (*out.refined)[out.critical].mode;
  out.buckling = out.by_combination[out.critical];
  return out;
}

}  // namespace forcegrid
