// Explicit instantiation compiles every template for both scalars, used or not: a check of
// the compile alone (tests/cpp/CMakeLists.txt checks it without the sanitizers, -fsyntax-only).
#include <geoik/geoik.hpp>
#include <geoik/families/sew_search.hpp>
#include <geoik/quartic.hpp>
#include <geoik/sp5.hpp>
#include <geoik/sp6.hpp>

// This file names packet types itself: see detail/warnings_push.hpp.
#pragma GCC diagnostic ignored "-Wignored-attributes"

namespace geoik {
template struct Kinematics<float>;
template struct Kinematics<double>;
template Sp1Solution<float> sp1(const Vec3f&, const Vec3f&, const Vec3f&);
template Sp1Solution<double> sp1(const Vec3d&, const Vec3d&, const Vec3d&);
template SolutionSet<Eigen::Vector2f, 2> sp2(const Vec3f&, const Vec3f&, const Vec3f&,
                                             const Vec3f&);
template SolutionSet<Eigen::Vector2d, 2> sp2(const Vec3d&, const Vec3d&, const Vec3d&,
                                             const Vec3d&);
template SolutionSet<float, 2> sp3(const Vec3f&, const Vec3f&, const Vec3f&, float);
template SolutionSet<double, 2> sp3(const Vec3d&, const Vec3d&, const Vec3d&, double);
template SolutionSet<float, 2> sp4(const Vec3f&, const Vec3f&, const Vec3f&, float);
template SolutionSet<double, 2> sp4(const Vec3d&, const Vec3d&, const Vec3d&, double);
template SolutionSet<Vec3f, 4> sp5(const Vec3f&, const Vec3f&, const Vec3f&, const Vec3f&,
                                   const Vec3f&, const Vec3f&, const Vec3f&);
template SolutionSet<Vec3d, 4> sp5(const Vec3d&, const Vec3d&, const Vec3d&, const Vec3d&,
                                   const Vec3d&, const Vec3d&, const Vec3d&);
template SolutionSet<Vec2<float>, 4> sp6(const Mat34<float>&, const Mat34<float>&,
                                         const Mat34<float>&, float, float);
template SolutionSet<Vec2<double>, 4> sp6(const Mat34<double>&, const Mat34<double>&,
                                          const Mat34<double>&, double, double);
template SolutionSet<float, 4> quartic_real_roots(float, float, float, float, float, float);
template SolutionSet<double, 4> quartic_real_roots(double, double, double, double, double, double);
template Pose<float> fwdkin(const Kinematics<float>&, const Vec6f&);
template Pose<double> fwdkin(const Kinematics<double>&, const Vec6d&);
template SolutionSet<Vec6f, 8> ur_ik(const Kinematics<float>&, const Mat3f&, const Vec3f&);
template SolutionSet<Vec6d, 8> ur_ik(const Kinematics<double>&, const Mat3d&, const Vec3d&);
template class URSolver<float>;
template class URSolver<double>;
template struct Kinematics<float, 7>;
template struct Kinematics<double, 7>;
template Pose<double> fwdkin(const Kinematics<double, 7>&, const VecN<double, 7>&);
template Refinement<float> refine(const Kinematics<float>&, const Mat3f&, const Vec3f&,
                                  const Vec6f&, float, float, int, float);
template Refinement<double> refine(const Kinematics<double>&, const Mat3d&, const Vec3d&,
                                   const Vec6d&, double, double, int, double);
template class NearFamilySolver<URFamily, float>;
template class NearFamilySolver<URFamily, double>;
template class SphericalTwoIntersectingSolver<float>;
template class SphericalTwoIntersectingSolver<double>;
template class SewPoints<float>;
template class SewPoints<double>;
// SewSearch: double only (its tolerances are double's), compiled by test_sew_search.cpp.
template struct EndLock<float>;
template struct EndLock<double>;
template class NearFamilySolver<SphericalTwoIntersectingFamily, double>;
template Formed<float, 6> URFamily::form(const Kinematics<float>&, double);
template Formed<double, 6> URFamily::form(const Kinematics<double>&, double);
template Kinematics<float> URFamily::nearest(const Kinematics<float>&);
template Kinematics<double> URFamily::nearest(const Kinematics<double>&);
template Kinematics<double> compact(const Kinematics<double>&);
template Kinematics<float> dh_to_kin(const Vec6f&, const Vec6f&, const Vec6f&, const Vec6f&);
template Kinematics<double> dh_to_kin(const Vec6d&, const Vec6d&, const Vec6d&, const Vec6d&);
template Eigen::Array<float, 32, 1> atan2_array(const Eigen::Array<float, 32, 1>&,
                                                const Eigen::Array<float, 32, 1>&);
template Eigen::Array<double, 32, 1> atan2_array(const Eigen::Array<double, 32, 1>&,
                                                 const Eigen::Array<double, 32, 1>&);
}  // namespace geoik
