// The general 6R tests' helpers (test_general_6r.cpp, test_general_6r_float.cpp): a random
// arm (unit axes, offsets in [-1, 1], a random tool rotation) and "q is among the solutions".
#pragma once

#include <geoik/general_6r.hpp>

#include <algorithm>
#include <random>

#include "check.hpp"

namespace geoik {

template <typename T> Kinematics<T> random_arm(std::mt19937& rng) {
  std::normal_distribution<double> N(0.0, 1.0);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  Kinematics<T> kin;
  for (int i = 0; i < 6; ++i) {
    Vec3<double> h(N(rng), N(rng), N(rng));
    kin.H.col(i) = (h / h.norm()).cast<T>();
  }
  for (int i = 0; i < 7; ++i) kin.P.col(i) = Vec3<double>(U(rng), U(rng), U(rng)).cast<T>();
  kin.R_6T = rot<T>(kin.H.col(0), T(U(rng) * 3));
  return kin;
}

template <typename T> bool contains(const General6RSolutions<T>& s, const Vec6<T>& q, double tol) {
  for (int i = 0; i < s.count; ++i) {
    double d = 0;
    for (int j = 0; j < 6; ++j) d = std::max(d, double(std::abs(wrap_to_pi(s.q[i][j] - q[j]))));
    if (d < tol) return true;
  }
  return false;
}

}  // namespace geoik
