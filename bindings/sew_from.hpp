/// The SEW angle's choice from Python, for the modules that take one (seven_dof.hpp in
/// geoik._core, sew_search.cpp).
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

}  // namespace geoik_bindings
