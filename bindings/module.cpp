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

namespace py = pybind11;
using namespace geoik;

namespace {

using Array = py::array_t<double, py::array::c_style | py::array::forcecast>;
template <int R, int C> using RowMat = Eigen::Matrix<double, R, C, Eigen::RowMajor>;

void require_shape(const Array& a, std::initializer_list<py::ssize_t> shape, const char* name) {
  bool ok = a.ndim() == py::ssize_t(shape.size());
  int i = 0;
  for (py::ssize_t n : shape) {
    ok = ok && (n < 0 || a.shape(i) == n);  // n < 0: any length
    ++i;
  }
  if (!ok) throw py::value_error(std::string("_core: bad shape for `") + name + "`");
}

Vec3d vec3(const Array& a, const char* name) {
  require_shape(a, {3}, name);
  return Vec3d(a.data());
}

Kinematics<double> kinematics(const Array& H, const Array& P) {
  require_shape(H, {3, 6}, "H");
  require_shape(P, {3, 7}, "P");
  Kinematics<double> kin;
  kin.H = Eigen::Map<const RowMat<3, 6>>(H.data());
  kin.P = Eigen::Map<const RowMat<3, 7>>(P.data());
  return kin;
}

Kinematics<double> kinematics(const Array& H, const Array& P, const Array& R_6T) {
  require_shape(R_6T, {3, 3}, "R_6T");
  Kinematics<double> kin = kinematics(H, P);
  kin.R_6T = Eigen::Map<const RowMat<3, 3>>(R_6T.data());
  return kin;
}

py::tuple to_numpy(const Kinematics<double>& kin) {
  Array H({3, 6}), P({3, 7}), R({3, 3});
  Eigen::Map<RowMat<3, 6>>(H.mutable_data()) = kin.H;
  Eigen::Map<RowMat<3, 7>>(P.mutable_data()) = kin.P;
  Eigen::Map<RowMat<3, 3>>(R.mutable_data()) = kin.R_6T;
  return py::make_tuple(H, P, R);
}

Array roots(const SolutionSet<double, 2>& s) {
  Array theta(s.size());
  for (int i = 0; i < s.size(); ++i) theta.mutable_data()[i] = s[i];
  return theta;
}

/// FK of a stack of joint vectors: q (N, 6) -> R (N, 3, 3), p (N, 3).
py::tuple fwdkin_batch(const Kinematics<double>& kin, const Array& q) {
  require_shape(q, {-1, 6}, "q");
  const py::ssize_t n = q.shape(0);
  Array R({n, py::ssize_t(3), py::ssize_t(3)}), p({n, py::ssize_t(3)});
  const double* q_in = q.data();
  double* R_out = R.mutable_data();
  double* p_out = p.mutable_data();
  {
    py::gil_scoped_release release;
    for (py::ssize_t i = 0; i < n; ++i) {
      const Pose<double> X = fwdkin(kin, Vec6d(q_in + 6 * i));
      Eigen::Map<RowMat<3, 3>>(R_out + 9 * i) = X.R;
      Eigen::Map<Vec3d>(p_out + 3 * i) = X.p;
    }
  }
  return py::make_tuple(R, p);
}

/// max |M^T M - I| of one matrix; NaN if an entry is not finite (maxCoeff may skip NaNs).
double orthonormality_error(const Mat3d& M) {
  if (!M.allFinite()) return std::nan("");
  return (M.transpose() * M - Mat3d::Identity()).cwiseAbs().maxCoeff();
}

/// Runs solve_range(begin, end) over [0, n) on up to `threads` threads, each with at least
/// min_chunk items and every chunk but the last starting on a multiple of align. A thread
/// costs tens of microseconds to start, so small jobs stay on the caller's thread.
template <typename F>
void parallel_chunks(py::ssize_t n, int threads, py::ssize_t min_chunk, py::ssize_t align,
                     const F& solve_range) {
  const py::ssize_t k = std::max<py::ssize_t>(1, std::min<py::ssize_t>(threads, n / min_chunk));
  const auto cut = [&](py::ssize_t t) { return t == k ? n : n * t / k / align * align; };
  std::vector<std::thread> pool;
  for (py::ssize_t t = 1; t < k; ++t) pool.emplace_back(solve_range, cut(t), cut(t + 1));
  solve_range(0, cut(1));
  for (auto& th : pool) th.join();
}

/// A one-pose argument of the fast paths: R a float64 (3, 3) array and p a float64 (3,)
/// array, both finite, R a rotation within rotation_tol. False for anything else, which the
/// Python layer then checks and answers with a clear error.
bool one_pose(const py::handle& R_in, const py::handle& p_in, double rotation_tol, Mat3d& R_0T,
              Vec3d& p_0T) {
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

/// ik_one's answer for a pose that one_pose accepts: (Q (8, 6), is_ls (8,)) from
/// all(R, p, Q, is_ls), or for a branch in [0, 8) (q (6,), is_ls) from one(R, p, branch),
/// a pair (joints, flag); None for a pose one_pose does not take.
template <typename All, typename One>
py::object ik_one_answer(const py::handle& R_in, const py::handle& p_in, double rotation_tol,
                         int branch, const All& all, const One& one) {
  Mat3d R_0T;
  Vec3d p_0T;
  if (!one_pose(R_in, p_in, rotation_tol, R_0T, p_0T)) return py::none();
  if (branch >= 0) {
    const std::pair<Vec6d, bool> sol = one(R_0T, p_0T, branch);
    Array q(6);
    Eigen::Map<Vec6d>(q.mutable_data()) = sol.first;
    return py::make_tuple(q, py::bool_(sol.second));
  }
  Array Q({8, 6});
  py::array_t<bool> is_ls(8);
  all(R_0T, p_0T, Q.mutable_data(), is_ls.mutable_data());
  return py::make_tuple(Q, is_ls);
}

/// The pose-stack arguments of the ik methods, checked; mask holds valid's copy if given.
const bool* stack_arguments(const Array& R, const Array& p, const py::object& valid, int threads,
                            int branch,
                            py::array_t<bool, py::array::c_style | py::array::forcecast>& mask) {
  require_shape(R, {-1, 3, 3}, "R");
  require_shape(p, {-1, 3}, "p");
  if (R.shape(0) != p.shape(0)) throw py::value_error("_core: R and p differ in length");
  if (threads < 1) throw py::value_error("_core: threads must be at least 1");
  if (branch > 7) throw py::value_error("_core: branch must be in [0, 8)");
  if (valid.is_none()) return nullptr;
  mask = valid.cast<py::array_t<bool, py::array::c_style | py::array::forcecast>>();
  if (mask.ndim() != 1 || mask.shape(0) != R.shape(0))
    throw py::value_error("_core: valid must have shape (N,)");
  return mask.data();
}

/// A UR-form arm ready to solve stacks of poses: holds its geoik::URStackSolver.
struct StackSolver {
  URStackSolver<double> stack;
  double rotation_tol;

  /// The one-pose fast path: R a float64 (3, 3) array and p a float64 (3,) array, both
  /// finite, R a rotation within rotation_tol. Returns (Q (8, 6), is_ls (8,)), or for a
  /// branch in [0, 8) that solution alone, (q (6,), is_ls); None for anything else, which the
  /// Python layer then checks and answers with a clear error.
  py::object ik_one(const py::handle& R_in, const py::handle& p_in, int branch) const {
    const URSolver<double>& scalar = stack.scalar();
    return ik_one_answer(
        R_in, p_in, rotation_tol, branch,
        [&](const Mat3d& R, const Vec3d& p, double* Q, bool* is_ls) {
          const auto sol = scalar.solve(R, p);
          for (int j = 0; j < 8; ++j) {
            Eigen::Map<Vec6d>(Q + 6 * j) = sol[j];
            is_ls[j] = sol.is_ls[j];
          }
        },
        [&](const Mat3d& R, const Vec3d& p, int b) { return scalar.solve_branch(R, p, b); });
  }

  /// R (N, 3, 3), p (N, 3) -> Q (N, 8, 6), is_ls (N, 8); for a branch in [0, 8) only that
  /// solution, Q (N, 6), is_ls (N,). The GIL is released while solving.
  /// valid (N,) bool or None: poses with valid[i] false are not solved; their rows are NaN
  /// and flagged least-squares. Outputs are allocated once, inputs are read in place.
  py::tuple ik(const Array& R, const Array& p, const py::object& valid, int threads,
               int branch) const {
    py::array_t<bool, py::array::c_style | py::array::forcecast> mask;
    const bool* ok = stack_arguments(R, p, valid, threads, branch, mask);
    const py::ssize_t n = R.shape(0);
    const int rows = branch < 0 ? 8 : 1;  // solutions per pose
    Array Q = branch < 0 ? Array({n, py::ssize_t(8), py::ssize_t(6)}) : Array({n, py::ssize_t(6)});
    py::array_t<bool> is_ls = branch < 0 ? py::array_t<bool>({n, py::ssize_t(8)})
                                         : py::array_t<bool>(n);
    const double* R_in = R.data();
    const double* p_in = p.data();
    double* Q_out = Q.mutable_data();
    bool* ls_out = is_ls.mutable_data();
    // Poses [begin, end), begin a multiple of the SIMD width W: each thread writes only its
    // own rows. Every pose goes through the same path (SIMD block i / W, or the scalar tail
    // of the last block) whatever the thread count and the invalid poses around it, so
    // results do not depend on either: an invalid pose is replaced by the identity in a copy
    // of its block, and its rows are then overwritten with NaN, flagged least-squares.
    constexpr int W = URStackSolver<double>::W;
    const auto solve_range = [&](py::ssize_t begin, py::ssize_t end) {
      for (py::ssize_t i = begin; i < end; i += W) {
        const int m = int(std::min<py::ssize_t>(W, end - i));
        const bool all_ok = !ok || std::all_of(ok + i, ok + i + m, [](bool b) { return b; });
        const auto solve = [&](const double* R_b, const double* p_b) {
          if (branch < 0)
            stack.solve(m, R_b, p_b, Q_out + 48 * i, ls_out + 8 * i);
          else
            stack.solve_branch(m, R_b, p_b, branch, Q_out + 6 * i, ls_out + i);
        };
        if (all_ok) {
          solve(R_in + 9 * i, p_in + 3 * i);
          continue;
        }
        std::array<double, 9 * W> R_b;
        std::array<double, 3 * W> p_b{};
        for (int j = 0; j < m; ++j) {
          const bool good = ok[i + j];
          for (int k = 0; k < 9; ++k)  // identity: entries 0, 4, 8
            R_b[9 * j + k] = good ? R_in[9 * (i + j) + k] : double(k % 4 == 0);
          for (int k = 0; k < 3; ++k) p_b[3 * j + k] = good ? p_in[3 * (i + j) + k] : 0.0;
        }
        solve(R_b.data(), p_b.data());
        for (int j = 0; j < m; ++j)
          if (!ok[i + j]) {
            std::fill(Q_out + 6 * rows * (i + j), Q_out + 6 * rows * (i + j + 1), std::nan(""));
            std::fill(ls_out + rows * (i + j), ls_out + rows * (i + j + 1), true);
          }
      }
    };
    {
      py::gil_scoped_release release;
      parallel_chunks(n, threads, 4096, W, solve_range);
    }
    return py::make_tuple(Q, is_ls);
  }
};

/// A calibrated arm (CalibratedURSolver): the same ik and ik_one as StackSolver, and
/// ik_refined with the per-solution figures.
struct CalibratedSolver {
  CalibratedURSolver<double> solver;
  double rotation_tol;

  py::object ik_one(const py::handle& R_in, const py::handle& p_in, int branch) const {
    return ik_one_answer(
        R_in, p_in, rotation_tol, branch,
        [&](const Mat3d& R, const Vec3d& p, double* Q, bool* is_ls) {
          const auto sol = solver.solve(R, p);
          for (int j = 0; j < 8; ++j) {
            Eigen::Map<Vec6d>(Q + 6 * j) = sol.sol[j].q;
            is_ls[j] = sol.is_ls[j];
          }
        },
        [&](const Mat3d& R, const Vec3d& p, int b) {
          const auto one = solver.solve_branch(R, p, b);
          return std::pair<Vec6d, bool>{one.first.q, one.second};
        });
  }

  py::tuple ik(const Array& R, const Array& p, const py::object& valid, int threads,
               int branch) const {
    const py::tuple all = ik_refined(R, p, valid, threads, branch);
    return py::make_tuple(all[0], all[1]);
  }

  /// R (N, 3, 3), p (N, 3) -> Q (N, 8, 6), is_ls, position_error, orientation_error,
  /// iterations, converged (N, 8); for a branch in [0, 8) only that solution, (N, 6) and (N,).
  /// Invalid poses (valid[i] false) get NaN rows and errors, flagged, 0 iterations.
  py::tuple ik_refined(const Array& R, const Array& p, const py::object& valid, int threads,
                       int branch) const {
    py::array_t<bool, py::array::c_style | py::array::forcecast> mask;
    const bool* ok = stack_arguments(R, p, valid, threads, branch, mask);
    const py::ssize_t n = R.shape(0);
    const int rows = branch < 0 ? 8 : 1;
    const auto shape = [&](bool with_q) {
      std::vector<py::ssize_t> s{n};
      if (branch < 0) s.push_back(8);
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
        if (ok && !ok[i]) {
          for (int j = 0; j < rows; ++j) put(rows * i + j, none, true);
          continue;
        }
        const Mat3d R_0T = Eigen::Map<const RowMat<3, 3>>(R_in + 9 * i);
        const Vec3d p_0T(p_in + 3 * i);
        if (branch >= 0) {
          const auto one = solver.solve_branch(R_0T, p_0T, branch);
          put(i, one.first, one.second);
          continue;
        }
        const auto sol = solver.solve(R_0T, p_0T);
        for (int j = 0; j < 8; ++j) put(8 * i + j, sol.sol[j], sol.is_ls[j]);
      }
    };
    {
      py::gil_scoped_release release;
      parallel_chunks(n, threads, 16, 1, solve_range);  // ~10 us a pose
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

}  // namespace

PYBIND11_MODULE(_core, m) {
  m.doc() = "geoik compiled core (use the geoik package, which validates inputs).";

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
    return fwdkin_batch(kinematics(H, P, R_6T), q);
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
    {
      py::gil_scoped_release release;
      for (py::ssize_t i = 0; i < n; ++i) {
        const Mat3d R_0T = Eigen::Map<const RowMat<3, 3>>(R_in + 9 * i);
        const Vec3d p_0T(p_in + 3 * i);
        for (py::ssize_t j = 0; j < m; ++j) {
          const py::ssize_t k = i * m + j;
          const auto r = refine(kin, R_0T, p_0T, Vec6d(Q_in + 6 * k), tol_p, tol_R, max_it);
          Eigen::Map<Vec6d>(q_out + 6 * k) = r.q;
          pos_out[k] = r.position_error, ori_out[k] = r.orientation_error;
          conv_out[k] = r.converged, it_out[k] = r.iterations;
        }
      }
    }
    return py::make_tuple(Q_out, converged, iterations, pos, ori);
  }, py::arg("H"), py::arg("P"), py::arg("R_6T"), py::arg("R"), py::arg("p"), py::arg("Q"),
     py::arg("tol_p"), py::arg("tol_R"), py::arg("max_iterations"));

  m.def("to_ur_form", [](const Array& H, const Array& P, const Array& R_6T, double tol_angle,
                         double tol_length) {
    try {
      return to_numpy(to_ur_form(kinematics(H, P, R_6T), tol_angle, tol_length));
    } catch (const std::invalid_argument& e) {
      throw py::value_error(e.what());
    }
  }, py::arg("H"), py::arg("P"), py::arg("R_6T"), py::arg("tol_angle"), py::arg("tol_length"));

  m.def("nearest_ur_model", [](const Array& H, const Array& P, const Array& R_6T, double tol) {
    try {
      return to_numpy(nearest_ur_model(kinematics(H, P, R_6T), tol));
    } catch (const std::invalid_argument& e) {
      throw py::value_error(e.what());
    }
  }, py::arg("H"), py::arg("P"), py::arg("R_6T"), py::arg("tol"));

  m.def("compact", [](const Array& H, const Array& P, const Array& R_6T) {
    return to_numpy(compact(kinematics(H, P, R_6T)));
  }, py::arg("H"), py::arg("P"), py::arg("R_6T"));

  m.def("is_ur_form", [](const Array& H, const Array& P, const Array& R_6T, double tol_angle,
                         double tol_length) {
    return is_ur_form(kinematics(H, P, R_6T), tol_angle, tol_length);
  }, py::arg("H"), py::arg("P"), py::arg("R_6T"), py::arg("tol_angle"), py::arg("tol_length"));

  m.def("axis_relations", [](const Array& H, const Array& P) {
    // sin of the angle and distance between every pair of axes, (6, 6) each.
    const Kinematics<double> kin = kinematics(H, P);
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

  py::class_<StackSolver>(m, "URSolver")
      .def(py::init([](const Array& H, const Array& P, const Array& R_6T, double rotation_tol) {
             return StackSolver{URStackSolver<double>(kinematics(H, P, R_6T)), rotation_tol};
           }), py::arg("H"), py::arg("P"), py::arg("R_6T"), py::arg("rotation_tol"))
      .def("ik_one", &StackSolver::ik_one, py::arg("R"), py::arg("p"), py::arg("branch") = -1)
      .def("ik", &StackSolver::ik, py::arg("R"), py::arg("p"), py::arg("valid") = py::none(),
           py::arg("threads") = 1, py::arg("branch") = -1);

  py::class_<CalibratedSolver>(m, "CalibratedSolver")
      .def(py::init([](const Array& H, const Array& P, const Array& R_6T, const Array& H_n,
                       const Array& P_n, const Array& R_6T_n, double rotation_tol, double tol_p,
                       double tol_R, int max_iterations, int corrections, double singular_band,
                       double same_tol, double fold_nudge) {
             const CalibratedOptions<double> options{tol_p, tol_R, max_iterations, corrections,
                                                     singular_band, same_tol, fold_nudge};
             return CalibratedSolver{
                 CalibratedURSolver<double>(kinematics(H, P, R_6T), kinematics(H_n, P_n, R_6T_n),
                                            options),
                 rotation_tol};
           }), py::arg("H"), py::arg("P"), py::arg("R_6T"), py::arg("H_nominal"),
           py::arg("P_nominal"), py::arg("R_6T_nominal"), py::arg("rotation_tol"),
           py::arg("tol_p"), py::arg("tol_R"), py::arg("max_iterations"), py::arg("corrections"),
           py::arg("singular_band"), py::arg("same_tol"), py::arg("fold_nudge"))
      .def("ik_one", &CalibratedSolver::ik_one, py::arg("R"), py::arg("p"),
           py::arg("branch") = -1)
      .def("ik", &CalibratedSolver::ik, py::arg("R"), py::arg("p"),
           py::arg("valid") = py::none(), py::arg("threads") = 1, py::arg("branch") = -1)
      .def("ik_refined", &CalibratedSolver::ik_refined, py::arg("R"), py::arg("p"),
           py::arg("valid") = py::none(), py::arg("threads") = 1, py::arg("branch") = -1);
}
