/// The 7R arguments from Python that two modules take (seven_dof.hpp in geoik._core,
/// sew_search.cpp): the SEW angle's choice and ik_closest's.
#pragma once

#include <pybind11/pybind11.h>

#include <stdexcept>
#include <string>

#include <geoik/families/srs.hpp>

#include "arrays.hpp"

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

}  // namespace geoik_bindings
