/// The 7R arguments from Python that two modules take (seven_dof.hpp in geoik._core,
/// sew_search.cpp): the SEW angle's choice and ik_closest's, and its one-step call's.
#pragma once

#include <pybind11/pybind11.h>

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include <geoik/families/srs.hpp>

#include "arrays.hpp"
#include "one_pose.hpp"

namespace geoik_bindings {

/// The SEW angle's kind and vectors from Python ("conventional" or "stereographic", r, t).
inline geoik::Sew<double> sew_from(const std::string& kind, const Array& r, const Array& t) {
  geoik::Sew<double> s;
  if (kind == "conventional")
    s.kind = geoik::SewKind::conventional;
  else if (kind == "stereographic")
    s.kind = geoik::SewKind::stereographic;
  else
    throw py::value_error("_core: the SEW kind must be 'conventional' or 'stereographic'");
  s.r = vec3(r, "r"), s.t = vec3(t, "t");
  try {
    return s.normalised();
  } catch (const std::invalid_argument& e) {
    throw py::value_error(e.what());
  }
}

/// ik_closest's arguments: R (n, 3, 3), p (n, 3), seed (n, 7), limits (7, 2), weights (7,),
/// metric "l2", "l1" or "linf" (0, 1, 2), checked.
struct ClosestArgs {
  py::ssize_t n;
  Eigen::Matrix<double, 7, 2> limits;
  Eigen::Matrix<double, 7, 1> weights;
  int metric;
};
inline ClosestArgs closest_args(const Array& R, const Array& p, const Array& seed,
                                const Array& limits, const Array& weights,
                                const std::string& metric) {
  require_shape(R, {-1, 3, 3}, "R");
  const py::ssize_t n = R.shape(0);
  require_shape(p, {n, 3}, "p");
  require_shape(seed, {n, 7}, "seed");
  require_shape(limits, {7, 2}, "limits");
  require_shape(weights, {7}, "weights");
  const int m = metric == "l2" ? 0 : metric == "l1" ? 1 : metric == "linf" ? 2 : -1;
  if (m < 0) throw py::value_error("_core: metric must be 'l2', 'l1' or 'linf'");
  return {n, Eigen::Map<const Eigen::Matrix<double, 7, 2, Eigen::RowMajor>>(limits.data()),
          Eigen::Matrix<double, 7, 1>(weights.data()), m};
}

/// The one-step ik_closest's arguments: pose (R, p) or (T,) as one_pose and one_transform
/// take them, seed a finite float64 (7,) array. False for anything else (the Python layer
/// then checks and explains).
inline bool one_closest_args(const py::tuple& pose, const py::handle& seed_in, double rotation_tol,
                             geoik::Mat3d& R_0T, geoik::Vec3d& p_0T, Eigen::Matrix<double, 7, 1>& seed) {
  const bool taken = pose.size() == 2 ? one_pose(pose[0], pose[1], rotation_tol, R_0T, p_0T)
                                      : pose.size() == 1 && one_transform(pose[0], rotation_tol, R_0T, p_0T);
  if (!taken || !py::isinstance<py::array>(seed_in)) return false;
  const auto s = py::reinterpret_borrow<py::array>(seed_in);
  if (!s.dtype().is(py::dtype::of<double>()) || s.ndim() != 1 || s.shape(0) != 7) return false;
  for (int j = 0; j < 7; ++j) seed[j] = *static_cast<const double*>(s.data(j));
  return seed.allFinite();
}

/// One pose's ik_closest answer as the checked path shapes it: (q (7,), is_ls, branch,
/// distance, psi), all but q 0-d arrays (branch int64).
inline py::tuple one_choice(const Eigen::Matrix<double, 7, 1>& q, bool is_ls, int branch, double distance,
                            double psi) {
  Array q_out(7);
  Eigen::Map<Eigen::Matrix<double, 7, 1>>(q_out.mutable_data()) = q;
  const std::vector<py::ssize_t> scalar;  // 0-d
  py::array_t<bool> ls_out(scalar);
  py::array_t<std::int64_t> b_out(scalar);
  Array d_out(scalar), psi_out(scalar);
  ls_out.mutable_data()[0] = is_ls, b_out.mutable_data()[0] = branch;
  d_out.mutable_data()[0] = distance, psi_out.mutable_data()[0] = psi;
  return py::make_tuple(q_out, ls_out, b_out, d_out, psi_out);
}

}  // namespace geoik_bindings
