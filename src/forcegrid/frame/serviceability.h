#pragma once
// Serviceability: the largest displacement of every serviceability combination against a limit.
// Where it is exceeded, sections grow where they reduce that displacement most per kilogram, by the
// virtual-work sensitivity of the displacement d = e . u at the worst node (e its direction):
//   d' ~ d - sum_i v_i . (K_i' - K_i) u_i,   K v = e,
// with u_i, v_i member i's end displacements under the combination and the unit load; the members
// whose upgrades remove the excess are taken best first, the strength is checked again (sections only
// grow) and the combinations analysed again, until every displacement is within the limit. The
// estimate holds u fixed and so promises more than a stiffer member gives; each round asks for the
// excess divided by the share of its promise the last round achieved.
#include <string>
#include <vector>

#include "forcegrid/frame/sizing.h"

namespace forcegrid {

struct DeflectionResult {
  double limit = 0;             //!< [m]
  std::vector<double> largest;  //!< #combinations: largest translation [m] (serviceability ones; 0 for others)
  int rounds = 0;               //!< analyses made
  int members_stiffened = 0;
  bool met = true;
  std::string why;  //!< when not met: what stopped the stiffening
};

//! The largest nodal translation of a solution [m], and its node.
double largest_displacement(const FrameSolution& s, int* node = nullptr);

//! Grows m's sections (sized in sizing under loads) until no serviceability combination moves a node
//! farther than limit [m]; sizing is updated with the final analyses.
DeflectionResult stiffen_for_deflection(FrameModel& m, SizingResult& sizing, const LoadSet& loads,
                                        const SizingOptions& so, const std::vector<int>& member_catalogue,
                                        const std::vector<std::vector<int>>& catalogues, double limit,
                                        int max_rounds = 20);

}  // namespace forcegrid
