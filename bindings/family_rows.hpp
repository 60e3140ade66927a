/// ik_all's answer on a 7R arm, for the two modules that sample the self-motion (seven_dof.hpp
/// in geoik._core: psi on SRS arms; sew_search.cpp: the held end joint elsewhere).
#pragma once

#include <pybind11/numpy.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include <geoik/closest.hpp>

#include "arrays.hpp"

namespace geoik_bindings {

/// The rows ik_all keeps of one pose's K x M rows Q (K, M, 7) at the redundancy values x (K,):
/// those that hold a solution (finite; exact unless least_squares), each joint shifted by
/// 2 pi into the limits (7, 2) nearest its value wrapped to [-pi, pi] (geoik::nearest_shift),
/// a row with a joint no shift fits dropped; as geoik.limits.nearest on the wrapped rows.
/// Returns (q (L, 7), is_ls (L,), branch (L,), value (L,)).
inline py::tuple family_rows(const double* Q, const bool* is_ls, const double* x, py::ssize_t K,
                             int M, const Eigen::Matrix<double, 7, 2>& limits, bool least_squares) {
  using Q7 = Eigen::Matrix<double, 7, 1>;
  const double two_pi = 2 * geoik::pi<double>();
  const Q7 lower = limits.col(0), upper = limits.col(1);
  std::vector<double> q_out, x_out;
  std::vector<char> ls_out;
  std::vector<std::int64_t> b_out;
  for (py::ssize_t i = 0; i < K * M; ++i) {
    const Q7 q(Q + 7 * i);
    if (!q.allFinite() || (is_ls[i] && !least_squares)) continue;
    Q7 wrapped, shifted;
    for (int j = 0; j < 7; ++j) wrapped[j] = q[j] - two_pi * std::nearbyint(q[j] / two_pi);
    if (!geoik::nearest_shift<double, 7>(q, wrapped, lower, upper, shifted)) continue;
    q_out.insert(q_out.end(), shifted.data(), shifted.data() + 7);
    ls_out.push_back(is_ls[i]), b_out.push_back(i % M), x_out.push_back(x[i / M]);
  }
  const py::ssize_t L = py::ssize_t(b_out.size());
  Array q({L, py::ssize_t(7)}), value(L);
  py::array_t<bool> ls(L);
  py::array_t<std::int64_t> branch(L);
  std::copy(q_out.begin(), q_out.end(), q.mutable_data());
  std::copy(x_out.begin(), x_out.end(), value.mutable_data());
  std::copy(ls_out.begin(), ls_out.end(), ls.mutable_data());
  std::copy(b_out.begin(), b_out.end(), branch.mutable_data());
  return py::make_tuple(q, ls, branch, value);
}

}  // namespace geoik_bindings
