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
#include "fast_ik.hpp"
#include "one_pose.hpp"

namespace py = pybind11;
using namespace geoik;
using geoik_bindings::Array;
using geoik_bindings::kinematics;
using geoik_bindings::parallel_chunks;
using geoik_bindings::require_shape;
using geoik_bindings::RowMat;
using geoik_bindings::vec3;

namespace {

/// One pose's solutions as Robot rows: the solutions sorted into Q (16, 6), then NaN rows;
/// is_ls (16,) flags the rows past the count, a least-squares answer, and any solution whose
/// residual (position over the arm's size, or orientation) exceeds exact_tol.
void robot_rows(const General6RSolutions<double>& s, double exact_tol, double* Q, bool* is_ls) {
  for (int i = 0; i < 16; ++i) {
    Eigen::Map<Vec6d>(Q + 6 * i) = i < s.count ? s.q[i] : Vec6d::Constant(std::nan(""));
    is_ls[i] = i >= s.count || s.least_squares || !(s.residual[i] <= exact_tol);
  }
}

/// Robot's solver for an arm no family covers: the general 6R solver with the tolerances
/// Robot applies (a rotation's, to take a pose on the fast path; a row's, to call it exact).
struct RobotGeneral6R {
  General6R<double> solver;
  double rotation_tol, exact_tol;

  /// One pose R, p as they come from Python: (Q (16, 6), is_ls (16,)), or None for anything
  /// but a float64 rotation within rotation_tol and a finite float64 (3,) p (the Python
  /// layer then checks and explains).
  py::object ik_one(const py::handle& R_in, const py::handle& p_in) const {
    Mat3d R_0T;
    Vec3d p_0T;
    if (!geoik_bindings::one_pose(R_in, p_in, rotation_tol, R_0T, p_0T)) return py::none();
    return solve_one(R_0T, p_0T);
  }

  py::tuple solve_one(const Mat3d& R_0T, const Vec3d& p_0T) const {
    Array Q({py::ssize_t(16), py::ssize_t(6)});
    py::array_t<bool> is_ls(16);
    General6RSolutions<double> s;
    {
      py::gil_scoped_release release;  // about 200 us
      s = solver.solve(R_0T, p_0T);
    }
    robot_rows(s, exact_tol, Q.mutable_data(), is_ls.mutable_data());
    return py::make_tuple(Q, is_ls);
  }
};

/// Robot's stack call: robot_ik(R (N, 3, 3), p (N, 3), valid (N,) bool or None, threads,
/// exact_tol) -> Q (N, 16, 6), is_ls (N, 16), each pose's rows as robot_rows makes them.
/// Poses not valid (or not finite) get NaN rows.
py::tuple robot_ik(const General6R<double>& solver, const Array& R, const Array& p,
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
      robot_rows(s, exact_tol, q_out + 96 * k, ls_out + 16 * k);
    }
  };
  {
    py::gil_scoped_release release;
    parallel_chunks(n, threads, 4, 1, solve_range);  // ~70 us a pose
  }
  return py::make_tuple(Q, is_ls);
}

/// Robot.ik's builtin one-pose call (fast_ik.hpp): ik(R, p) or ik(T).
PyObject* fast_solve(const void* solver, PyObject* const* args, Py_ssize_t nargs) {
  const RobotGeneral6R& s = *static_cast<const RobotGeneral6R*>(solver);
  py::object out;
  if (nargs == 2) {
    out = s.ik_one(args[0], args[1]);
  } else {
    Mat3d R_0T;
    Vec3d p_0T;
    if (geoik_bindings::one_transform(args[0], s.rotation_tol, R_0T, p_0T))
      out = s.solve_one(R_0T, p_0T);
  }
  return out && !out.is_none() ? out.release().ptr() : nullptr;
}

}  // namespace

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
      .def("robot_ik", &robot_ik, py::arg("R"), py::arg("p"), py::arg("valid") = py::none(),
           py::arg("threads") = 1, py::arg("exact_tol") = 1e-12)
      .def_property_readonly("size", &General6R<double>::size)
      .def_property_readonly("order", [](const General6R<double>& solver) {
        const auto& o = solver.order();
        return py::make_tuple(o[0], o[1], o[2], o[3]);
      });
  // Robot's solver (geoik.general_6r_solver.RobotSolver): robot_ik as above with its
  // exact_tol fixed, ik_one(R, p) -> (Q (16, 6), is_ls (16,)) or None, and fast_ik(robot,
  // result_type), Robot.ik's builtin one-pose call.
  py::class_<RobotGeneral6R>(m, "RobotGeneral6R")
      .def(py::init([](const Array& H, const Array& P, const Array& R_6T, double rotation_tol,
                       double exact_tol) {
             return RobotGeneral6R{General6R<double>(kinematics(H, P, R_6T)), rotation_tol,
                                   exact_tol};
           }), py::arg("H"), py::arg("P"), py::arg("R_6T"), py::arg("rotation_tol"),
           py::arg("exact_tol"))
      .def("robot_ik", [](const RobotGeneral6R& r, const Array& R, const Array& p,
                          const py::object& valid, int threads) {
        return robot_ik(r.solver, R, p, valid, threads, r.exact_tol);
      }, py::arg("R"), py::arg("p"), py::arg("valid") = py::none(), py::arg("threads") = 1)
      .def("ik_one", &RobotGeneral6R::ik_one, py::arg("R"), py::arg("p"))
      .def("fast_ik", [](const py::object& self, const py::object& robot,
                         const py::object& result_type) {
        return geoik_bindings::make_fast_ik(self, &self.cast<const RobotGeneral6R&>(),
                                            &fast_solve, robot, result_type);
      }, py::arg("robot"), py::arg("result_type"));
}
