/// The one-pose arguments of the fast paths (module.cpp's solvers, seven_dof.hpp's and
/// sew_search.cpp's ik_all): read and checked in C++, so that a plain call goes through no
/// Python-level check; anything else returns false and goes to the Python layer's checks.
#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <cmath>

#include <geoik/kinematics.hpp>

namespace geoik_bindings {

namespace py = pybind11;

/// max |M^T M - I| of one matrix; NaN if an entry is not finite (maxCoeff may skip NaNs).
inline double orthonormality_error(const geoik::Mat3d& M) {
  if (!M.allFinite()) return std::nan("");
  return (M.transpose() * M - geoik::Mat3d::Identity()).cwiseAbs().maxCoeff();
}

/// A one-pose argument of the fast paths: R a float64 (3, 3) array and p a float64 (3,)
/// array, both finite, R a rotation within rotation_tol. False for anything else, which the
/// Python layer then checks and answers with a clear error.
inline bool one_pose(const py::handle& R_in, const py::handle& p_in, double rotation_tol,
                     geoik::Mat3d& R_0T, geoik::Vec3d& p_0T) {
  if (!py::isinstance<py::array>(R_in) || !py::isinstance<py::array>(p_in)) return false;
  const auto R = py::reinterpret_borrow<py::array>(R_in);
  const auto p = py::reinterpret_borrow<py::array>(p_in);
  const auto f64 = py::dtype::of<double>();
  if (!R.dtype().is(f64) || !p.dtype().is(f64) || R.ndim() != 2 || R.shape(0) != 3 ||
      R.shape(1) != 3 || p.ndim() != 1 || p.shape(0) != 3)
    return false;
  for (int i = 0; i < 3; ++i) {
    p_0T[i] = *static_cast<const double*>(p.data(i));
    for (int j = 0; j < 3; ++j) R_0T(i, j) = *static_cast<const double*>(R.data(i, j));
  }
  return p_0T.allFinite() && orthonormality_error(R_0T) <= rotation_tol &&
         R_0T.determinant() > 0;
}

/// The one-transform argument of the fast path: T a float64 (4, 4) array whose last row is
/// [0, 0, 0, 1], its R and p as one_pose takes them. False for anything else.
inline bool one_transform(const py::handle& T_in, double rotation_tol, geoik::Mat3d& R_0T,
                          geoik::Vec3d& p_0T) {
  if (!py::isinstance<py::array>(T_in)) return false;
  const auto T = py::reinterpret_borrow<py::array>(T_in);
  if (!T.dtype().is(py::dtype::of<double>()) || T.ndim() != 2 || T.shape(0) != 4 ||
      T.shape(1) != 4)
    return false;
  const auto at = [&](int i, int j) { return *static_cast<const double*>(T.data(i, j)); };
  if (at(3, 0) != 0.0 || at(3, 1) != 0.0 || at(3, 2) != 0.0 || at(3, 3) != 1.0) return false;
  for (int i = 0; i < 3; ++i) {
    p_0T[i] = at(i, 3);
    for (int j = 0; j < 3; ++j) R_0T(i, j) = at(i, j);
  }
  return p_0T.allFinite() && orthonormality_error(R_0T) <= rotation_tol &&
         R_0T.determinant() > 0;
}

}  // namespace geoik_bindings
