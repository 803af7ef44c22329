#include "forcegrid/quadgrid/curvature_lines.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

#include "forcegrid/core/errors.h"
#include "forcegrid/trajectories/trace.h"

namespace forcegrid {

Eigen::Matrix3d curvature_tensor(const Face& face, const Vec2& uv) {
  Vec3 p, ru, rv;
  face.derivatives(uv, p, ru, rv);
  const Vec3 n = ru.cross(rv);
  if (n.squaredNorm() == 0) return Eigen::Matrix3d::Zero();
  const Vec3 unit = n.normalized();
  const Vec2 range = face.uv_max() - face.uv_min();
  const double hu = 1e-4 * range.x(), hv = 1e-4 * range.y();
  Vec3 q, ru_a, rv_a, ru_b, rv_b, ru_c, rv_c, ru_d, rv_d;
  face.derivatives(uv + Vec2(hu, 0), q, ru_a, rv_a);
  face.derivatives(uv - Vec2(hu, 0), q, ru_b, rv_b);
  face.derivatives(uv + Vec2(0, hv), q, ru_c, rv_c);
  face.derivatives(uv - Vec2(0, hv), q, ru_d, rv_d);
  const Vec3 ruu = (ru_a - ru_b) / (2 * hu), rvv = (rv_c - rv_d) / (2 * hv);
  const Vec3 ruv = 0.5 * ((ru_c - ru_d) / (2 * hv) + (rv_a - rv_b) / (2 * hu));
  Eigen::Matrix2d first, second;
  first << ru.dot(ru), ru.dot(rv), ru.dot(rv), rv.dot(rv);
  second << ruu.dot(unit), ruv.dot(unit), ruv.dot(unit), rvv.dot(unit);
  // Principal curvatures and directions: second v = k first v.
  Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::Matrix2d> eig(second, first);
  if (eig.info() != Eigen::Success) return Eigen::Matrix3d::Zero();
  Eigen::Matrix3d c = Eigen::Matrix3d::Zero();
  for (int k = 0; k < 2; ++k) {
    const Vec3 t = (eig.eigenvectors()(0, k) * ru + eig.eigenvectors()(1, k) * rv).normalized();
    c += eig.eigenvalues()(k) * t * t.transpose();
  }
  return c;
}

std::array<std::vector<Vec2>, 2> curvature_guides(const Face& face, const DiscreteSurface& cut) {
  TensorField f;
  f.xyz = cut.xyz;
  f.uv = cut.uv;
  f.triangles = cut.triangles;
  double largest = 0;
  for (const Vec2& uv : cut.uv) {
    f.N.push_back(curvature_tensor(face, face.wrap(uv)));
    largest = std::max(largest, f.N.back().norm());
  }
  // Round-off has no direction: curvature differences below a millionth of the largest are none.
  f.isotropic_floor = 1e-6 * largest;
  f.build_neighbours();
  // From the vertex nearest the middle of the face's parameters.
  const Vec2 middle = 0.5 * (face.uv_min() + face.uv_max());
  int seed = 0;
  for (int v = 1; v < cut.vertex_count(); ++v)
    if ((face.wrap(cut.uv[v]) - middle).squaredNorm() < (face.wrap(cut.uv[seed]) - middle).squaredNorm()) seed = v;
  double edge = 0;
  for (const auto& t : cut.triangles) edge += (cut.xyz[t[1]] - cut.xyz[t[0]]).norm() / double(cut.triangles.size());
  std::array<std::vector<Vec2>, 2> guides;
  for (int k = 0; k < 2; ++k) {
    TraceOptions o;
    o.family = k == 0 ? Family::n1 : Family::n2;
    o.step = 0.5 * edge;
    o.spacing = 1e9;  // alone: no other curve to keep clear of
    const Trajectory line = trace_from(f, cut.xyz[seed], o, {});
    for (size_t i = 0; i < line.xyz.size(); ++i) {
      const auto& tri = cut.triangles[line.tri[i]];
      guides[k].push_back(line.bary[i][0] * cut.uv[tri[0]] + line.bary[i][1] * cut.uv[tri[1]] +
                          line.bary[i][2] * cut.uv[tri[2]]);
    }
    if (guides[k].size() < 2)
      throw InvalidInput(
          "quadgrid.guide_lines = \"curvature\": the surface has no principal curvature lines through its middle "
          "(it curves alike in every direction there, as a sphere or a plane does); give guide_lines or "
          "guide_lines_uv");
  }
  return guides;
}

}  // namespace forcegrid
