/// geoik._sew_search: psi on 7R arms that are not SRS, by the search over an end joint
/// (geoik/families/sew_search.hpp), and the SEW angle of any 7R arm. A module of its own,
/// built once for the target's baseline: the search is scalar code around the held arm's
/// lane solves, and built into every instruction set's geoik._core it would have added its
/// compile time three times.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <algorithm>
#include <memory>
#include <string>
#include <vector>

#include <geoik/families/spherical.hpp>
#include <geoik/families/spherical_two_intersecting.hpp>
#include <geoik/families/sew_search.hpp>

#include "arrays.hpp"
#include "family_rows.hpp"
#include "one_pose.hpp"
#include "seven_args.hpp"

namespace py = pybind11;
using namespace geoik;
using geoik_bindings::Array;
using geoik_bindings::kinematics;
using geoik_bindings::parallel_chunks;
using geoik_bindings::require_shape;
using geoik_bindings::sew_from;
using geoik_bindings::vec3;

namespace {

using Q7 = Eigen::Matrix<double, 7, 1>;

/// The search of one arm and SEW choice, whatever the held arm's family.
struct Search {
  virtual ~Search() = default;
  virtual void solve(std::ptrdiff_t n, const double* R, const double* p, const double* psi,
                     double* Q, bool* is_ls) const = 0;
  virtual double sew_angle(const double* q) const = 0;
  virtual int held_rows() const = 0;  // rows per held angle: the held arm's solutions
  virtual int max_held() const = 0;   // held angles a held() call takes
  virtual void held(const double* R, const double* p, const double* theta, int K, double* Q,
                    bool* ok) const = 0;
  virtual void closest(const double* R, const double* p, const Q7& seed, const Eigen::Matrix<double, 7, 2>& limits,
                       const Q7& w, JointMetric metric, double* q, int& branch, double& distance,
                       double& theta) const = 0;
};

template <typename F> struct SearchOf final : Search {
  SewSearch<typename F::template Solver<double>, double> search;
  SearchOf(typename F::template Solver<double> solver, const EndLock<double>& lock,
           const Kinematics<double, 7>& kin, const Sew<double>& sew, bool near,
           SewSearchOptions o)
      : search(std::move(solver), lock, kin, sew, near, o) {}
  void solve(std::ptrdiff_t n, const double* R, const double* p, const double* psi, double* Q,
             bool* is_ls) const override {
    search.solve(n, R, p, psi, Q, is_ls);
  }
  double sew_angle(const double* q) const override { return search.sew_angle(q); }
  int held_rows() const override { return decltype(search)::M; }
  int max_held() const override { return decltype(search)::max_samples; }
  void held(const double* R, const double* p, const double* theta, int K, double* Q,
            bool* ok) const override {
    search.held(R, p, theta, K, Q, ok);
  }
  void closest(const double* R, const double* p, const Q7& seed, const Eigen::Matrix<double, 7, 2>& limits,
               const Q7& w, JointMetric metric, double* q, int& branch, double& distance,
               double& theta) const override {
    const auto c = search.closest(R, p, seed, limits, w, metric);
    Eigen::Map<Q7> out(q);
    out = c.q;
    branch = c.branch, distance = c.distance, theta = c.theta;
  }
};

struct PySearch {
  std::unique_ptr<Search> s;
  static constexpr int rows = 16;

  /// n poses with n angles: Q (n, 16, 7), is_ls (n, 16); threads for the stack.
  py::tuple ik(const Array& R, const Array& p, const Array& psi, int threads) const {
    require_shape(R, {-1, 3, 3}, "R");
    const py::ssize_t n = R.shape(0);
    require_shape(p, {n, 3}, "p");
    require_shape(psi, {n}, "psi");
    if (threads < 1) throw py::value_error("_sew_search: threads must be at least 1");
    Array Q({n, py::ssize_t(rows), py::ssize_t(7)});
    py::array_t<bool> is_ls({n, py::ssize_t(rows)});
    const double *R_in = R.data(), *p_in = p.data(), *a_in = psi.data();
    double* q_out = Q.mutable_data();
    bool* ls_out = is_ls.mutable_data();
    {
      py::gil_scoped_release release;
      parallel_chunks(n, threads, 16, 1, [&](py::ssize_t b, py::ssize_t e) {
        s->solve(e - b, R_in + 9 * b, p_in + 3 * b, a_in + b, q_out + 7 * rows * b, ls_out + rows * b);
      });
    }
    return py::make_tuple(Q, is_ls);
  }

  Array sew_angle(const Array& q) const {
    require_shape(q, {-1, 7}, "q");
    Array out(q.shape(0));
    for (py::ssize_t i = 0; i < q.shape(0); ++i) out.mutable_data()[i] = s->sew_angle(q.data() + 7 * i);
    return out;
  }

  /// ik_all of one pose R (3, 3), p (3,) with the held joint at theta (K,): every branch
  /// (held(), max_held angles a call), then the exact rows within limits (7, 2) that
  /// family_rows keeps -> (q (L, 7), is_ls (L,), branch (L,), theta (L,)); None unless R and
  /// p are a pose one_pose takes within rotation_tol (the Python layer then checks).
  py::object family(const py::handle& R_in, const py::handle& p_in, const Array& theta,
                    const Array& limits, double rotation_tol) const {
    require_shape(theta, {-1}, "theta");
    require_shape(limits, {7, 2}, "limits");
    Mat3d R_0T;
    Vec3d p_0T;
    if (!geoik_bindings::one_pose(R_in, p_in, rotation_tol, R_0T, p_0T)) return py::none();
    const Eigen::Matrix<double, 3, 3, Eigen::RowMajor> R = R_0T;
    const py::ssize_t K = theta.shape(0);
    const int M = s->held_rows(), chunk = s->max_held();
    std::vector<double> Q(7 * M * K);
    std::vector<char> ls(M * K);  // is_ls: not ok
    {
      py::gil_scoped_release release;
      std::vector<char> ok(M * chunk);
      for (py::ssize_t k = 0; k < K; k += chunk) {
        const int n = int(std::min<py::ssize_t>(chunk, K - k));
        s->held(R.data(), p_0T.data(), theta.data() + k, n, Q.data() + 7 * M * k,
                reinterpret_cast<bool*>(ok.data()));
        for (int i = 0; i < M * n; ++i) ls[M * k + i] = !ok[i];
      }
    }
    return geoik_bindings::family_rows(
        Q.data(), reinterpret_cast<const bool*>(ls.data()), theta.data(), K, M,
        Eigen::Map<const Eigen::Matrix<double, 7, 2, Eigen::RowMajor>>(limits.data()), false);
  }

  /// ik_closest of one pose with the default metric and weights (l2, ones), in one step from
  /// Python: one_closest_args's pose and seed -> one_choice's tuple (psi the answer's SEW
  /// angle); None for anything else, or where no exact solution fits the limits (the Python
  /// layer's search takes those).
  py::object closest_one(const py::tuple& pose, const py::handle& seed_in, const Array& limits,
                         double rotation_tol) const {
    Mat3d R_0T;
    Vec3d p_0T;
    Q7 seed;
    if (!geoik_bindings::one_closest_args(pose, seed_in, rotation_tol, R_0T, p_0T, seed)) return py::none();
    require_shape(limits, {7, 2}, "limits");
    const Eigen::Matrix<double, 3, 3, Eigen::RowMajor> R = R_0T;
    const Eigen::Matrix<double, 7, 2> lim = Eigen::Map<const Eigen::Matrix<double, 7, 2, Eigen::RowMajor>>(limits.data());
    Q7 q;
    int branch;
    double distance, theta, psi;
    {
      py::gil_scoped_release release;
      s->closest(R.data(), p_0T.data(), seed, lim, Q7::Ones(), JointMetric::l2, q.data(), branch, distance, theta);
      psi = std::isfinite(distance) ? s->sew_angle(q.data()) : 0.0;
    }
    if (!std::isfinite(distance)) return py::none();
    return geoik_bindings::one_choice(q, false, branch, distance, psi);
  }

  /// ik_closest over the held joint for n poses: R (n, 3, 3), p (n, 3), seed (n, 7), limits
  /// (7, 2), weights (7,), metric "l2", "l1" or "linf" -> (q (n, 7), branch (n,), distance
  /// (n,), theta (n,)).
  py::tuple closest(const Array& R, const Array& p, const Array& seed, const Array& limits,
                    const Array& weights, const std::string& metric) const {
    const auto a = geoik_bindings::closest_args(R, p, seed, limits, weights, metric);
    const py::ssize_t n = a.n;
    const JointMetric m = a.metric == 0 ? JointMetric::l2 : a.metric == 1 ? JointMetric::l1 : JointMetric::linf;
    Array q({n, py::ssize_t(7)}), dist(n), theta(n);
    py::array_t<int> branch(n);
    const double *R_in = R.data(), *p_in = p.data(), *s_in = seed.data();
    double *q_out = q.mutable_data(), *d_out = dist.mutable_data(), *t_out = theta.mutable_data();
    int* b_out = branch.mutable_data();
    {
      py::gil_scoped_release release;
      for (py::ssize_t i = 0; i < n; ++i)
        s->closest(R_in + 9 * i, p_in + 3 * i, Q7(s_in + 7 * i), a.limits, a.weights, m, q_out + 7 * i, b_out[i], d_out[i], t_out[i]);
    }
    return py::make_tuple(q, branch, dist, theta);
  }
};

/// The SEW angle of any 7R arm (SewPoints), for the arms the search does not take.
struct PySew {
  Kinematics<double, 7> kin;
  SewPoints<double> points;
  Sew<double> sew;
  Array sew_angle(const Array& q) const {
    require_shape(q, {-1, 7}, "q");
    Array out(q.shape(0));
    for (py::ssize_t i = 0; i < q.shape(0); ++i) {
      const Q7 qi(q.data() + 7 * i);
      const Pose<double> X = fwdkin(kin, qi);
      out.mutable_data()[i] = points.psi(qi.data(), X.R, X.p, sew);
    }
    return out;
  }
  /// (S (3,), w_T (3,)): S in the base frame, W in the tool frame.
  py::tuple sew_points() const {
    Array S(3), w(3);
    for (int k = 0; k < 3; ++k) S.mutable_data()[k] = points.S()[k], w.mutable_data()[k] = points.w_T()[k];
    return py::make_tuple(S, w);
  }
};

}  // namespace

PYBIND11_MODULE(_sew_search, m) {
  m.doc() = "geoik's psi search for 7R arms that are not SRS (use geoik.Robot, which validates inputs).";
  py::class_<PySearch>(m, "SewSearch")
      .def("ik", &PySearch::ik, py::arg("R"), py::arg("p"), py::arg("psi"), py::arg("threads") = 1)
      .def("sew_angle", &PySearch::sew_angle, py::arg("q"))
      .def("family", &PySearch::family, py::arg("R"), py::arg("p"), py::arg("theta"),
           py::arg("limits"), py::arg("rotation_tol"))
      .def("closest", &PySearch::closest, py::arg("R"), py::arg("p"), py::arg("seed"), py::arg("limits"),
           py::arg("weights"), py::arg("metric"))
      .def("closest_one", &PySearch::closest_one, py::arg("pose"), py::arg("seed"), py::arg("limits"),
           py::arg("rotation_tol"));
  // sew_search(family, H6, P6, R6: the held arm in its family's form; joint, reversed, h, p,
  // R_7T: the lock; H, P, R_7T: the 7R arm; sew, r, t; near; samples)
  m.def("sew_search", [](const std::string& family, const Array& H6, const Array& P6,
                         const Array& R6, int joint, bool reversed, const Array& h,
                         const Array& p, const Array& R_7T, const Array& H, const Array& P,
                         const Array& R_T, const std::string& kind, const Array& r,
                         const Array& t, bool near, int samples) {
    if (joint != 0 && joint != 6) throw py::value_error("_sew_search: joint must be 0 or 6");
    EndLock<double> lock;
    lock.joint = joint, lock.reversed = reversed, lock.h = vec3(h, "h"), lock.p = vec3(p, "p");
    require_shape(R_7T, {3, 3}, "R_7T");
    lock.R_7T = Eigen::Map<const geoik_bindings::RowMat<3, 3>>(R_7T.data());
    const Kinematics<double, 7> kin = kinematics<7>(H, P, R_T);
    const Sew<double> sew = sew_from(kind, r, t);
    SewSearchOptions o;
    o.samples = samples;
    PySearch out;
    bool found = false;
    // The families a held arm falls in where the 7R arm's shoulder or wrist is spherical (every
    // preset's is spherical_two_intersecting); each family more here adds about 15 s to this
    // module's compile. Another family: ValueError, and the Python Robot offers locked= only.
    const auto take = [&](auto f) {
      using F = decltype(f);
      if (found || family != F::name) return;
      found = true;
      try {
        out.s = std::make_unique<SearchOf<F>>(F::solver(kinematics(H6, P6, R6)), lock, kin, sew, near, o);
      } catch (const std::invalid_argument& e) {
        throw py::value_error(e.what());
      }
    };
    take(SphericalTwoIntersectingFamily{});
    take(SphericalFamily{});
    if (!found) throw py::value_error("_sew_search: no search for a held arm of family '" + family + "'");
    return out;
  }, py::arg("family"), py::arg("H6"), py::arg("P6"), py::arg("R6"), py::arg("joint"),
     py::arg("reversed"), py::arg("h"), py::arg("p"), py::arg("R_7T"), py::arg("H"),
     py::arg("P"), py::arg("R_T"), py::arg("sew"), py::arg("r"), py::arg("t"), py::arg("near"),
     py::arg("samples") = 128);
  py::class_<PySew>(m, "Sew7")
      .def(py::init([](const Array& H, const Array& P, const Array& R_T, const std::string& kind,
                       const Array& r, const Array& t) {
             const Kinematics<double, 7> kin = kinematics<7>(H, P, R_T);
             return PySew{kin, SewPoints<double>(kin), sew_from(kind, r, t)};
           }), py::arg("H"), py::arg("P"), py::arg("R_T"), py::arg("sew"), py::arg("r"), py::arg("t"))
      .def("sew_angle", &PySew::sew_angle, py::arg("q"))
      .def("sew_points", &PySew::sew_points);
}
