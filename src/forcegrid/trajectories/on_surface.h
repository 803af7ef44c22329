#pragma once
// Trajectories carried from the FE mesh onto the exact surface (the stress-trajectory paper, eq. 3): each polyline
// mapped to (u,v) through the mesh (barycentric), joined across the seam, faired (end points kept), resampled by 3D arc
// length and evaluated on the surface, and cut where it turns sharply.
#include <vector>

#include "forcegrid/geometry/face.h"
#include "forcegrid/trajectories/trace.h"

namespace forcegrid {

struct SurfaceCurve {
  std::vector<Vec2> uv;   //!< #points, continuous across a seam (may leave the period range)
  std::vector<Vec3> xyz;  //!< #points on the exact surface [m]
  bool closed = false;    //!< last point = first point
  Family family = Family::dominant;
  //! Largest angle between a chord and the field direction; the end chords of a curve that stopped
  //! at a sharp turn or an isotropic point are left out (the field has no direction there).
  double max_field_deviation_deg = 0;
  StopReason stop_start = StopReason::boundary, stop_end = StopReason::boundary;
  double max_turn_deg = 0;  //!< largest angle between consecutive chords
  double length() const;
};

struct SurfaceCurveOptions {
  double resample_step = 0.5;  //!< distance between points [m]
  int fairing_iterations = 3;  //!< Laplacian passes in (u,v), factor 1/2, ends fixed
  //! A curve is cut where consecutive chords turn by more than this (near a pole, the mapping through
  //! (u,v) can fold a curve); the pieces end with StopReason::sharp_turn, and pieces shorter than
  //! two resample steps are dropped.
  double max_turn_deg = 30.0;
};

//! fe_uv: #FE nodes (u,v) of the mesh the field lives on.
std::vector<SurfaceCurve> to_surface(const Face& face, const TensorField& field, const std::vector<Trajectory>& curves,
                                     Family family, const SurfaceCurveOptions& options);

struct SpacingStats {
  double min = 0, mean = 0;  //!< per curve, the median distance to the nearest other curve [m]
};
//! Spacing between the curves of one family (curves with no neighbour are skipped).
SpacingStats curve_spacing(const std::vector<SurfaceCurve>& curves);

}  // namespace forcegrid
