/// Fixed-capacity solution sets: at most N values, each with its least-squares flag.
#pragma once

#include <array>
#include <cassert>

namespace geoik {

/// `value[0..n)` are the solutions and `is_ls[i]` says whether solution i is a least-squares
/// answer (the equation has no exact solution; this one minimises its residual). No heap:
/// the capacity is part of the type (2 for SP2-SP4, 8 for the UR solver).
template <typename Value, int N>
struct SolutionSet {
  std::array<Value, N> value{};
  std::array<bool, N> is_ls{};
  int n = 0;

  void push_back(const Value& v, bool ls) {
    assert(n < N && "SolutionSet capacity exceeded");
    value[n] = v;
    is_ls[n] = ls;
    ++n;
  }
  int size() const { return n; }
  static constexpr int capacity() { return N; }
  const Value& operator[](int i) const { return value[i]; }
  const Value* begin() const { return value.data(); }
  const Value* end() const { return value.data() + n; }
};

}  // namespace geoik
