/// Subproblem 2, two circles: rotate p1 about k1 and p2 about k2 until they meet.
#pragma once

#include "geoik/rot.hpp"
#include "geoik/sp1.hpp"
#include "geoik/sp4.hpp"

namespace geoik {

/// Subproblem 2: two circles.
///
/// Problem: find (theta1, theta2) with R(k1, theta1) p1 = R(k2, theta2) p2.
/// The meeting point x lies on both circles, so k2.x = k2.p2 and ||x|| = ||p2||; with
///   x = R(k1, theta1) p1 and equal lengths that is Subproblem 4 for theta1:
///   k2^T R(k1, theta1) p1 = k2.p2. Each theta1 then fixes theta2 by
///   Subproblem 1, theta2 = sp1(p2, R(k1, theta1) p1, k2), so the pairs never get crossed.
/// Fallback: rotations keep lengths, so p1 and p2 are first scaled to unit length; theta1
///   minimises |k2^T R(k1, theta1) p1_hat - k2.p2_hat| and theta2 brings p2_hat nearest to
///   R(k1, theta1) p1_hat. For two circles that do not meet, both closest points lie in the
///   plane of k1 and k2, which is where that pair is. is_ls is true if the circles do not
///   meet or ||p1|| != ||p2|| (beyond tol<T>() times the lengths).
/// Count and order: exact, two pairs (equal at a tangency) in the order of Subproblem 4's
///   roots for theta1; least-squares, one pair.
/// Ill-posed: k1 parallel to k2 (one-parameter family: theta1 = 0), p1 on k1 or p2 on k2.
/// Inputs: p1, p2 3-vectors (nonzero); k1, k2 unit vectors.
/// Reference: Elias and Wen, IK-Geo (Mech. Mach. Theory 2025), Subproblem 2.
template <typename T>
SolutionSet<Vec2<T>, 2> sp2(const Vec3<T>& p1, const Vec3<T>& p2, const Vec3<T>& k1,
                            const Vec3<T>& k2) {
  const T n1 = p1.norm();
  const T n2 = p2.norm();
  const Vec3<T> p1_hat = p1 / n1;
  const Vec3<T> p2_hat = p2 / n2;
  const bool lengths_differ = (n1 > n2 ? n1 - n2 : n2 - n1) > tol<T>() * std::max(n1, n2);
  const SolutionSet<T, 2> theta1 = detail::sp4(k2, p1_hat, k1, k2.dot(p2_hat), tol<T>());
  SolutionSet<Vec2<T>, 2> theta;
  for (int i = 0; i < theta1.size(); ++i) {
    const Vec3<T> x = rot(k1, theta1[i]) * p1_hat;
    const T theta2 = sp1(p2_hat, x, k2).theta;
    theta.push_back(Vec2<T>(theta1[i], theta2), theta1.is_ls[i] || lengths_differ);
  }
  return theta;
}

}  // namespace geoik
