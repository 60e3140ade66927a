// The C++ tests' checks and shared helpers: CHECK counts passes and failures (and prints each
// failure) so that one run reports every failing check.
#pragma once

#include <geoik/geoik.hpp>

#include <cmath>
#include <cstdio>
#include <random>

namespace geoik {

namespace check {
inline int passes = 0, failures = 0;  // shared by the test files
}
#define CHECK(cond, ...)                                          \
  do {                                                            \
    if (cond) {                                                   \
      ++check::passes;                                            \
    } else {                                                      \
      ++check::failures;                                          \
      std::printf("FAIL %s:%d: %s: ", __FILE__, __LINE__, #cond); \
      std::printf(__VA_ARGS__);                                   \
      std::printf("\n");                                          \
    }                                                             \
  } while (0)

template <typename T> Vec6<T> random_q(std::mt19937& rng) {
  std::uniform_real_distribution<double> U(-3.141592653589793, 3.141592653589793);
  Vec6<T> q;
  for (int i = 0; i < 6; ++i) q[i] = T(U(rng));
  return q;
}

template <typename T> double pose_error(const Pose<T>& a, const Pose<T>& b) {
  return double((a.p - b.p).norm() + (a.R - b.R).norm());
}

/// The contract of every registered family (test_families.cpp).
void test_families();

}  // namespace geoik
