#pragma once
// One co-rotational beam element (corotational.h): its deformational quantities, its strain energy,
// and the energy's gradient by the freedoms (dxa, wa, dxb, wb). The deformation and the energy are
// templates so that a test can differentiate them automatically and check the written-out gradient.
#include <Eigen/Dense>

#include "forcegrid/frame/beam_element.h"

namespace forcegrid::corotational {

template <class T>
using V3 = Eigen::Matrix<T, 3, 1>;
template <class T>
using M3 = Eigen::Matrix<T, 3, 3>;

template <class T>
M3<T> skew(const V3<T>& w) {
  M3<T> S;
  const T zero = w.x() * 0.0;
  S << zero, -w.z(), w.y(), w.z(), zero, -w.x(), -w.y(), w.x(), zero;
  return S;
}

//! Stiffness constants of one element.
struct Stiffness {
  double EA, GJ, EIy, EIz, L;
};

//! The element's deformational quantities: chord elongation, end rotations relative to the
//! co-rotated frame (local axes), and that frame.
template <class T>
struct Deformation {
  T stretch;
  V3<T> ta, tb;
  M3<T> frame;
};

//! The scale that turns a = axial(D - D^T) = 2 sin(t) n into the rotation vector t n of D: the
//! blend (sin t + 2 (2 tan(t / 2))) / 3 n = a (1/6 + 4 / (3 (1 + tr D))), exact within t^5 / 120.
template <class T>
T rotation_scale(const T& trace) {
  return 1.0 / 6.0 + 4.0 / (3.0 * (1.0 + trace));
}

//! Deformation with the ends at xa, xb and end triads Qa, Qb (columns: the element's axes carried by
//! each node's rotation). The co-rotated frame: x along the chord, y the mean of the end triads'
//! y axes made normal to it.
template <class T>
Deformation<T> deformation(const V3<T>& xa, const V3<T>& xb, const M3<T>& Qa, const M3<T>& Qb, double L) {
  Deformation<T> d;
  const V3<T> chord = xb - xa;
  const T l = sqrt(chord.squaredNorm());
  const V3<T> e1 = chord / l;
  const V3<T> p = (Qa.col(1) + Qb.col(1)) * 0.5;
  V3<T> e2 = p - e1 * p.dot(e1);
  e2 /= sqrt(e2.squaredNorm());
  const V3<T> e3 = e1.cross(e2);
  d.frame.col(0) = e1;
  d.frame.col(1) = e2;
  d.frame.col(2) = e3;
  auto relative = [&](const M3<T>& Q) {
    const M3<T> D = d.frame.transpose() * Q;
    const V3<T> a(D(2, 1) - D(1, 2), D(0, 2) - D(2, 0), D(1, 0) - D(0, 1));
    return V3<T>(a * rotation_scale<T>(D.trace()));
  };
  d.ta = relative(Qa);
  d.tb = relative(Qb);
  d.stretch = l - L;
  return d;
}

//! The axial strain of the shallow-beam theory, per bending plane (2 ta^2 - ta tb + 2 tb^2) / 30.
template <class T>
T axial_strain(const Deformation<T>& d, double L) {
  auto plane = [](const T& a, const T& b) { return (2.0 * a * a - a * b + 2.0 * b * b) / 30.0; };
  return d.stretch / L + plane(d.ta.y(), d.tb.y()) + plane(d.ta.z(), d.tb.z());
}

template <class T>
T strain_energy(const Deformation<T>& d, const Stiffness& k) {
  const T eps = axial_strain(d, k.L);
  auto bend = [](const T& a, const T& b) { return 2.0 * (a * a + a * b + b * b); };
  const T twist = d.tb.x() - d.ta.x();
  return (0.5 * k.EA * k.L) * eps * eps + (0.5 * k.GJ / k.L) * twist * twist +
         (k.EIy / k.L) * bend(d.ta.y(), d.tb.y()) + (k.EIz / k.L) * bend(d.ta.z(), d.tb.z());
}

//! The energy's derivatives by the deformational quantities: by the stretch (the axial force N) and
//! by the end rotations (the end moments: the bending and the axial parts; x: the torque).
struct EnergyDerivatives {
  double N;
  Vec3 by_ta, by_tb;
};
EnergyDerivatives energy_derivatives(const Deformation<double>& d, const Stiffness& k);

//! The energy's gradient by (dxa, wa, dxb, wb) in the state (xa, xb, Qa, Qb), a spin w moving a
//! triad Q to exp(w) Q: the chain rule through the frame and the end rotations written out.
Vec12 energy_gradient(const Vec3& xa, const Vec3& xb, const Eigen::Matrix3d& Qa, const Eigen::Matrix3d& Qb,
                      const Stiffness& k);

}  // namespace forcegrid::corotational
