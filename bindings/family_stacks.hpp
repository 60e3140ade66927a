/// The stack solve of every registered family's exact solver (lanes::solve_poses), compiled
/// once per module: module.cpp instantiates it (GEOIK_FAMILY_STACKS(GEOIK_DEFINE_STACK)) and
/// reach.cpp, which solves the same stacks, includes only the declarations. Left implicit, each
/// file compiled its own copy: reach.cpp took 52 CPU-s to compile with them, 26 without.
/// A family missing from the list still works (each file then instantiates its own).
#pragma once

#include <pybind11/pybind11.h>

#include <cstddef>
#include <string>

#include <geoik/families.hpp>
#include <geoik/lane_io.hpp>

#define GEOIK_FAMILY_STACKS(X)                                                              \
  X(URFamily) X(SphericalTwoParallelFamily) X(SphericalTwoIntersectingFamily)               \
  X(SphericalFamily) X(ThreeParallelFamily)

#define GEOIK_STACK_SIGNATURE(F)                                                            \
  template void lanes::solve_poses<F::Solver<double>, double>(                              \
      const F::Solver<double>&, std::ptrdiff_t, const double*, const double*, int, double*, \
      bool*);
#define GEOIK_DECLARE_STACK(F) extern GEOIK_STACK_SIGNATURE(F)
#define GEOIK_DEFINE_STACK(F) GEOIK_STACK_SIGNATURE(F)

namespace geoik {
GEOIK_FAMILY_STACKS(GEOIK_DECLARE_STACK)
}  // namespace geoik

namespace geoik_bindings {

/// Calls f(Family{}) for the registered family called `name`; ValueError for another name.
template <typename Fn> void with_family(const std::string& name, Fn&& f) {
  bool found = false;
  geoik::for_each_family([&](auto family) {
    if (!found && name == decltype(family)::name) found = true, f(family);
  });
  if (!found) throw pybind11::value_error("_core: unknown family '" + name + "'");
}

}  // namespace geoik_bindings
