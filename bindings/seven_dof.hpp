/// geoik._core's 7-joint block: the SRS family (geoik/families/srs.hpp) and its SEW angle.
/// Included once by module.cpp, after its helpers (Array, kinematics, to_numpy); kept apart
/// because the 7R solvers take a redundancy angle and are not in the 6R registry.
#pragma once

#include <geoik/families/srs.hpp>

#include "family_rows.hpp"
#include "seven_args.hpp"

namespace {

using geoik_bindings::sew_from;

/// An SRS arm's solver for one SEW choice, double precision.
struct SRSIK {
  geoik::SRSSolver<double> solver;

  static geoik::SRSSolver<double> make(const Array& H, const Array& P, const Array& R_7T,
                                       const std::string& kind, const Array& r, const Array& t) {
    try {
      return geoik::SRSFamily::solver(kinematics<7>(H, P, R_7T), sew_from(kind, r, t));
    } catch (const std::invalid_argument& e) {
      throw py::value_error(e.what());
    }
  }
  SRSIK(const Array& H, const Array& P, const Array& R_7T, const std::string& kind, const Array& r,
        const Array& t, double rotation_tol)
      : solver(make(H, P, R_7T, kind, r, t)), rotation_tol(rotation_tol) {}

  double rotation_tol = 1e-6;

  /// One pose: Q (8, 7), is_ls (8,); None unless R (3, 3) and p (3,) are float64 arrays,
  /// finite, R a rotation within rotation_tol, and psi finite (the Python layer then checks
  /// and explains), as ExactSolver::ik_one.
  py::object ik_one(const py::handle& R_in, const py::handle& p_in, double psi) const {
    Mat3d R_0T;
    Vec3d p_0T;
    if (!std::isfinite(psi) || !one_pose(R_in, p_in, rotation_tol, R_0T, p_0T)) return py::none();
    const RowMat<3, 3> R = R_0T;
    Array Q({8, 7});
    py::array_t<bool> is_ls(8);
    solver.solve(R.data(), p_0T.data(), psi, Q.mutable_data(), is_ls.mutable_data());
    return py::make_tuple(Q, is_ls);
  }

  /// n poses with n angles: Q (n, 8, 7), is_ls (n, 8).
  py::tuple ik(const Array& R, const Array& p, const Array& psi) const {
    require_shape(R, {-1, 3, 3}, "R");
    const py::ssize_t n = R.shape(0);
    require_shape(p, {n, 3}, "p");
    require_shape(psi, {n}, "psi");
    Array Q({n, py::ssize_t(8), py::ssize_t(7)});
    py::array_t<bool> is_ls({n, py::ssize_t(8)});
    const double *R_in = R.data(), *p_in = p.data(), *a_in = psi.data();
    double* q_out = Q.mutable_data();
    bool* ls_out = is_ls.mutable_data();
    {
      py::gil_scoped_release release;
      solver.solve(n, R_in, p_in, a_in, q_out, ls_out);
    }
    return py::make_tuple(Q, is_ls);
  }

  /// ik_all of one pose R (3, 3), p (3,) at the angles psi (K,): one stack solve, then the
  /// rows within limits (7, 2) that family_rows keeps -> (q (L, 7), is_ls (L,), branch (L,),
  /// psi (L,)); None unless R and p are a pose one_pose takes (the Python layer then checks).
  py::object family(const py::handle& R_in, const py::handle& p_in, const Array& psi,
                    const Array& limits, bool least_squares) const {
    require_shape(psi, {-1}, "psi");
    require_shape(limits, {7, 2}, "limits");
    Mat3d R_0T;
    Vec3d p_0T;
    if (!one_pose(R_in, p_in, rotation_tol, R_0T, p_0T)) return py::none();
    const RowMat<3, 3> R = R_0T;
    const py::ssize_t K = psi.shape(0);
    std::vector<double> R_k(9 * K), p_k(3 * K), Q(7 * 8 * K);
    std::vector<char> ls(8 * K);  // (vector<bool> is packed bits)
    for (py::ssize_t k = 0; k < K; ++k) {
      std::copy(R.data(), R.data() + 9, R_k.data() + 9 * k);
      std::copy(p_0T.data(), p_0T.data() + 3, p_k.data() + 3 * k);
    }
    {
      py::gil_scoped_release release;
      solver.solve(K, R_k.data(), p_k.data(), psi.data(), Q.data(), reinterpret_cast<bool*>(ls.data()));
    }
    return geoik_bindings::family_rows(
        Q.data(), reinterpret_cast<const bool*>(ls.data()), psi.data(), K, 8,
        Eigen::Map<const Eigen::Matrix<double, 7, 2, Eigen::RowMajor>>(limits.data()), least_squares);
  }

  /// ik_closest over psi for n poses: R (n, 3, 3), p (n, 3), seed (n, 7), limits (7, 2),
  /// weights (7,), metric "l2", "l1" or "linf" -> (q (n, 7), is_ls (n,), branch (n,),
  /// distance (n,), psi (n,)).
  py::tuple closest(const Array& R, const Array& p, const Array& seed, const Array& limits,
                    const Array& weights, const std::string& metric) const {
    const auto [n, lim, w, m] = geoik_bindings::closest_args(R, p, seed, limits, weights, metric);
    Array q({n, py::ssize_t(7)}), dist(n), psi(n);
    py::array_t<bool> is_ls(n);
    py::array_t<int> branch(n);
    const double *R_in = R.data(), *p_in = p.data(), *s_in = seed.data();
    double *q_out = q.mutable_data(), *d_out = dist.mutable_data(), *a_out = psi.mutable_data();
    bool* l_out = is_ls.mutable_data();
    int* b_out = branch.mutable_data();
    {
      py::gil_scoped_release release;
      for (py::ssize_t i = 0; i < n; ++i) {
        const auto c = solver.closest(R_in + 9 * i, p_in + 3 * i, Eigen::Matrix<double, 7, 1>(s_in + 7 * i), lim, w, m);
        Eigen::Map<Eigen::Matrix<double, 7, 1>>(q_out + 7 * i) = c.q;
        l_out[i] = c.is_ls, b_out[i] = c.branch, d_out[i] = c.distance, a_out[i] = c.psi;
      }
    }
    return py::make_tuple(q, is_ls, branch, dist, psi);
  }

  /// ik_closest of one pose with the default metric and weights (l2, ones), in one step from
  /// Python: one_closest_args's pose and seed -> one_choice's tuple; None for anything else.
  py::object closest_one(const py::tuple& pose, const py::handle& seed_in, const Array& limits) const {
    Mat3d R_0T;
    Vec3d p_0T;
    Eigen::Matrix<double, 7, 1> seed;
    if (!geoik_bindings::one_closest_args(pose, seed_in, rotation_tol, R_0T, p_0T, seed)) return py::none();
    require_shape(limits, {7, 2}, "limits");
    const RowMat<3, 3> R = R_0T;
    const Eigen::Matrix<double, 7, 2> lim = Eigen::Map<const Eigen::Matrix<double, 7, 2, Eigen::RowMajor>>(limits.data());
    geoik::SRSSolver<double>::Closest c;
    {
      py::gil_scoped_release release;
      c = solver.closest(R.data(), p_0T.data(), seed, lim, Eigen::Matrix<double, 7, 1>::Ones(), 0);
    }
    return geoik_bindings::one_choice(c.q, c.is_ls, c.branch, c.distance, c.psi);
  }

  /// The SEW angle of each q (n, 7): (n,).
  Array sew_angle(const Array& q) const {
    require_shape(q, {-1, 7}, "q");
    const py::ssize_t n = q.shape(0);
    Array out(n);
    for (py::ssize_t i = 0; i < n; ++i)
      out.mutable_data()[i] = solver.sew_angle(Eigen::Map<const Eigen::Matrix<double, 7, 1>>(q.data() + 7 * i));
    return out;
  }

  py::tuple kin() const { return to_numpy(solver.kin()); }
};

void bind_seven_dof(py::module_& m) {
  m.def("srs_conditions", [](const Array& H, const Array& P) {
    // The SRS structure test on (H, P): a list of (condition, gap, is_angle).
    py::list out;
    for (const geoik::Condition& c : geoik::SRSFamily::conditions(kinematics_n<7>(H, P)))
      out.append(py::make_tuple(c.what, c.gap, c.is_angle));
    return out;
  }, py::arg("H"), py::arg("P"));
  m.attr("srs_bit_names") = py::make_tuple(geoik::SRSFamily::bit_names[0], geoik::SRSFamily::bit_names[1],
                                           geoik::SRSFamily::bit_names[2]);
  py::class_<SRSIK>(m, "srs_solver")
      .def(py::init<const Array&, const Array&, const Array&, const std::string&, const Array&, const Array&,
                    double>(),
           py::arg("H"), py::arg("P"), py::arg("R_7T"), py::arg("sew"), py::arg("r"), py::arg("t"),
           py::arg("rotation_tol") = 1e-6)
      .def("ik_one", &SRSIK::ik_one, py::arg("R"), py::arg("p"), py::arg("psi"))
      .def("ik", &SRSIK::ik, py::arg("R"), py::arg("p"), py::arg("psi"))
      .def("sew_angle", &SRSIK::sew_angle, py::arg("q"))
      .def("family", &SRSIK::family, py::arg("R"), py::arg("p"), py::arg("psi"), py::arg("limits"),
           py::arg("least_squares"))
      .def("closest", &SRSIK::closest, py::arg("R"), py::arg("p"), py::arg("seed"), py::arg("limits"),
           py::arg("weights"), py::arg("metric"))
      .def("closest_one", &SRSIK::closest_one, py::arg("pose"), py::arg("seed"), py::arg("limits"))
      .def("kin", &SRSIK::kin);
}

}  // namespace
