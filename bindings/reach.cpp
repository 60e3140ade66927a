/// geoik._core's reachability kernels (geoik.reach): per pose, how many of its IK solutions
/// lie within the joint limits, their best manipulability and their best joint-limit margin.
/// NumPy would hold 8 solutions x 6 joints per pose and a Jacobian per solution; at 40
/// million poses a map that is gigabytes of temporaries, so the per-solution work runs here,
/// after the family's own solver, with the GIL released.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <thread>
#include <vector>

#include <geoik/geoik.hpp>

#include "arrays.hpp"
#include "family_stacks.hpp"

#include "geoik/detail/warnings_push.hpp"  // packet types as template arguments

namespace py = pybind11;
using namespace geoik;

namespace {

using geoik_bindings::Array;
using geoik_bindings::kinematics;
using geoik_bindings::RowMat;
using geoik_bindings::with_family;
using Flags = py::array_t<bool, py::array::c_style | py::array::forcecast>;
constexpr double two_pi = 2 * 3.14159265358979323846, inv_two_pi = 1 / two_pi;

void require(bool ok, const char* what) {
  if (!ok) throw py::value_error(std::string("_core: bad shape for `") + what + "`");
}

/// |det J| per lane for a Jacobian of columns [v_i; h_i], by the Laplace expansion along
/// its top three rows: det J = sum over the 20 column triples S of
/// (-1)^(1 + sum S) det[v_S] det[h_(not S)], each 3x3 determinant a triple product. No
/// division or pivot: a pivoted elimination per lane spent most of its time in six divides
/// and 140 selects, and was 40% of a map's time.
template <typename Pk>
Pk det6(const lanes::V3<typename Pk::Scalar, typename Pk::Packet> (&v)[6],
        const lanes::V3<typename Pk::Scalar, typename Pk::Packet> (&h)[6]) {
  using V = lanes::V3<typename Pk::Scalar, typename Pk::Packet>;
  V vx[6][6], hx[6][6];  // pairwise cross products, j < k
  for (int j = 0; j < 6; ++j)
    for (int k = j + 1; k < 6; ++k) vx[j][k] = cross(v[j], v[k]), hx[j][k] = cross(h[j], h[k]);
  Pk det = Pk::all(0.0);
  for (int i = 0; i < 6; ++i)
    for (int j = i + 1; j < 6; ++j)
      for (int k = j + 1; k < 6; ++k) {
        int rest[3], n = 0;
        for (int c = 0; c < 6; ++c)
          if (c != i && c != j && c != k) rest[n++] = c;
        const Pk term = dot(v[i], vx[j][k]) * dot(h[rest[0]], hx[rest[1]][rest[2]]);
        det = (i + j + k) % 2 ? det + term : det - term;
      }
  return det;
}

/// Solutions queued for their |det J|, taken W at a time on SIMD lanes in scalar T: frames
/// (lanes::frames), J's columns [h_i x (p_0T - o_i); h_i], det6. Only solutions that count
/// are queued, packed densely, so no lane is spent on a solution outside the limits. Lanes
/// never mix, so a solution's value does not depend on its neighbours in the queue.
template <typename T> struct DetQueue {
  using Pk = lanes::Pack<T>;
  static constexpr int W = Pk::size;
  const Kinematics<T>& kin;
  alignas(64) T q[6][W];
  int owner[W];
  int n = 0;

  template <typename Put> void push(const double* q6, int who, const Put& put) {
    for (int k = 0; k < 6; ++k) q[k][n] = T(q6[k]);
    owner[n++] = who;
    if (n == W) flush(put);
  }

  template <typename Put> void flush(const Put& put) {
    if (n == 0) return;
    for (int k = 0; k < 6; ++k)
      for (int l = n; l < W; ++l) q[k][l] = T(0);
    lanes::Joints<T, typename Pk::Packet> x;
    for (int k = 0; k < 6; ++k) x[k] = Pk::load(q[k]);
    const auto f = lanes::frames(kin, x);
    lanes::V3<T, typename Pk::Packet> v[6];
    for (int k = 0; k < 6; ++k) v[k] = cross(f.h[k], f.tool.p - f.o[k]);
    alignas(64) T det[W];
    abs(det6<Pk>(v, f.h)).store(det);
    for (int l = 0; l < n; ++l) put(owner[l], det[l]);
    n = 0;
  }
};

/// What a pose's solutions give: in-limit solutions, their best |det J| and best margin.
struct Score {
  int count = 0;
  double manipulability = 0, margin = -std::numeric_limits<double>::infinity();
};

/// Scores IK solutions on kin within the limits. A solution counts when it is exact, finite
/// and some 2pi shift of each joint fits its limits (1e-12 rad of slack, as
/// geoik.limits.shift_range). Its margin is the least, over the joints, of the distance to
/// the nearer limit with each joint's shift taken nearest the middle of its range (inf for a
/// joint unbounded on a side); manipulability is |det J|, Robot.manipulability.
struct Scorer {
  Kinematics<double> kin;
  Kinematics<float> kin_f;
  double lo[6], hi[6];

  /// Whether solution q (6,) counts, and its margin if with_margin.
  template <bool with_margin> bool fits(const double* q6, double& margin) const {
    margin = std::numeric_limits<double>::infinity();
    for (int k = 0; k < 6; ++k) {
      const double q = q6[k];
      if (!with_margin && q >= lo[k] && q <= hi[k]) continue;  // shift 0 fits: no floor, ceil
      const double k_lo = std::ceil((lo[k] - q) * inv_two_pi - 1e-12);
      const double k_hi = std::floor((hi[k] - q) * inv_two_pi + 1e-12);
      if (!(k_lo <= k_hi)) return false;  // false for NaN too
      if (!with_margin || std::isinf(lo[k]) || std::isinf(hi[k])) continue;
      const double mid = 0.5 * (lo[k] + hi[k]);
      const double shift = std::clamp(std::round((mid - q) * inv_two_pi), k_lo, k_hi);
      const double x = q + two_pi * shift;
      margin = std::min(margin, std::max(0.0, std::min(x - lo[k], hi[k] - x)));
    }
    return true;
  }

  /// One pose's M solutions (Q row-major (M, 6), is_ls (M,)), in double.
  Score operator()(const double* Q, const bool* is_ls, int M) const {
    Score s;
    DetQueue<double> dets{kin};
    const auto put = [&](int, double d) { s.manipulability = std::max(s.manipulability, d); };
    for (int j = 0; j < M; ++j) {
      double margin;
      if (is_ls[j] || !fits<true>(Q + 6 * j, margin)) continue;
      ++s.count;
      s.margin = std::max(s.margin, margin);
      dets.push(Q + 6 * j, j, put);
    }
    dets.flush(put);
    return s;
  }

  /// A voxel's K poses of M solutions each (Q (K, M, 6), is_ls (K, M)): count (K,) and the
  /// best |det J| (K,) taken in float (the map stores float32; twice the lanes of double).
  void voxel(const double* Q, const bool* is_ls, int K, int M, std::uint8_t* count,
             float* manip) const {
    DetQueue<float> dets{kin_f};
    const auto put = [&](int i, float d) { manip[i] = std::max(manip[i], d); };
    for (int i = 0; i < K; ++i) {
      count[i] = 0, manip[i] = 0.0f;
      for (int j = 0; j < M; ++j) {
        const double* q = Q + 6 * (i * M + j);
        double unused;
        if (is_ls[i * M + j] || !fits<false>(q, unused)) continue;
        ++count[i];
        dets.push(q, i, put);
      }
    }
    dets.flush(put);
  }
};

Scorer scorer(const Kinematics<double>& kin, const Array& limits) {
  require(limits.ndim() == 2 && limits.shape(0) == 6 && limits.shape(1) == 2, "limits");
  Scorer s{kin, {}, {}, {}};
  s.kin_f.H = kin.H.cast<float>(), s.kin_f.P = kin.P.cast<float>();
  s.kin_f.R_6T = kin.R_6T.cast<float>();
  for (int k = 0; k < 6; ++k) s.lo[k] = limits.at(k, 0), s.hi[k] = limits.at(k, 1);
  return s;
}

/// f(begin, end) over [0, n) on up to `threads` threads of at least min_chunk items each.
/// Each item's answer depends on that item alone, so any split gives the same bits.
template <typename F> void parallel(py::ssize_t n, int threads, py::ssize_t min_chunk, const F& f) {
  const py::ssize_t k = std::max<py::ssize_t>(1, std::min<py::ssize_t>(threads, n / min_chunk));
  std::vector<std::thread> pool;
  for (py::ssize_t t = 1; t < k; ++t) pool.emplace_back(f, n * t / k, n * (t + 1) / k);
  f(py::ssize_t(0), n / k);
  for (auto& th : pool) th.join();
}

/// The reachability map's kernel: every voxel centre (n, 3) with every orientation (K, 3, 3)
/// of the set, solved by the exact family solver of kin (in the family's form, as
/// Robot.kin), scored within the limits. Returns count (n, K) uint8 and manipulability
/// (n, K) float32 (0 where no solution counts).
py::tuple reach_grid(const std::string& family, const Array& H, const Array& P, const Array& R_6T,
                     const Array& limits, const Array& centres, const Array& orientations,
                     int threads) {
  if (threads < 1) throw py::value_error("_core: threads must be at least 1");
  const Kinematics<double> kin = kinematics(H, P, R_6T);
  const Scorer score = scorer(kin, limits);
  require(centres.ndim() == 2 && centres.shape(1) == 3, "centres");
  require(orientations.ndim() == 3 && orientations.shape(1) == 3 && orientations.shape(2) == 3,
          "orientations");
  const py::ssize_t n = centres.shape(0), K = orientations.shape(0);
  py::array_t<std::uint8_t> count({n, K});
  py::array_t<float> manip({n, K});
  const double *c_in = centres.data(), *R_in = orientations.data();
  std::uint8_t* count_out = count.mutable_data();
  float* manip_out = manip.mutable_data();
  with_family(family, [&](auto fam) {
    using F = decltype(fam);
    constexpr int M = F::max_solutions;
    typename F::template Solver<double> solver = [&] {
      try {
        return F::solver(kin);
      } catch (const std::invalid_argument& e) {
        throw py::value_error(e.what());
      }
    }();
    py::gil_scoped_release release;
    parallel(n, threads, 64, [&](py::ssize_t begin, py::ssize_t end) {
      std::vector<double> p(3 * K), Q(K * M * 6);
      std::vector<char> ls(K * M);
      for (py::ssize_t i = begin; i < end; ++i) {
        for (py::ssize_t k = 0; k < K; ++k) std::copy(c_in + 3 * i, c_in + 3 * i + 3, &p[3 * k]);
        lanes::solve_poses(solver, K, R_in, p.data(), -1, Q.data(),
                           reinterpret_cast<bool*>(ls.data()));
        score.voxel(Q.data(), reinterpret_cast<const bool*>(ls.data()), int(K), M,
                    count_out + i * K, manip_out + i * K);
      }
    });
  });
  return py::make_tuple(count, manip);
}

/// Scores solutions already solved (any arm, exact or near: Robot.ik's answer), Q (n, M, 6)
/// and is_ls (n, M): count (n,) uint8, manipulability (n,) and margin (n,) float64 (margin
/// -inf where no solution counts).
py::tuple reach_score(const Array& Q, const Flags& is_ls, const Array& H, const Array& P,
                      const Array& R_6T, const Array& limits, int threads) {
  if (threads < 1) throw py::value_error("_core: threads must be at least 1");
  const Scorer score = scorer(kinematics(H, P, R_6T), limits);
  require(Q.ndim() == 3 && Q.shape(2) == 6 && Q.shape(1) <= 16, "Q");
  require(is_ls.ndim() == 2 && is_ls.shape(0) == Q.shape(0) && is_ls.shape(1) == Q.shape(1),
          "is_ls");
  const py::ssize_t n = Q.shape(0);
  const int M = int(Q.shape(1));
  py::array_t<std::uint8_t> count(n);
  Array manip(n), margin(n);
  const double* q_in = Q.data();
  const bool* ls_in = is_ls.data();
  std::uint8_t* count_out = count.mutable_data();
  double *manip_out = manip.mutable_data(), *margin_out = margin.mutable_data();
  {
    py::gil_scoped_release release;
    parallel(n, threads, 1024, [&](py::ssize_t begin, py::ssize_t end) {
      for (py::ssize_t i = begin; i < end; ++i) {
        const Score s = score(q_in + i * M * 6, ls_in + i * M, M);
        count_out[i] = std::uint8_t(s.count);
        manip_out[i] = s.manipulability;
        margin_out[i] = s.margin;
      }
    });
  }
  return py::make_tuple(count, manip, margin);
}

}  // namespace

void bind_reach(py::module_& m) {
  m.def("reach_grid", &reach_grid, py::arg("family"), py::arg("H"), py::arg("P"),
        py::arg("R_6T"), py::arg("limits"), py::arg("centres"), py::arg("orientations"),
        py::arg("threads") = 1);
  m.def("reach_score", &reach_score, py::arg("Q"), py::arg("is_ls"), py::arg("H"), py::arg("P"),
        py::arg("R_6T"), py::arg("limits"), py::arg("threads") = 1);
}

#include "geoik/detail/warnings_pop.hpp"
