#pragma once
// Nearest points on a face's boundary edges, from dense samples refined on the exact edge curve:
// where a trajectory meets the boundary, and where it crosses a seam.
#include <vector>

#include "forcegrid/geometry/face.h"

namespace forcegrid {

struct BoundaryHit {
  int loop = -1, edge = -1;  //!< loop index and edge position in it; -1: nothing found
  double t = 0.0;            //!< edge curve parameter
  Vec3 xyz = Vec3::Zero();
  Vec2 uv = Vec2::Zero();
  double distance = 1e300;  //!< [m] in 3D, or in (u,v) for nearest_on_seam
};

class BoundaryLocator {
 public:
  //! spacing: distance between the samples [m].
  BoundaryLocator(const Face& face, double spacing);

  //! The point of a real boundary edge (no seam, no pole) nearest to x in 3D.
  BoundaryHit nearest(const Vec3& x) const;
  //! The point of a seam edge (either side) nearest to uv in the parameter plane.
  BoundaryHit nearest_on_seam(const Vec2& uv) const;
  //! The other side of the seam edge at position edge of loop (-1 if it has none).
  int seam_twin(int loop, int edge) const;

 private:
  struct Sample {
    int loop, edge;
    double t;
    Vec3 xyz;
    Vec2 uv;
  };
  const Face& face_;
  std::vector<Sample> real_, seam_;
  BoundaryHit refine(const Sample& s, double dt, bool in_uv, const Vec3& x, const Vec2& uv) const;
};

}  // namespace forcegrid
