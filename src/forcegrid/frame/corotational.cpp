#include "forcegrid/frame/corotational.h"

#include <cmath>

#include "forcegrid/core/parallel.h"
#include "forcegrid/frame/corotational_element.h"

namespace forcegrid {
namespace {

using corotational::axial_strain;
using corotational::Deformation;
using corotational::deformation;
using corotational::energy_gradient;
using corotational::skew;
using corotational::Stiffness;

Eigen::Matrix3d exp_map(const Vec3& w) {
  const double t = w.norm();
  const Eigen::Matrix3d S = skew<double>(w);
  if (t < 1e-12) return Eigen::Matrix3d::Identity() + S;
  return Eigen::Matrix3d::Identity() + std::sin(t) / t * S + (1 - std::cos(t)) / (t * t) * S * S;
}

Vec3 log_map(const Eigen::Matrix3d& R) {
  const double c = std::clamp((R.trace() - 1) / 2, -1.0, 1.0), t = std::acos(c);
  const Vec3 a(R(2, 1) - R(1, 2), R(0, 2) - R(2, 0), R(1, 0) - R(0, 1));
  if (t < 1e-9) return 0.5 * a;
  return t / (2 * std::sin(t)) * a;
}

}  // namespace

FrameState::FrameState(const FrameModel& m) : x(m.xyz), R(m.xyz.size(), Eigen::Matrix3d::Identity()) {}

Eigen::VectorXd FrameState::displacements(const FrameModel& m) const {
  Eigen::VectorXd u = Eigen::VectorXd::Zero(6 * m.node_count());
  for (int i = 0; i < m.node_count(); ++i) {
    u.segment<3>(6 * i) = x[i] - m.xyz[i];
    u.segment<3>(6 * i + 3) = log_map(R[i]);
  }
  return u;
}

void FrameState::advance(const Eigen::VectorXd& du) {
  for (size_t i = 0; i < x.size(); ++i) {
    x[i] += du.segment<3>(6 * i);
    R[i] = exp_map(du.segment<3>(6 * i + 3)) * R[i];
  }
}

CorotationalFrame::CorotationalFrame(const FrameModel& m) : model_(m) {
  load_ = load_vector(m, &equivalent_);
  for (const FrameMember& e : m.members) {
    axes_.push_back(member_axes(m.xyz[e.a], m.xyz[e.b], e.y_hint).transpose());
    length_.push_back((m.xyz[e.b] - m.xyz[e.a]).norm());
  }
}

namespace {

Stiffness stiffness_of(const FrameModel& m, const FrameMember& e, double L) {
  const Section& s = m.sections.at(e.section);
  return {m.material.E * s.A, m.material.G * s.J, m.material.E * s.Iy, m.material.E * s.Iz, L};
}

}  // namespace

Eigen::VectorXd CorotationalFrame::internal_forces(const FrameState& s) const {
  const FrameModel& m = model_;
  // Each element's gradient on the machine's cores, summed in element order.
  std::vector<Vec12> g(m.members.size());
  parallel_ranges(m.members.size(), 512, [&](size_t begin, size_t end) {
    for (size_t i = begin; i < end; ++i) {
      const FrameMember& e = m.members[i];
      g[i] =
          energy_gradient(s.x[e.a], s.x[e.b], s.R[e.a] * axes_[i], s.R[e.b] * axes_[i], stiffness_of(m, e, length_[i]));
    }
  });
  Eigen::VectorXd f = Eigen::VectorXd::Zero(6 * m.node_count());
  for (size_t i = 0; i < m.members.size(); ++i) {
    f.segment<6>(6 * m.members[i].a) += g[i].head<6>();
    f.segment<6>(6 * m.members[i].b) += g[i].tail<6>();
  }
  return f;
}

Mat12 CorotationalFrame::element_tangent(size_t i, const FrameState& s, bool consistent) const {
  const FrameModel& m = model_;
  const FrameMember& e = m.members[i];
  const Eigen::Matrix3d Qa = s.R[e.a] * axes_[i], Qb = s.R[e.b] * axes_[i];
  const Stiffness k = stiffness_of(m, e, length_[i]);
  Eigen::Matrix<double, 12, 12> H;
  if (consistent) {
    // Each freedom moved by +-h: the end's point by h along an axis, or its triad by exp(h axis).
    // The gradients there are by spins at the moved triads, which differ from the derivatives by
    // the freedoms by -(h / 2) axis x g in the turned end's spin rows: a skew block S(g) / 2 in the
    // quotient, which the symmetric mean removes.
    auto moved = [&](int j, double h) {
      Vec3 xa = s.x[e.a], xb = s.x[e.b];
      Eigen::Matrix3d A = Qa, B = Qb;
      const Vec3 step = h * Vec3::Unit(j % 3);
      if (j < 3)
        xa += step;
      else if (j < 6)
        A = exp_map(step) * Qa;
      else if (j < 9)
        xb += step;
      else
        B = exp_map(step) * Qb;
      return energy_gradient(xa, xb, A, B, k);
    };
    for (int j = 0; j < 12; ++j) {
      const double h = j % 6 < 3 ? 1e-7 * length_[i] : 1e-7;
      H.col(j) = (moved(j, h) - moved(j, -h)) / (2 * h);
    }
    H = 0.5 * (H + H.transpose()).eval();
  } else {
    const Deformation<double> d = deformation<double>(s.x[e.a], s.x[e.b], Qa, Qb, k.L);
    const Section& sec = m.sections.at(e.section);
    const Mat12 local = beam_stiffness_local(sec, m.material, k.L) +
                        beam_geometric_stiffness_local(sec, k.EA * axial_strain(d, k.L), k.L + d.stretch);
    // T^T local T block by block: T is the co-rotated axes (rows) on each of the four 3-blocks.
    const Eigen::Matrix3d& F = d.frame;  // columns: the axes
    for (int a = 0; a < 4; ++a)
      for (int b = 0; b < 4; ++b) H.block<3, 3>(3 * a, 3 * b) = F * local.block<3, 3>(3 * a, 3 * b) * F.transpose();
  }
  return H;
}

Eigen::SparseMatrix<double> CorotationalFrame::tangent(const FrameState& s, bool consistent) const {
  const FrameModel& m = model_;
  std::vector<Mat12> tangents(m.members.size());
  parallel_ranges(m.members.size(), 512, [&](size_t begin, size_t end) {
    for (size_t i = begin; i < end; ++i) tangents[i] = element_tangent(i, s, consistent);
  });
  std::vector<Eigen::Triplet<double>> trip;
  trip.reserve(m.members.size() * 144);
  for (size_t i = 0; i < m.members.size(); ++i) {
    const FrameMember& e = m.members[i];
    const Mat12& H = tangents[i];
    const int base[2] = {6 * e.a, 6 * e.b};
    for (int a = 0; a < 12; ++a)
      for (int b = 0; b < 12; ++b) trip.emplace_back(base[a / 6] + a % 6, base[b / 6] + b % 6, H(a, b));
  }
  Eigen::SparseMatrix<double> K(6 * m.node_count(), 6 * m.node_count());
  K.setFromTriplets(trip.begin(), trip.end());
  return K;
}

std::vector<MemberForces> CorotationalFrame::member_forces(const FrameState& s) const {
  const FrameModel& m = model_;
  std::vector<MemberForces> out;
  out.reserve(m.members.size());
  for (size_t i = 0; i < m.members.size(); ++i) {
    const FrameMember& e = m.members[i];
    const Stiffness k = stiffness_of(m, e, length_[i]);
    const Deformation<double> d =
        deformation<double>(s.x[e.a], s.x[e.b], s.R[e.a] * axes_[i], s.R[e.b] * axes_[i], k.L);
    const corotational::EnergyDerivatives by = corotational::energy_derivatives(d, k);
    const double N = by.N, L = k.L, T = by.by_tb.x();
    const double Mya = by.by_ta.y(), Myb = by.by_tb.y(), Mza = by.by_ta.z(), Mzb = by.by_tb.z();
    Vec12 local;
    local << -N, (Mza + Mzb) / L, -(Mya + Myb) / L, -T, Mya, Mza, N, -(Mza + Mzb) / L, (Mya + Myb) / L, T, Myb, Mzb;
    out.push_back(forcegrid::member_forces(local - equivalent_[i], axes_[i].transpose() * e.load, L));
  }
  return out;
}

}  // namespace forcegrid
