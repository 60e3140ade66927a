/// geoik._core: thin pybind11 bindings of the header-only core (double precision).
/// Shapes are checked again here as the last line of defence; python/geoik validates
/// first and gives the user-facing messages.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include <geoik/geoik.hpp>

#include "arrays.hpp"
#include "family_stacks.hpp"
#include "fast_ik.hpp"
#include "one_pose.hpp"
#include <geoik/sp5.hpp>
#include <geoik/sp6.hpp>

namespace py = pybind11;
using namespace geoik;

void bind_reach(py::module_& m);  // reach.cpp: geoik.reach's kernels

namespace geoik {
GEOIK_FAMILY_STACKS(GEOIK_DEFINE_STACK)  // family_stacks.hpp: reach.cpp uses these too
}  // namespace geoik

namespace {

using geoik_bindings::Array;
using geoik_bindings::parallel_chunks;
using geoik_bindings::kinematics;
using geoik_bindings::kinematics_n;
using geoik_bindings::one_pose;
using geoik_bindings::one_transform;
using geoik_bindings::orthonormality_error;
using geoik_bindings::require_shape;
using geoik_bindings::RowMat;
using geoik_bindings::vec3;
using geoik_bindings::with_family;

template <int N> py::tuple to_numpy(const Kinematics<double, N>& kin) {
  Array H({3, N}), P({3, N + 1}), R({3, 3});
  Eigen::Map<RowMat<3, N>>(H.mutable_data()) = kin.H;
  Eigen::Map<RowMat<3, N + 1>>(P.mutable_data()) = kin.P;
  Eigen::Map<RowMat<3, 3>>(R.mutable_data()) = kin.R_6T;
  return py::make_tuple(H, P, R);
}

Array roots(const SolutionSet<double, 2>& s) {
  Array theta(s.size());
  for (int i = 0; i < s.size(); ++i) theta.mutable_data()[i] = s[i];
  return theta;
}

/// FK of a stack of joint vectors: q (n, N) -> R (n, 3, 3), p (n, 3).
template <int N> py::tuple fwdkin_batch(const Kinematics<double, N>& kin, const Array& q) {
  require_shape(q, {-1, N}, "q");
  const py::ssize_t n = q.shape(0);
  Array R({n, py::ssize_t(3), py::ssize_t(3)}), p({n, py::ssize_t(3)});
  const double* q_in = q.data();
  double* R_out = R.mutable_data();
  double* p_out = p.mutable_data();
  {
    py::gil_scoped_release release;
    for (py::ssize_t i = 0; i < n; ++i) {
      const Pose<double> X = fwdkin(kin, VecN<double, N>(q_in + N * i));
      Eigen::Map<RowMat<3, 3>>(R_out + 9 * i) = X.R;
      Eigen::Map<Vec3d>(p_out + 3 * i) = X.p;
    }
  }
  return py::make_tuple(R, p);
}

/// FastIk's solve for a solver type S (ExactSolver or NearSolver): (R, p) or (T).
template <typename S>
PyObject* fast_solve(const void* solver, PyObject* const* args, Py_ssize_t nargs) {
  const S& s = *static_cast<const S*>(solver);
  py::object out;
  if (nargs == 2) {
    out = s.ik_one(args[0], args[1], -1);
  } else {
    Mat3d R_0T;
    Vec3d p_0T;
    if (one_transform(args[0], s.rotation_tol, R_0T, p_0T)) out = s.solve_one(R_0T, p_0T, -1);
  }
  return out && !out.is_none() ? out.release().ptr() : nullptr;
}

/// The pose-stack arguments of the ik methods, checked; mask holds valid's copy if given.
const bool* stack_arguments(const Array& R, const Array& p, const py::object& valid, int threads,
                            int branch, int max_solutions,
                            py::array_t<bool, py::array::c_style | py::array::forcecast>& mask) {
  require_shape(R, {-1, 3, 3}, "R");
  require_shape(p, {-1, 3}, "p");
  if (R.shape(0) != p.shape(0)) throw py::value_error("_core: R and p differ in length");
  if (threads < 1) throw py::value_error("_core: threads must be at least 1");
  if (branch >= max_solutions) throw py::value_error("_core: branch out of range");
  if (valid.is_none()) return nullptr;
  mask = valid.cast<py::array_t<bool, py::array::c_style | py::array::forcecast>>();
  if (mask.ndim() != 1 || mask.shape(0) != R.shape(0))
    throw py::value_error("_core: valid must have shape (N,)");
  return mask.data();
}

/// An arm exactly in family F, ready to solve: its closed-form solver (lane_io.hpp runs one
/// pose and stacks through the same lanes code).
template <typename F> struct ExactSolver {
  typename F::template Solver<double> solver;
  double rotation_tol;
  static constexpr int M = F::max_solutions, N = F::dof;

  /// The one-pose fast path: R a float64 (3, 3) array and p a float64 (3,) array, both
  /// finite, R a rotation within rotation_tol. Returns (Q (M, dof), is_ls (M,)), or for a
  /// branch in [0, M) that solution alone, (q (dof,), is_ls); None for anything else, which
  /// the Python layer then checks and answers with a clear error.
  py::object ik_one(const py::handle& R_in, const py::handle& p_in, int branch) const {
    if (branch >= M) throw py::value_error("_core: branch out of range");
    Mat3d R_0T;
    Vec3d p_0T;
    if (!one_pose(R_in, p_in, rotation_tol, R_0T, p_0T)) return py::none();
    return solve_one(R_0T, p_0T, branch);
  }

  /// A 7R arm's one pose with joint `joint` held at `angle`, this solver the 6R arm left
  /// (reversed: seen from the tool, its joints the 7R arm's in reverse): (Q (M, 7), is_ls
  /// (M,)), the held joint at angle; None for a pose ik_one does not take. geoik.seven_dof's
  /// locked= on one pose, with no NumPy in between.
  /// moved (M (3, 3), m (3,)), an end joint held: this solver is the arm held at 0 and the
  /// pose moves to it first (geoik.seven_dof._EndLocked): joint 6, R M and p + R m; joint 0,
  /// M R and M (p - m) + m (m: joint 1's origin). Each entry summed in the order
  /// _EndLocked.move sums it (no contraction: -ffp-contract=off).
  py::object ik_one_locked(const py::handle& R_in, const py::handle& p_in, int joint,
                           double angle, bool reversed, const py::object& moved) const {
    static_assert(N == 6, "a 7R arm's joint held leaves a 6R arm");
    if (joint < 0 || joint > 6) throw py::value_error("_core: joint out of range");
    Mat3d R_0T;
    Vec3d p_0T;
    if (!one_pose(R_in, p_in, rotation_tol, R_0T, p_0T)) return py::none();
    if (!moved.is_none()) {
      if (joint != 0 && joint != 6) throw py::value_error("_core: moved is for joint 0 or 6");
      const auto pair = moved.cast<py::tuple>();
      const Array M_in = pair[0].cast<Array>(), m_in = pair[1].cast<Array>();
      require_shape(M_in, {3, 3}, "M");
      const Mat3d Mv = Eigen::Map<const RowMat<3, 3>>(M_in.data());
      const Vec3d m = vec3(m_in, "m");
      Mat3d R0;
      Vec3d p0;
      const Vec3d d = p_0T - m;  // (joint 0)
      for (int i = 0; i < 3; ++i) {
        for (int k = 0; k < 3; ++k)
          R0(i, k) = joint == 6
                         ? R_0T(i, 0) * Mv(0, k) + R_0T(i, 1) * Mv(1, k) + R_0T(i, 2) * Mv(2, k)
                         : Mv(i, 0) * R_0T(0, k) + Mv(i, 1) * R_0T(1, k) + Mv(i, 2) * R_0T(2, k);
        p0[i] = joint == 6 ? p_0T[i] + (R_0T(i, 0) * m[0] + R_0T(i, 1) * m[1] + R_0T(i, 2) * m[2])
                           : (Mv(i, 0) * d[0] + Mv(i, 1) * d[1] + Mv(i, 2) * d[2]) + m[i];
      }
      R_0T = R0, p_0T = p0;
    }
    if (reversed) {  // the base's pose in the tool frame
      R_0T.transposeInPlace();
      p_0T = -(R_0T * p_0T);
    }
    const RowMat<3, 3> R = R_0T;
    std::array<double, 6 * M> Q6;
    Array Q({M, 7});
    py::array_t<bool> is_ls(M);
    lanes::solve_pose(solver, R.data(), p_0T.data(), -1, Q6.data(), is_ls.mutable_data());
    double* q = Q.mutable_data();
    for (int r = 0; r < M; ++r)
      for (int i = 0, k = 0; i < 7; ++i)
        q[7 * r + i] = i == joint ? angle : Q6[6 * r + (reversed ? 5 - k++ : k++)];
    return py::make_tuple(Q, is_ls);
  }

  /// One checked pose: (Q (M, dof), is_ls (M,)), or for a branch (q (dof,), is_ls).
  py::object solve_one(const Mat3d& R_0T, const Vec3d& p_0T, int branch) const {
    const RowMat<3, 3> R = R_0T;
    if (branch >= 0) {
      Array q(N);
      bool is_ls;
      lanes::solve_pose(solver, R.data(), p_0T.data(), branch, q.mutable_data(), &is_ls);
      return py::make_tuple(q, py::bool_(is_ls));
    }
    Array Q({M, N});
    py::array_t<bool> is_ls(M);
    lanes::solve_pose(solver, R.data(), p_0T.data(), -1, Q.mutable_data(), is_ls.mutable_data());
    return py::make_tuple(Q, is_ls);
  }

  /// R (n, 3, 3), p (n, 3) -> Q (n, M, dof), is_ls (n, M); for a branch in [0, M) only that
  /// solution, Q (n, dof), is_ls (n,). The GIL is released while solving. valid (n,) bool
  /// or None: rows of poses with valid[i] false are NaN, flagged least-squares. Each pose's
  /// answer depends on that pose alone (the last pass is padded with copies of its last
  /// pose), so any split among threads gives the same bits.
  py::tuple ik(const Array& R, const Array& p, const py::object& valid, int threads,
               int branch) const {
    py::array_t<bool, py::array::c_style | py::array::forcecast> mask;
    const bool* ok = stack_arguments(R, p, valid, threads, branch, M, mask);
    const py::ssize_t n = R.shape(0);
    const int rows = branch < 0 ? M : 1;
    Array Q = branch < 0 ? Array({n, py::ssize_t(M), py::ssize_t(N)}) : Array({n, py::ssize_t(N)});
    py::array_t<bool> is_ls = branch < 0 ? py::array_t<bool>({n, py::ssize_t(M)})
                                         : py::array_t<bool>(n);
    const double *R_in = R.data(), *p_in = p.data();
    double* Q_out = Q.mutable_data();
    bool* ls_out = is_ls.mutable_data();
    const auto solve_range = [&](py::ssize_t begin, py::ssize_t end) {
      lanes::solve_poses(solver, end - begin, R_in + 9 * begin, p_in + 3 * begin, branch,
                         Q_out + rows * N * begin, ls_out + rows * begin);
      if (ok)
        for (py::ssize_t i = begin; i < end; ++i)
          if (!ok[i]) {
            std::fill(Q_out + rows * N * i, Q_out + rows * N * (i + 1), std::nan(""));
            std::fill(ls_out + rows * i, ls_out + rows * (i + 1), true);
          }
    };
    {
      py::gil_scoped_release release;
      parallel_chunks(n, threads, 4096, lanes::Pack<double>::size, solve_range);
    }
    return py::make_tuple(Q, is_ls);
  }
};

/// An arm nearly in family F (NearFamilySolver): the same ik and ik_one as ExactSolver, and
/// ik_refined with the per-solution figures.
template <typename F> struct NearSolver {
  NearFamilySolver<F, double> solver;
  double rotation_tol;
  static constexpr int M = F::max_solutions;

  py::object ik_one(const py::handle& R_in, const py::handle& p_in, int branch) const {
    if (branch >= M) throw py::value_error("_core: branch out of range");
    Mat3d R_0T;
    Vec3d p_0T;
    if (!one_pose(R_in, p_in, rotation_tol, R_0T, p_0T)) return py::none();
    return solve_one(R_0T, p_0T, branch);
  }

  py::object solve_one(const Mat3d& R_0T, const Vec3d& p_0T, int branch) const {
    if (branch >= 0) {
      const auto one = solver.solve_branch(R_0T, p_0T, branch);
      Array q(6);
      Eigen::Map<Vec6d>(q.mutable_data()) = one.first.q;
      return py::make_tuple(q, py::bool_(one.second));
    }
    const auto sol = solver.solve(R_0T, p_0T);
    Array Q({M, 6});
    py::array_t<bool> is_ls(M);
    for (int j = 0; j < M; ++j) {
      Eigen::Map<Vec6d>(Q.mutable_data() + 6 * j) = sol.sol[j].q;
      is_ls.mutable_data()[j] = sol.is_ls[j];
    }
    return py::make_tuple(Q, is_ls);
  }

  py::tuple ik(const Array& R, const Array& p, const py::object& valid, int threads,
               int branch) const {
    const py::tuple all = ik_refined(R, p, valid, threads, branch);
    return py::make_tuple(all[0], all[1]);
  }

  /// R (n, 3, 3), p (n, 3) -> Q (n, M, 6), is_ls, position_error, orientation_error,
  /// iterations, converged (n, M); for a branch in [0, M) only that solution, (n, 6) and
  /// (n,). Invalid poses (valid[i] false, or not finite) get NaN rows and errors, flagged.
  py::tuple ik_refined(const Array& R, const Array& p, const py::object& valid, int threads,
                       int branch) const {
    py::array_t<bool, py::array::c_style | py::array::forcecast> mask;
    const bool* ok = stack_arguments(R, p, valid, threads, branch, M, mask);
    const py::ssize_t n = R.shape(0);
    const int rows = branch < 0 ? M : 1;
    const auto shape = [&](bool with_q) {
      std::vector<py::ssize_t> s{n};
      if (branch < 0) s.push_back(M);
      if (with_q) s.push_back(6);
      return s;
    };
    Array Q(shape(true)), pos(shape(false)), ori(shape(false));
    py::array_t<bool> is_ls(shape(false)), converged(shape(false));
    py::array_t<int> iterations(shape(false));
    const double *R_in = R.data(), *p_in = p.data();
    double *Q_out = Q.mutable_data(), *pos_out = pos.mutable_data(),
           *ori_out = ori.mutable_data();
    bool *ls_out = is_ls.mutable_data(), *conv_out = converged.mutable_data();
    int* it_out = iterations.mutable_data();
    const auto put = [&](py::ssize_t k, const Refinement<double>& r, bool flagged) {
      Eigen::Map<Vec6d>(Q_out + 6 * k) = r.q;
      pos_out[k] = r.position_error, ori_out[k] = r.orientation_error;
      it_out[k] = r.iterations, conv_out[k] = r.converged, ls_out[k] = flagged;
    };
    const auto solve_range = [&](py::ssize_t begin, py::ssize_t end) {
      const double nan = std::nan("");
      const Refinement<double> none{Vec6d::Constant(nan), nan, nan, 0, false};
      for (py::ssize_t i = begin; i < end; ++i) {
        const Mat3d R_0T = Eigen::Map<const RowMat<3, 3>>(R_in + 9 * i);
        const Vec3d p_0T(p_in + 3 * i);
        if ((ok && !ok[i]) || !R_0T.allFinite() || !p_0T.allFinite()) {
          for (int j = 0; j < rows; ++j) put(rows * i + j, none, true);
          continue;
        }
        if (branch >= 0) {
          const auto one = solver.solve_branch(R_0T, p_0T, branch);
          put(i, one.first, one.second);
          continue;
        }
        const auto sol = solver.solve(R_0T, p_0T);
        for (int j = 0; j < M; ++j) put(M * i + j, sol.sol[j], sol.is_ls[j]);
      }
    };
    {
      py::gil_scoped_release release;
      parallel_chunks(n, threads, 16, 1, solve_range);  // ~5 us a pose
    }
    return py::make_tuple(Q, is_ls, pos, ori, iterations, converged);
  }
};

/// The first of a stack of matrices (N, 3, 3) that is not a rotation: max |R^T R - I| above
/// tol, or det <= 0. Returns (index or -1, its error, its determinant); one pass, no copies.
py::tuple first_non_rotation(const Array& R, double tol) {
  require_shape(R, {-1, 3, 3}, "R");
  const double* data = R.data();
  for (py::ssize_t i = 0; i < R.shape(0); ++i) {
    const Mat3d M = Eigen::Map<const RowMat<3, 3>>(data + 9 * i);
    const double err = orthonormality_error(M);
    const double det = M.determinant();
    if (!(err <= tol) || !(det > 0)) return py::make_tuple(i, err, det);
  }
  return py::make_tuple(-1, 0.0, 1.0);
}

/// Per matrix of a stack (N, 3, 3): max |R^T R - I| and det, NaN where an entry is not finite.
py::tuple rotation_errors(const Array& R) {
  require_shape(R, {-1, 3, 3}, "R");
  const py::ssize_t n = R.shape(0);
  Array err(n), det(n);
  const double* data = R.data();
  for (py::ssize_t i = 0; i < n; ++i) {
    const Mat3d M = Eigen::Map<const RowMat<3, 3>>(data + 9 * i);
    err.mutable_data()[i] = orthonormality_error(M);
    det.mutable_data()[i] = M.determinant();
  }
  return py::make_tuple(err, det);
}

/// solver.fast_ik(robot, IKSolutions): Robot.ik's builtin one-pose call (fast_ik.hpp).
template <typename S>
py::object bind_fast_ik(const py::object& self, const py::object& robot,
                        const py::object& result_type) {
  return geoik_bindings::make_fast_ik(self, &self.cast<const S&>(), &fast_solve<S>, robot,
                                      result_type);
}

/// The features of this CPU that the instruction-set modules need (geoik/_core.py reads
/// them from the base module before importing another). The compiler's own CPU check: it also
/// asks the operating system whether it saves the AVX registers.
py::dict cpu_features() {
  py::dict d;
#if defined(__GNUC__) && (defined(__x86_64__) || defined(__i386__))
  __builtin_cpu_init();
  d["avx2"] = bool(__builtin_cpu_supports("avx2"));
  d["fma"] = bool(__builtin_cpu_supports("fma"));
  d["avx512f"] = bool(__builtin_cpu_supports("avx512f"));
  d["avx512dq"] = bool(__builtin_cpu_supports("avx512dq"));
  d["avx512vl"] = bool(__builtin_cpu_supports("avx512vl"));
  d["avx512bw"] = bool(__builtin_cpu_supports("avx512bw"));
#endif
  return d;
}

}  // namespace

#include "seven_dof.hpp"  // the 7-joint block: the SRS family and its SEW angle

#ifndef GEOIK_MODULE  // bindings/CMakeLists.txt names one module per instruction set
#define GEOIK_MODULE _core
#define GEOIK_ISA "unnamed"
#endif

PYBIND11_MODULE(GEOIK_MODULE, m) {
  m.doc() = "geoik compiled core (use the geoik package, which validates inputs).";
  m.attr("isa") = GEOIK_ISA;
  m.attr("simd_doubles") = int(Eigen::internal::packet_traits<double>::size);
  m.def("cpu_features", &cpu_features);
  bind_reach(m);

  m.def("sp1", [](const Array& p1, const Array& p2, const Array& k) {
    const auto s = sp1(vec3(p1, "p1"), vec3(p2, "p2"), vec3(k, "k"));
    return py::make_tuple(s.theta, s.is_ls);
  }, py::arg("p1"), py::arg("p2"), py::arg("k"));

  m.def("sp2", [](const Array& p1, const Array& p2, const Array& k1, const Array& k2) {
    const auto s = sp2(vec3(p1, "p1"), vec3(p2, "p2"), vec3(k1, "k1"), vec3(k2, "k2"));
    Array theta1(s.size()), theta2(s.size());
    for (int i = 0; i < s.size(); ++i) {
      theta1.mutable_data()[i] = s[i][0];
      theta2.mutable_data()[i] = s[i][1];
    }
    return py::make_tuple(theta1, theta2, s.is_ls[0]);
  }, py::arg("p1"), py::arg("p2"), py::arg("k1"), py::arg("k2"));

  m.def("sp3", [](const Array& p1, const Array& p2, const Array& k, double d) {
    const auto s = sp3(vec3(p1, "p1"), vec3(p2, "p2"), vec3(k, "k"), d);
    return py::make_tuple(roots(s), s.is_ls[0]);
  }, py::arg("p1"), py::arg("p2"), py::arg("k"), py::arg("d"));

  m.def("sp4", [](const Array& h, const Array& p, const Array& k, double d) {
    const auto s = sp4(vec3(h, "h"), vec3(p, "p"), vec3(k, "k"), d);
    return py::make_tuple(roots(s), s.is_ls[0]);
  }, py::arg("h"), py::arg("p"), py::arg("k"), py::arg("d"));

  // SP5 and SP6: one array per angle and one is_ls per solution; no solution at all means
  // ill-posed (the Python layer raises).
  m.def("sp5", [](const Array& p0, const Array& p1, const Array& p2, const Array& p3,
                  const Array& k1, const Array& k2, const Array& k3) {
    const auto s = sp5(vec3(p0, "p0"), vec3(p1, "p1"), vec3(p2, "p2"), vec3(p3, "p3"),
                       vec3(k1, "k1"), vec3(k2, "k2"), vec3(k3, "k3"));
    Array theta1(s.size()), theta2(s.size()), theta3(s.size());
    py::array_t<bool> is_ls(s.size());
    for (int i = 0; i < s.size(); ++i) {
      theta1.mutable_data()[i] = s[i][0];
      theta2.mutable_data()[i] = s[i][1];
      theta3.mutable_data()[i] = s[i][2];
      is_ls.mutable_data()[i] = s.is_ls[i];
    }
    return py::make_tuple(theta1, theta2, theta3, is_ls);
  }, py::arg("p0"), py::arg("p1"), py::arg("p2"), py::arg("p3"), py::arg("k1"), py::arg("k2"),
     py::arg("k3"));

  m.def("sp6", [](const Array& H, const Array& K, const Array& P, double d1, double d2) {
    for (auto [a, name] : {std::pair{&H, "H"}, {&K, "K"}, {&P, "P"}})
      require_shape(*a, {3, 4}, name);
    const auto s = sp6<double>(Eigen::Map<const RowMat<3, 4>>(H.data()),
                               Eigen::Map<const RowMat<3, 4>>(K.data()),
                               Eigen::Map<const RowMat<3, 4>>(P.data()), d1, d2);
    Array theta1(s.size()), theta2(s.size());
    py::array_t<bool> is_ls(s.size());
    for (int i = 0; i < s.size(); ++i) {
      theta1.mutable_data()[i] = s[i][0];
      theta2.mutable_data()[i] = s[i][1];
      is_ls.mutable_data()[i] = s.is_ls[i];
    }
    return py::make_tuple(theta1, theta2, is_ls);
  }, py::arg("H"), py::arg("K"), py::arg("P"), py::arg("d1"), py::arg("d2"));

  m.def("first_non_rotation", &first_non_rotation, py::arg("R"), py::arg("tol"));
  m.def("rotation_errors", &rotation_errors, py::arg("R"));

  m.def("rot", [](const Array& k, double theta) {
    Array R({3, 3});
    Eigen::Map<RowMat<3, 3>>(R.mutable_data()) = rot(vec3(k, "k"), theta);
    return R;
  }, py::arg("k"), py::arg("theta"));

  m.def("dh_to_kin", [](const Array& alpha, const Array& a, const Array& d, const Array& theta) {
    for (auto* x : {&alpha, &a, &d, &theta}) require_shape(*x, {6}, "DH parameters");
    return to_numpy(dh_to_kin(Vec6d(alpha.data()), Vec6d(a.data()), Vec6d(d.data()),
                              Vec6d(theta.data())));
  }, py::arg("alpha"), py::arg("a"), py::arg("d"), py::arg("theta"));

  m.def("fwdkin", [](const Array& H, const Array& P, const Array& R_6T, const Array& q) {
    if (H.ndim() == 2 && H.shape(1) == 7) return fwdkin_batch(kinematics<7>(H, P, R_6T), q);
    return fwdkin_batch(kinematics<6>(H, P, R_6T), q);
  }, py::arg("H"), py::arg("P"), py::arg("R_6T"), py::arg("q"));

  m.def("refine", [](const Array& H, const Array& P, const Array& R_6T, const Array& R,
                     const Array& p, const Array& Q, double tol_p, double tol_R, int max_it) {
    // Every solution Q (N, M, 6) of poses R (N, 3, 3), p (N, 3), refined on (H, P, R_6T).
    const Kinematics<double> kin = kinematics(H, P, R_6T);
    require_shape(R, {-1, 3, 3}, "R");
    require_shape(p, {-1, 3}, "p");
    require_shape(Q, {-1, -1, 6}, "Q");
    const py::ssize_t n = R.shape(0), m = Q.shape(1);
    if (p.shape(0) != n || Q.shape(0) != n) throw py::value_error("_core: lengths differ");
    Array Q_out({n, m, py::ssize_t(6)}), pos({n, m}), ori({n, m});
    py::array_t<bool> converged({n, m});
    py::array_t<int> iterations({n, m});
    const double *R_in = R.data(), *p_in = p.data(), *Q_in = Q.data();
    double *q_out = Q_out.mutable_data(), *pos_out = pos.mutable_data(),
           *ori_out = ori.mutable_data();
    bool* conv_out = converged.mutable_data();
    int* it_out = iterations.mutable_data();
    const double size = arm_size(kin);
    {
      py::gil_scoped_release release;
      for (py::ssize_t i = 0; i < n; ++i) {
        const Mat3d R_0T = Eigen::Map<const RowMat<3, 3>>(R_in + 9 * i);
        const Vec3d p_0T(p_in + 3 * i);
        for (py::ssize_t j = 0; j < m; ++j) {
          const py::ssize_t k = i * m + j;
          const auto r = refine(kin, R_0T, p_0T, Vec6d(Q_in + 6 * k), tol_p, tol_R, max_it, size);
          Eigen::Map<Vec6d>(q_out + 6 * k) = r.q;
          pos_out[k] = r.position_error, ori_out[k] = r.orientation_error;
          conv_out[k] = r.converged, it_out[k] = r.iterations;
        }
      }
    }
    return py::make_tuple(Q_out, converged, iterations, pos, ori);
  }, py::arg("H"), py::arg("P"), py::arg("R_6T"), py::arg("R"), py::arg("p"), py::arg("Q"),
     py::arg("tol_p"), py::arg("tol_R"), py::arg("max_iterations"));

  m.attr("exact_gap") = exact_gap;  // geoik::exact_gap, geoik::near_gap: classify's thresholds
  m.attr("near_gap") = near_gap;

  m.def("families", [] {
    // The registry (geoik/families.hpp): name, title, dof, max_solutions, branch bit names,
    // and the axes the singular measures turn about (arm_measures: wrist, elbow; 0-based).
    py::list out;
    for_each_family([&](auto family) {
      using F = decltype(family);
      py::list bits;
      for (const char* b : F::bit_names) bits.append(b);
      out.append(py::dict(py::arg("name") = F::name, py::arg("title") = F::title,
                          py::arg("dof") = F::dof, py::arg("max_solutions") = F::max_solutions,
                          py::arg("bit_names") = bits,
                          py::arg("measure_axes") = py::make_tuple(F::wrist_axis, F::elbow_axis)));
    });
    return out;
  });

  m.def("conditions", [](const std::string& name, const Array& H, const Array& P) {
    // The family's structure test on (H, P): a list of (condition, gap, is_angle).
    py::list out;
    with_family(name, [&](auto family) {
      for (const Condition& c : decltype(family)::conditions(kinematics_n<6>(H, P)))
        out.append(py::make_tuple(c.what, c.gap, c.is_angle));
    });
    return out;
  }, py::arg("family"), py::arg("H"), py::arg("P"));

  m.def("form", [](const std::string& name, const Array& H, const Array& P, const Array& R_6T) {
    // (H, P, R_6T, sign) in the family's form; ValueError if not exactly in the family.
    py::tuple out;
    with_family(name, [&](auto family) {
      try {
        const auto f = decltype(family)::form(kinematics(H, P, R_6T));
        const py::tuple k = to_numpy(f.kin);
        Array sign(6);
        std::copy(f.sign.begin(), f.sign.end(), sign.mutable_data());
        out = py::make_tuple(k[0], k[1], k[2], sign);
      } catch (const std::invalid_argument& e) {
        throw py::value_error(e.what());
      }
    });
    return out;
  }, py::arg("family"), py::arg("H"), py::arg("P"), py::arg("R_6T"));

  m.def("nearest", [](const std::string& name, const Array& H, const Array& P,
                      const Array& R_6T) {
    // The family's exactly structured model nearest (H, P, R_6T); ValueError if not near.
    py::tuple out;
    with_family(name, [&](auto family) {
      try {
        out = to_numpy(decltype(family)::nearest(kinematics(H, P, R_6T)));
      } catch (const std::invalid_argument& e) {
        throw py::value_error(e.what());
      }
    });
    return out;
  }, py::arg("family"), py::arg("H"), py::arg("P"), py::arg("R_6T"));

  m.def("closest", [](const Array& Q, const py::array_t<bool, py::array::c_style | py::array::forcecast>& is_ls,
                      const Array& seed, const Array& limits, const std::string& metric,
                      const Array& weights) {
    // ik_closest's choice for n poses (geoik::closest): Q (n, M, dof), is_ls (n, M), seed
    // (n, dof), limits (dof, 2), weights (dof,) -> q (n, dof), is_ls, branch, distance (n,).
    require_shape(Q, {-1, -1, 6}, "Q");
    const py::ssize_t n = Q.shape(0), M = Q.shape(1);
    require_shape(seed, {n, 6}, "seed");
    require_shape(limits, {6, 2}, "limits");
    require_shape(weights, {6}, "weights");
    if (is_ls.ndim() != 2 || is_ls.shape(0) != n || is_ls.shape(1) != M)
      throw py::value_error("_core: bad shape for `is_ls`");
    const JointMetric m = metric == "l1" ? JointMetric::l1
                          : metric == "linf" ? JointMetric::linf : JointMetric::l2;
    Vec6d lower, upper;
    for (int j = 0; j < 6; ++j) lower[j] = limits.at(j, 0), upper[j] = limits.at(j, 1);
    const Vec6d w(weights.data());
    Array q({n, py::ssize_t(6)}), distance(n);
    py::array_t<bool> ls(n);
    py::array_t<int> branch(n);
    for (py::ssize_t i = 0; i < n; ++i) {
      const Closest<double, 6> c = closest<double, 6>(Q.data() + 6 * M * i, is_ls.data() + M * i,
                                                      int(M), Vec6d(seed.data() + 6 * i), lower,
                                                      upper, m, w);
      Eigen::Map<Vec6d>(q.mutable_data() + 6 * i) = c.q;
      ls.mutable_data()[i] = c.is_ls, branch.mutable_data()[i] = c.branch;
      distance.mutable_data()[i] = c.distance;
    }
    return py::make_tuple(q, ls, branch, distance);
  }, py::arg("Q"), py::arg("is_ls"), py::arg("seed"), py::arg("limits"), py::arg("metric"),
     py::arg("weights"));

  m.def("arm_size", [](const Array& H, const Array& P) {
    // The scale of every length tolerance (geoik::arm_size): link lengths, origins compacted.
    if (H.ndim() == 2 && H.shape(1) == 7) return arm_size(kinematics_n<7>(H, P));
    return arm_size(kinematics_n<6>(H, P));
  }, py::arg("H"), py::arg("P"));

  m.def("compact", [](const Array& H, const Array& P, const Array& R_6T) {
    return to_numpy(compact(kinematics(H, P, R_6T)));
  }, py::arg("H"), py::arg("P"), py::arg("R_6T"));

  m.def("exact_solver", [](const std::string& name, const Array& H, const Array& P,
                           const Array& R_6T, double rotation_tol) {
    py::object out;
    with_family(name, [&](auto family) {
      using F = decltype(family);
      try {
        out = py::cast(ExactSolver<F>{F::solver(kinematics(H, P, R_6T)), rotation_tol});
      } catch (const std::invalid_argument& e) {
        throw py::value_error(e.what());
      }
    });
    return out;
  }, py::arg("family"), py::arg("H"), py::arg("P"), py::arg("R_6T"), py::arg("rotation_tol"));

  m.def("near_solver", [](const std::string& name, const Array& H, const Array& P,
                          const Array& R_6T, const Array& H_n, const Array& P_n,
                          const Array& R_6T_n, double rotation_tol, double tol_p, double tol_R,
                          int max_iterations, int corrections, double singular_band,
                          double same_tol, double fold_nudge) {
    const NearOptions<double> options{tol_p, tol_R, max_iterations, corrections,
                                      singular_band, same_tol, fold_nudge};
    py::object out;
    with_family(name, [&](auto family) {
      using F = decltype(family);
      try {
        out = py::cast(NearSolver<F>{
            NearFamilySolver<F, double>(kinematics(H, P, R_6T), kinematics(H_n, P_n, R_6T_n),
                                        options),
            rotation_tol});
      } catch (const std::invalid_argument& e) {
        throw py::value_error(e.what());
      }
    });
    return out;
  }, py::arg("family"), py::arg("H"), py::arg("P"), py::arg("R_6T"), py::arg("H_nominal"),
     py::arg("P_nominal"), py::arg("R_6T_nominal"), py::arg("rotation_tol"), py::arg("tol_p"),
     py::arg("tol_R"), py::arg("max_iterations"), py::arg("corrections"),
     py::arg("singular_band"), py::arg("same_tol"), py::arg("fold_nudge"));

  m.def("measures", [](const std::string& name, const Array& H, const Array& P, const Array& R_6T,
                        const Array& q) {
    // The family's three signed singular measures (wrist, elbow, shoulder in metres) of each
    // q (n, 6) on kinematics in the family's form: (n, 3).
    const Kinematics<double> kin = kinematics(H, P, R_6T);
    require_shape(q, {-1, 6}, "q");
    const py::ssize_t n = q.shape(0);
    Array out({n, py::ssize_t(3)});
    with_family(name, [&](auto family) {
      using F = decltype(family);
      for (py::ssize_t i = 0; i < n; ++i) {
        const auto m = arm_measures(kin, lanes::one_lane(Vec6d(q.data() + 6 * i)), F::wrist_axis,
                                    F::elbow_axis);
        out.mutable_data()[3 * i] = m.wrist.v;
        out.mutable_data()[3 * i + 1] = m.elbow.v;
        out.mutable_data()[3 * i + 2] = m.shoulder.v;
      }
    });
    return out;
  }, py::arg("family"), py::arg("H"), py::arg("P"), py::arg("R_6T"), py::arg("q"));

  m.def("axis_relations", [](const Array& H, const Array& P) {
    // sin of the angle and distance between every pair of axes, (6, 6) each.
    const Kinematics<double> kin = kinematics_n<6>(H, P);
    Array s({6, 6}), dist({6, 6});
    for (int i = 0; i < 6; ++i)
      for (int j = 0; j < 6; ++j) {
        s.mutable_data()[6 * i + j] = axis_angle_sin(kin, i, j);
        dist.mutable_data()[6 * i + j] = axis_distance(kin, i, j);
      }
    return py::make_tuple(s, dist);
  }, py::arg("H"), py::arg("P"));

  m.def("ur_models", [] {
    py::list names;
    for (const auto& model : robots::ur_models) names.append(std::string(model.name));
    return names;
  });

  m.def("ur_model", [](const std::string& name) {
    const robots::URDH* dh = robots::find_ur(name);
    if (!dh) throw py::value_error("unknown UR model '" + name + "'");
    py::dict lengths;
    for (auto [key, value] : {std::pair{"d1", dh->d1}, {"a2", dh->a2}, {"a3", dh->a3},
                              {"d4", dh->d4}, {"d5", dh->d5}, {"d6", dh->d6}})
      lengths[key] = value;
    return py::make_tuple(to_numpy(robots::ur_kin<double>(*dh)), lengths);
  }, py::arg("name"));

  for_each_family([&](auto family) {
    using F = decltype(family);
    const std::string exact = std::string(F::name) + "_exact", near = std::string(F::name) + "_near";
    py::class_<ExactSolver<F>>(m, exact.c_str())
        .def("ik_one", &ExactSolver<F>::ik_one, py::arg("R"), py::arg("p"), py::arg("branch") = -1)
        .def("ik_one_locked", &ExactSolver<F>::ik_one_locked, py::arg("R"), py::arg("p"),
             py::arg("joint"), py::arg("angle"), py::arg("reversed"), py::arg("moved") = py::none())
        .def("fast_ik", &bind_fast_ik<ExactSolver<F>>, py::arg("robot"), py::arg("result_type"))
        .def("ik", &ExactSolver<F>::ik, py::arg("R"), py::arg("p"), py::arg("valid") = py::none(),
             py::arg("threads") = 1, py::arg("branch") = -1);
    py::class_<NearSolver<F>>(m, near.c_str())
        .def("ik_one", &NearSolver<F>::ik_one, py::arg("R"), py::arg("p"), py::arg("branch") = -1)
        .def("fast_ik", &bind_fast_ik<NearSolver<F>>, py::arg("robot"), py::arg("result_type"))
        .def("ik", &NearSolver<F>::ik, py::arg("R"), py::arg("p"), py::arg("valid") = py::none(),
             py::arg("threads") = 1, py::arg("branch") = -1)
        .def("ik_refined", &NearSolver<F>::ik_refined, py::arg("R"), py::arg("p"),
             py::arg("valid") = py::none(), py::arg("threads") = 1, py::arg("branch") = -1);
  });

  bind_seven_dof(m);  // bindings/seven_dof.hpp
}
