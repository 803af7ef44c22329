#pragma once
// Which rigid-body motions a set of supports leaves free: the check that turns a singular stiffness
// matrix into a clear message (shell analysis and frame).
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "forcegrid/core/types.h"

namespace forcegrid {

//! The rigid-body motions (3 translations, 3 rotations about the centroid) of the nodes xyz that no
//! restraint holds, in words ("translation along x", ...); empty when the supports hold them all.
//! fixed: 6 #nodes flags (ux uy uz rx ry rz held); skew: (node, direction) translations held.
std::vector<std::string> free_rigid_motions(const std::vector<Vec3>& xyz, const std::vector<std::uint8_t>& fixed,
                                            const std::vector<std::pair<int, Vec3>>& skew = {});

}  // namespace forcegrid
