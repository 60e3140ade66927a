/// geoik._general_6r: the general 6R solver (geoik/general_6r.hpp) in a module of its own,
/// built once for the target's baseline. Its time is the 24x24 eigenproblem's, which wider
/// packets do not change much, and its fixed-size Eigen decompositions took 2 of the 3
/// minutes a build of geoik._core's source took: built into every instruction set's module
/// they would have made installing geoik several minutes longer.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <cmath>

#include <geoik/general_6r.hpp>

#include "arrays.hpp"

namespace py = pybind11;
using namespace geoik;
using geoik_bindings::Array;
using geoik_bindings::kinematics;
using geoik_bindings::parallel_chunks;
using geoik_bindings::require_shape;
using geoik_bindings::RowMat;
using geoik_bindings::vec3;

PYBIND11_MODULE(_general_6r, m) {
  m.doc() = "geoik's general 6R solver (use geoik.general_6r_ik, which validates inputs).";
  // ik(R, p) -> (Q (n, 6), residual (n,), reversed, degenerate, cond, formulation,
  // least_squares); ik_stack(R (N, 3, 3),
  // p (N, 3)) -> (Q (N, 16, 6) NaN past each count, count (N,), degenerate (N,)).
  py::class_<General6R<double>>(m, "General6R")
      .def(py::init([](const Array& H, const Array& P, const Array& R_6T) {
             return General6R<double>(kinematics(H, P, R_6T));
           }), py::arg("H"), py::arg("P"), py::arg("R_6T"))
      .def("ik", [](const General6R<double>& solver, const Array& R, const Array& p) {
        require_shape(R, {3, 3}, "R");
        const Mat3d R_0T = Eigen::Map<const RowMat<3, 3>>(R.data());
        const Vec3d p_0T = vec3(p, "p");
        General6RSolutions<double> s;
        {
          py::gil_scoped_release release;
          s = solver.solve(R_0T, p_0T);
        }
        Array Q({py::ssize_t(s.count), py::ssize_t(6)}), residual(py::ssize_t(s.count));
        for (int i = 0; i < s.count; ++i) {
          Eigen::Map<Vec6d>(Q.mutable_data() + 6 * i) = s.q[i];
          residual.mutable_data()[i] = s.residual[i];
        }
        return py::make_tuple(Q, residual, s.reversed, s.degenerate, s.cond, s.formulation,
                              s.least_squares);
      }, py::arg("R"), py::arg("p"))
      .def("ik_stack", [](const General6R<double>& solver, const Array& R, const Array& p) {
        require_shape(R, {-1, 3, 3}, "R");
        require_shape(p, {-1, 3}, "p");
        const py::ssize_t n = R.shape(0);
        if (p.shape(0) != n) throw py::value_error("_core: lengths differ");
        Array Q({n, py::ssize_t(16), py::ssize_t(6)});
        py::array_t<int> count(n);
        py::array_t<bool> degenerate(n);
        const double *R_in = R.data(), *p_in = p.data();
        double* q_out = Q.mutable_data();
        int* c_out = count.mutable_data();
        bool* d_out = degenerate.mutable_data();
        {
          py::gil_scoped_release release;
          for (py::ssize_t k = 0; k < n; ++k) {
            const General6RSolutions<double> s = solver.solve(
                Eigen::Map<const RowMat<3, 3>>(R_in + 9 * k), Vec3d(p_in + 3 * k));
            for (int i = 0; i < 16; ++i)
              Eigen::Map<Vec6d>(q_out + 96 * k + 6 * i) =
                  i < s.count ? s.q[i] : Vec6d::Constant(std::nan(""));
            c_out[k] = s.count, d_out[k] = s.degenerate;
          }
        }
        return py::make_tuple(Q, count, degenerate);
      }, py::arg("R"), py::arg("p"))
      // Robot's stack call for an arm no family covers: robot_ik(R (N, 3, 3), p (N, 3), valid
      // (N,) bool or None, threads, exact_tol) -> Q (N, 16, 6), is_ls (N, 16): each pose's
      // solutions sorted, then NaN rows, flagged; where none reaches the pose, the
      // least-squares one, flagged, first. A solution whose residual (position over the arm's
      // size, or orientation) exceeds exact_tol is flagged too: the solver keeps candidates
      // to 1e-9 (a root next to a double one converges slowly), Robot calls exact only what
      // reproduces the pose to 1e-12. Poses not valid (or not finite) get NaN rows.
      .def("robot_ik", [](const General6R<double>& solver, const Array& R, const Array& p,
                          const py::object& valid, int threads, double exact_tol) {
        require_shape(R, {-1, 3, 3}, "R");
        require_shape(p, {-1, 3}, "p");
        const py::ssize_t n = R.shape(0);
        if (p.shape(0) != n) throw py::value_error("_general_6r: R and p differ in length");
        if (threads < 1) throw py::value_error("_general_6r: threads must be at least 1");
        py::array_t<bool, py::array::c_style | py::array::forcecast> mask;
        if (!valid.is_none()) {
          mask = valid.cast<py::array_t<bool, py::array::c_style | py::array::forcecast>>();
          if (mask.ndim() != 1 || mask.shape(0) != n)
            throw py::value_error("_general_6r: valid must have shape (N,)");
        }
        const bool* ok = valid.is_none() ? nullptr : mask.data();
        Array Q({n, py::ssize_t(16), py::ssize_t(6)});
        py::array_t<bool> is_ls({n, py::ssize_t(16)});
        const double *R_in = R.data(), *p_in = p.data();
        double* q_out = Q.mutable_data();
        bool* ls_out = is_ls.mutable_data();
        const auto solve_range = [&](py::ssize_t begin, py::ssize_t end) {
          for (py::ssize_t k = begin; k < end; ++k) {
            const Mat3d R_0T = Eigen::Map<const RowMat<3, 3>>(R_in + 9 * k);
            const Vec3d p_0T(p_in + 3 * k);
            General6RSolutions<double> s;
            if ((!ok || ok[k]) && R_0T.allFinite() && p_0T.allFinite())
              s = solver.solve(R_0T, p_0T);
            for (int i = 0; i < 16; ++i) {
              Eigen::Map<Vec6d>(q_out + 96 * k + 6 * i) =
                  i < s.count ? s.q[i] : Vec6d::Constant(std::nan(""));
              ls_out[16 * k + i] =
                  i >= s.count || s.least_squares || !(s.residual[i] <= exact_tol);
            }
          }
        };
        {
          py::gil_scoped_release release;
          parallel_chunks(n, threads, 4, 1, solve_range);  // ~70 us a pose
        }
        return py::make_tuple(Q, is_ls);
      }, py::arg("R"), py::arg("p"), py::arg("valid") = py::none(), py::arg("threads") = 1,
         py::arg("exact_tol") = 1e-12)
      .def_property_readonly("size", &General6R<double>::size)
      .def_property_readonly("order", [](const General6R<double>& solver) {
        const auto& o = solver.order();
        return py::make_tuple(o[0], o[1], o[2], o[3]);
      });
}
