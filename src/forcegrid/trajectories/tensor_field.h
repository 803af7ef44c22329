#pragma once
// A symmetric tensor field on a triangle mesh (the membrane forces of the shell analysis): one 3D
// tensor per node, interpolated linearly inside each triangle. Principal directions are taken of
// the interpolated tensor, never interpolated themselves.
#include <array>
#include <unordered_map>
#include <vector>

#include <Eigen/Dense>

#include "forcegrid/core/types.h"

namespace forcegrid {

enum class Family { n1, n2, dominant };

struct TensorField {
  std::vector<Vec3> xyz;                      //!< #nodes [m]
  std::vector<Vec2> uv;                       //!< #nodes surface parameters (may be empty)
  std::vector<std::array<int, 3>> triangles;  //!< #triangles
  std::vector<Eigen::Matrix3d> N;             //!< #nodes tensors [kN/m]
  //! [kN/m]: where N1 - N2 is at most this, the field counts as isotropic whatever its own size
  //! (a field judged against the load scale: round-off has no direction).
  double isotropic_floor = 0;

  //! Neighbour across edge k (between corners k and k+1) of each triangle, -1 on the boundary.
  std::vector<std::array<int, 3>> neighbours;
  //! Builds neighbours and the buckets of triangles that project_to_mesh searches.
  void build_neighbours();

  //! Triangles by the cells of a uniform 3D grid that their bounding boxes touch (about one
  //! triangle per cell), for point location; empty until build_neighbours.
  struct Buckets {
    double cell = 1.0;
    Vec3 origin = Vec3::Zero();
    std::array<long, 3> extent{0, 0, 0};  //!< cells along x, y, z
    std::unordered_map<long long, std::vector<int>> cells;
  } buckets;
};

//! The bucket holding p, and the key of a bucket in Buckets::cells.
std::array<long, 3> bucket_of(const TensorField::Buckets& b, const Vec3& p);
long long bucket_key(const std::array<long, 3>& cell);

//! The principal values of the field in triangle t at barycentric point b, in the triangle's
//! plane, and the unit direction of the chosen family there (sign arbitrary). Returns false where
//! the field is isotropic: N1 - N2 <= max(isotropic_tolerance * max(|N1|, |N2|), f.isotropic_floor).
bool principal_direction(const TensorField& f, int t, const Vec3& b, Family family, double isotropic_tolerance,
                         Vec3& direction, double* n1 = nullptr, double* n2 = nullptr);

}  // namespace forcegrid
