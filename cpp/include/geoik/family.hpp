/// What every solver family shares: how an arm's fit to a family is measured and reported,
/// the arm's size that makes lengths relative, and the tolerances that decide between the
/// exact solver and the near-family path (near_family.hpp).
///
/// A family (families/*.hpp, listed in families.hpp) is a struct with
///   name, dof, max_solutions       "ur", 6, 8
///   conditions(kin)                the structure test: each condition the family needs, with
///                                  how far kin is from it (an angle or a relative length)
///   form(kin)                      kin in the solver's form, same forward kinematics, and the
///                                  joint signs of any axis the form flipped; throws
///                                  std::invalid_argument if kin is not exactly in the family
///   nearest(kin)                   the exactly structured model nearest a nearly structured
///                                  arm (the near-family path's start)
///   Solver<T>                      solve_lanes / solve_branch_lanes over a lane type
///                                  (lane_io.hpp drives them for one pose and for stacks)
///   bit_names                      what each bit of a branch index chooses (the UR family:
///                                  elbow, wrist, shoulder roots)
///   measures(nominal, q, size)     the near-family path's branch check (near_family.hpp),
///   folds                          and the branch pairs a fold merges
///   example<T>()                   an arm of the family, for the contract tests
#pragma once

#include <algorithm>
#include <array>
#include <cstdio>
#include <limits>
#include <stdexcept>
#include <string>

#include "geoik/axes.hpp"
#include "geoik/kinematics.hpp"

namespace geoik {

/// One structural condition of a family and how far an arm is from it: `gap` is an angle
/// (rad, sine of the angle between axes meant parallel) or a length relative to the arm's
/// size (distance between axes meant to meet, over arm_size), so one tolerance serves arms
/// in metres and in millimetres.
struct Condition {
  const char* what;  // "axes 2 and 3 parallel"
  double gap;        // 0 when the condition holds exactly
  bool is_angle;     // true: rad; false: relative length
};

/// A family applies exactly when every gap is within exact_gap (rounding of the arm's own
/// numbers: 64 ulp of 1), and through the near-family path when every gap is within near_gap
/// (a factory calibration moves axes by tenths of a degree and offsets by millimetres: 1.8e-3
/// to 8.9e-3 off on the calibrated URs of docs/calibrated.md). Farther, the nominal branches
/// carried to the arm lose solutions: UR5e arms perturbed 1.6e-2 to 5e-2 off the family lost
/// 0.3% to 3.6% of 1,000 random q each by the near path, the general 6R method none.
constexpr double exact_gap = 64 * std::numeric_limits<double>::epsilon();
constexpr double near_gap = 0.01;

namespace detail {
/// A length or angle for an error message, to 3 significant digits.
inline std::string num(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", x);
  return buf;
}
inline std::string axes_name(int i, int j) {
  return "axes " + std::to_string(i + 1) + " and " + std::to_string(j + 1);
}
}  // namespace detail

/// Throws std::invalid_argument naming the first condition whose gap exceeds max_gap and by
/// how much, after `what` ("not a UR-style arm: "); the tolerance is named for near_gap.
template <typename Conditions>
void require_conditions(const Conditions& conditions, double max_gap, const char* what) {
  for (const Condition& c : conditions)
    if (!(c.gap <= max_gap))
      throw std::invalid_argument(std::string(what) + c.what + " fails by " + detail::num(c.gap) +
                                  (c.is_angle ? " rad" : " of the arm's size") +
                                  (max_gap == near_gap ? " (tolerance " + detail::num(near_gap) + ")" : ""));
}

/// The same kinematics with each joint origin slid along its axis to the point nearest the
/// previous joint's origin. DH origins of nearly parallel axes lie hundreds of metres away
/// (their common normal is far off), and a nearest structured model must not inherit those
/// lever arms: tilting a 300 m offset by 1e-5 rad moves the tool by 3 mm.
template <typename T, int N> Kinematics<T, N> compact(const Kinematics<T, N>& kin) {
  Vec3<T> origin[N], moved[N];
  origin[0] = kin.P.col(0);
  for (int i = 1; i < N; ++i) origin[i] = origin[i - 1] + kin.P.col(i);
  moved[0] = origin[0];
  for (int i = 1; i < N; ++i) {
    const Vec3<T> h = kin.H.col(i);
    moved[i] = origin[i] + h * h.dot(moved[i - 1] - origin[i]);
  }
  Kinematics<T, N> out = kin;
  for (int i = 1; i < N; ++i) out.P.col(i) = moved[i] - moved[i - 1];
  out.P.col(N) = origin[N - 1] + kin.P.col(N) - moved[N - 1];
  return out;
}

/// The sum of the link lengths |p_12| + ... + |p_NT| with the joint origins compacted: the
/// scale of every length tolerance. Compacted, because a POE or DH origin may lie anywhere on
/// its axis (hundreds of metres away for nearly parallel DH axes), which would inflate it.
template <typename T, int N> T arm_size(const Kinematics<T, N>& kin) {
  const Kinematics<T, N> c = compact(kin);
  T size = T(0);
  for (int i = 1; i <= N; ++i) size += c.P.col(i).norm();
  return std::max(size, std::numeric_limits<T>::min());
}

/// Kinematics in a family's form, and the sign of each joint relative to the input's (-1
/// where the form turned an axis around: the input's joint is then minus the form's).
template <typename T, int N> struct Formed {
  Kinematics<T, N> kin;
  std::array<T, N> sign;
};

}  // namespace geoik
