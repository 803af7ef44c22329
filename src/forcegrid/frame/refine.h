#pragma once
// Members cut into equal beam elements for the stability analyses. One cubic element per member
// finds a global mode well but overestimates the load at which a member buckles on its own (+21.6 %
// for a pin-ended member, +0.75 % with two elements, +0.05 % with four; docs/frame.md).
#include <vector>

#include "forcegrid/frame/load_cases.h"

namespace forcegrid {

struct RefinedFrame {
  FrameModel model;  //!< the member's nodes keep their indices; interior nodes follow them
  int elements_per_member = 1;
  //! Element k (0 <= k < elements_per_member) of member i is model.members[i * elements_per_member + k].
  int element(int member, int k) const { return member * elements_per_member + k; }
};

//! m with each member cut into n >= 1 equal elements (same section, orientation and uniform load).
RefinedFrame refine_members(const FrameModel& m, int n);

//! The load cases of loads (on m's nodes and members) on the refined frame r: nodal loads at the
//! frame's own nodes, each member's line load on each of its elements; the same combinations.
LoadSet refine_loads(const LoadSet& loads, const RefinedFrame& r);

}  // namespace forcegrid
