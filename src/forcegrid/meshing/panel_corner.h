#pragma once
// The angle inside a panel at one of its corners, for telling a panel that can be left whole (no
// reflex corner) from one that cannot.
#include <cmath>

#include "forcegrid/core/types.h"

namespace forcegrid {

//! The angle inside a counter-clockwise polygon (about the normal n) at corner v, between its sides
//! to u (the corner before) and to w (the one after): in [0, 2 pi), above pi at a reflex corner.
inline double inner_angle(const Vec3& u, const Vec3& v, const Vec3& w, const Vec3& n) {
  const Vec3 back = u - v, ahead = w - v;
  const double a = std::atan2(ahead.cross(back).dot(n), back.dot(ahead));
  return a >= 0 ? a : a + 2.0 * M_PI;
}

//! A corner of a panel's outline counts as one where the outline turns by more than 20 degrees
//! (an angle inside below 160 degrees); a node on a straight side does not.
constexpr double kMaxSideAngle = M_PI - 20.0 * M_PI / 180.0;

//! The largest angle inside a panel left whole: straight, and 10 degrees of slack for a corner that
//! only a division of a side or a line ending on it made.
constexpr double kMaxPanelAngle = M_PI + 10.0 * M_PI / 180.0;

}  // namespace forcegrid
