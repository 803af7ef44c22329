// The co-rotational element's written-out energy gradient against forward automatic differentiation
// (Eigen's AutoDiff module) of the same strain energy: an independent evaluation of the same
// derivative, in deformed states with large rotations, so every term of the chain rule is exercised.
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <unsupported/Eigen/AutoDiff>

#include <cmath>
#include <cstdio>
#include <random>

#include "forcegrid/frame/corotational_element.h"

namespace forcegrid::corotational {
namespace {

using AD = Eigen::AutoDiffScalar<Vec12>;

Eigen::Matrix3d rotation(const Vec3& w) { return Eigen::AngleAxisd(w.norm(), w.normalized()).toRotationMatrix(); }

//! The gradient by automatic differentiation: the energy of the state moved by q = 0, the spins
//! entering through the second-order expansion of exp(w) (its first derivative is exact).
Vec12 automatic_gradient(const Vec3& xa, const Vec3& xb, const Eigen::Matrix3d& Qa, const Eigen::Matrix3d& Qb,
                         const Stiffness& k) {
  Eigen::Matrix<AD, 12, 1> q;
  for (int i = 0; i < 12; ++i) q(i) = AD(0.0, 12, i);
  auto turn = [](const V3<AD>& w, const Eigen::Matrix3d& Q) {
    const M3<AD> S = skew(w);
    M3<AD> E = S + S * S * 0.5;
    for (int i = 0; i < 3; ++i) E(i, i) += 1.0;
    return M3<AD>(E * Q.cast<AD>());
  };
  const V3<AD> pa = xa.cast<AD>() + q.segment<3>(0), pb = xb.cast<AD>() + q.segment<3>(6);
  const Deformation<AD> d = deformation<AD>(pa, pb, turn(q.segment<3>(3), Qa), turn(q.segment<3>(9), Qb), k.L);
  return strain_energy(d, k).derivatives();
}

TEST(CorotationalElement, WrittenOutGradientEqualsAutomaticDifferentiation) {
  std::mt19937 random(7);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  auto vec = [&] { return Vec3(unit(random), unit(random), unit(random)); };
  // A rectangular hollow section of 3 m: EA, GJ, EIy, EIz [kN, kN m^2], its unstressed length.
  const Stiffness k{2.1e8 * 4.5e-3, 8.1e7 * 2.2e-5, 2.1e8 * 2.4e-5, 2.1e8 * 8.0e-6, 3.0};
  double worst = 0;
  for (int trial = 0; trial < 200; ++trial) {
    // The element turned as a whole by up to 180 degrees, then stretched by up to 5 % and its ends
    // turned against the chord by up to 0.6 rad: states far from the initial one.
    const Eigen::Matrix3d whole = rotation(3.1 * vec());
    const Vec3 xa = 2.0 * vec();
    const Vec3 xb = xa + whole.col(0) * k.L * (1 + 0.05 * unit(random));
    const Eigen::Matrix3d Qa = rotation(0.6 * vec()) * whole, Qb = rotation(0.6 * vec()) * whole;
    const Vec12 written = energy_gradient(xa, xb, Qa, Qb, k), automatic = automatic_gradient(xa, xb, Qa, Qb, k);
    const double error = (written - automatic).norm() / automatic.norm();
    worst = std::max(worst, error);
    ASSERT_LT(error, 1e-10) << "trial " << trial;
  }
  std::printf("[ value    ] largest |g - g_AD| / |g_AD| = %.2e in 200 states\n", worst);
}

}  // namespace
}  // namespace forcegrid::corotational
