/// Subproblem 3, circle and sphere: rotate p1 about k to distance d from p2.
#pragma once

#include "geoik/sp4.hpp"

namespace geoik {

/// Subproblem 3: circle and sphere.
///
/// Problem: find theta with ||R(k, theta) p1 - p2|| = d.
/// Since ||R p1 - p2||^2 = ||p1||^2 + ||p2||^2 - 2 p2^T R p1, this is Subproblem 4 with
///   h = p2, p = p1 and d' = (||p1||^2 + ||p2||^2 - d^2) / 2.
/// Fallback: ||R p1 - p2|| falls as p2^T R p1 grows, so minimising |p2^T R p1 - d'| also
///   minimises | ||R(k, theta) p1 - p2|| - d |; is_ls is true for that root.
/// Count and order: as Subproblem 4 (two exact roots, or one least-squares root).
/// Ill-posed: p1 or p2 parallel to k (the distance does not depend on theta): theta = 0.
/// Inputs: p1, p2 3-vectors (metres); k a unit vector; d >= 0 (metres).
/// Reference: Elias and Wen, IK-Geo (Mech. Mach. Theory 2025), Subproblem 3.
template <typename T>
SolutionSet<T, 2> sp3(const Vec3<T>& p1, const Vec3<T>& p2, const Vec3<T>& k, T d) {
  return sp4(p2, p1, k, T(0.5) * (p1.squaredNorm() + p2.squaredNorm() - d * d));
}

}  // namespace geoik
