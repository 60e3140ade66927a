/// Classic Denavit-Hartenberg parameters to product-of-exponentials kinematics.
#pragma once

#include "geoik/kinematics.hpp"

namespace geoik {

/// Converts classic (distal) DH parameters, the convention Universal Robots publishes, to POE.
/// DH link i: T_{i-1,i} = Rz(theta_i + q_i) Tz(d_i) Tx(a_i) Rx(alpha_i). Joint i turns about
/// z_{i-1}, so h_i is z of DH frame i-1 and its POE origin is DH origin i-1:
///   h_i = R_{0,i-1} e_z,   p_{i-1,i} = DH origin i-2 -> i-1,   p_6T = DH origin 5 -> 6,
/// with R_{0,i} = prod_j Rz(theta_j) Rx(alpha_j) at q = 0, so p_01 = 0 and the tool frame T is
/// DH frame 6 (on a UR, the flange). theta holds the DH joint offsets (zero on a UR).
/// Angles in rad, lengths in metres.
template <typename T>
Kinematics<T> dh_to_kin(const Vec6<T>& alpha, const Vec6<T>& a, const Vec6<T>& d,
                        const Vec6<T>& theta = Vec6<T>::Zero()) {
  using std::cos;
  using std::sin;
  Kinematics<T> kin;
  Mat3<T> R = Mat3<T>::Identity();  // orientation of DH frame i-1
  for (int i = 0; i < 6; ++i) {
    const T ct = cos(theta[i]), st = sin(theta[i]);
    kin.H.col(i) = R.col(2);
    kin.P.col(i + 1) = R * Vec3<T>(a[i] * ct, a[i] * st, d[i]);
    R = R * rot_cs<T>(Vec3<T>::UnitZ(), ct, st) * rot<T>(Vec3<T>::UnitX(), alpha[i]);
  }
  kin.R_6T = R;
  return kin;
}

}  // namespace geoik
