/// The array arguments of the compiled modules (module.cpp, reach.cpp, general_6r.cpp):
/// float64 C-order arrays, their shapes checked, read into Eigen. The Python layer checks
/// and explains first; these messages catch a caller that went around it. And the split of
/// a stack among threads that the modules share.
#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <algorithm>
#include <initializer_list>
#include <string>
#include <thread>
#include <vector>

#include <geoik/kinematics.hpp>

namespace geoik_bindings {

namespace py = pybind11;
using Array = py::array_t<double, py::array::c_style | py::array::forcecast>;
template <int R, int C> using RowMat = Eigen::Matrix<double, R, C, Eigen::RowMajor>;

/// a's shape is `shape` (a negative length: any).
inline void require_shape(const Array& a, std::initializer_list<py::ssize_t> shape,
                          const char* name) {
  bool ok = a.ndim() == py::ssize_t(shape.size());
  int i = 0;
  for (py::ssize_t n : shape) {
    ok = ok && (n < 0 || a.shape(i) == n);
    ++i;
  }
  if (!ok) throw py::value_error(std::string("_core: bad shape for `") + name + "`");
}

inline geoik::Vec3d vec3(const Array& a, const char* name) {
  require_shape(a, {3}, name);
  return geoik::Vec3d(a.data());
}

template <int N> geoik::Kinematics<double, N> kinematics_n(const Array& H, const Array& P) {
  require_shape(H, {3, N}, "H");
  require_shape(P, {3, N + 1}, "P");
  geoik::Kinematics<double, N> kin;
  kin.H = Eigen::Map<const RowMat<3, N>>(H.data());
  kin.P = Eigen::Map<const RowMat<3, N + 1>>(P.data());
  return kin;
}

template <int N = 6>
geoik::Kinematics<double, N> kinematics(const Array& H, const Array& P, const Array& R_6T) {
  require_shape(R_6T, {3, 3}, "R_6T");
  geoik::Kinematics<double, N> kin = kinematics_n<N>(H, P);
  kin.R_6T = Eigen::Map<const RowMat<3, 3>>(R_6T.data());
  return kin;
}

/// Runs solve_range(begin, end) over [0, n) on up to `threads` threads, each with at least
/// min_chunk items and every chunk but the last starting on a multiple of align. A thread
/// costs tens of microseconds to start, so small jobs stay on the caller's thread.
template <typename F>
inline void parallel_chunks(py::ssize_t n, int threads, py::ssize_t min_chunk, py::ssize_t align,
                     const F& solve_range) {
  const py::ssize_t k = std::max<py::ssize_t>(1, std::min<py::ssize_t>(threads, n / min_chunk));
  const auto cut = [&](py::ssize_t t) { return t == k ? n : n * t / k / align * align; };
  std::vector<std::thread> pool;
  for (py::ssize_t t = 1; t < k; ++t) pool.emplace_back(solve_range, cut(t), cut(t + 1));
  solve_range(0, cut(1));
  for (auto& th : pool) th.join();
}

}  // namespace geoik_bindings
