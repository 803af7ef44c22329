#pragma once
// Principal stress trajectories (the stress-trajectory paper, §4.2) traced over the FE mesh, evenly spaced in the
// manner of Jobard & Lefer (1997): a curve stops when it comes closer than half the spacing L to
// another of its family; new seeds are placed at distance L beside the curves already drawn.
#include <string>
#include <vector>

#include "forcegrid/trajectories/tensor_field.h"

namespace forcegrid {

struct TraceOptions {
  Family family = Family::dominant;
  double spacing = 16.0;              //!< L between neighbouring trajectories [m]
  double step = 0.25;                 //!< integration step [m] (about a quarter of the FE edge)
  double max_turn_deg = 30.0;         //!< stop (1): direction changes more than this between elements
  double isotropic_tolerance = 0.05;  //!< stop: |N1 - N2| <= this share of max(|N1|, |N2|)
  double max_length = 1e4;            //!< stop: length limit [m]
  double stop_ratio = 0.5;            //!< stop: closer than stop_ratio * L to another curve of the family
  int max_curves = 500;
  std::vector<Vec3> seeds;  //!< manual seeds (3D points); empty: automatic seeding
};

enum class StopReason { boundary, sharp_turn, revisit, isotropic, length, near_curve, closed };
std::string to_string(StopReason r);

struct Trajectory {
  std::vector<Vec3> xyz;   //!< #points on the FE mesh [m]
  std::vector<int> tri;    //!< #points: the FE triangle each point lies in
  std::vector<Vec3> bary;  //!< #points: barycentric coordinates in that triangle
  bool closed = false;     //!< returns to its start (last point = first)
  StopReason stop_start = StopReason::boundary, stop_end = StopReason::boundary;
  double length() const;
};

//! Traces from one point (projected onto the mesh), both ways. `others`: curves of the same family
//! that it must keep clear of (stop_ratio * L).
Trajectory trace_from(const TensorField& f, const Vec3& seed, const TraceOptions& o,
                      const std::vector<Trajectory>& others);

//! Evenly spaced trajectories of one family: manual seeds if given, else automatic seeding.
std::vector<Trajectory> trace_family(const TensorField& f, const TraceOptions& o);

//! Closest point of the mesh to p: triangle and barycentric coordinates.
struct MeshPoint {
  int tri = -1;
  Vec3 bary = Vec3::Zero();
  Vec3 xyz = Vec3::Zero();
};
MeshPoint project_to_mesh(const TensorField& f, const Vec3& p);

}  // namespace forcegrid
