/// Robot presets: the Universal Robots arms, from UR's published DH parameters, and the
/// Franka Panda (a 7-joint arm for the 7R searches), from Franka's.
#pragma once

#include <array>
#include <string_view>

#include "geoik/kinematics.hpp"

namespace geoik::robots {

/// The six nonzero classic DH lengths of a UR arm (metres). For every model
/// alpha = [pi/2, 0, 0, pi/2, -pi/2, 0], theta offsets = 0, a1 = a4 = a5 = a6 = 0,
/// d2 = d3 = 0. Source: Universal Robots, "DH Parameters for calculations of kinematics and
/// dynamics" (universal-robots.com, the table per model). UR7e and UR12e are the UR5e and UR10e arms.
struct URDH {
  std::string_view name;
  double d1, a2, a3, d4, d5, d6;
};

inline constexpr std::array<URDH, 11> ur_models = {{
    {"ur3", 0.1519, -0.24365, -0.21325, 0.11235, 0.08535, 0.0819},
    {"ur5", 0.089159, -0.425, -0.39225, 0.10915, 0.09465, 0.0823},
    {"ur10", 0.1273, -0.612, -0.5723, 0.163941, 0.1157, 0.0922},
    {"ur3e", 0.15185, -0.24355, -0.2132, 0.13105, 0.08535, 0.0921},
    {"ur5e", 0.1625, -0.425, -0.3922, 0.1333, 0.0997, 0.0996},
    {"ur7e", 0.1625, -0.425, -0.3922, 0.1333, 0.0997, 0.0996},
    {"ur10e", 0.1807, -0.6127, -0.57155, 0.17415, 0.11985, 0.11655},
    {"ur12e", 0.1807, -0.6127, -0.57155, 0.17415, 0.11985, 0.11655},
    {"ur16e", 0.1807, -0.4784, -0.36, 0.17415, 0.11985, 0.11655},
    {"ur20", 0.2363, -0.8620, -0.7287, 0.2010, 0.1593, 0.1543},
    {"ur30", 0.2363, -0.6370, -0.5037, 0.2010, 0.1593, 0.1543},
}};

/// The UR-form POE kinematics of a UR arm, written out exactly (no cos(pi/2) rounding):
/// what dh_to_kin followed by URFamily::form gives for UR's DH. Base = UR's "Base" frame, tool =
/// the flange (DH frame 6, ROS tool0):
///   H = [ez, -ey, -ey, -ey, -ez, -ey],
///   P = [d1 ez, 0, a2 ex, a3 ex, -d4 ey - d5 ez, 0, -d6 ey],   R_6T = R(ex, pi/2).
template <typename T> Kinematics<T> ur_kin(const URDH& dh) {
  Kinematics<T> kin;
  kin.H << 0, 0, 0, 0, 0, 0,
           0, -1, -1, -1, 0, -1,
           1, 0, 0, 0, -1, 0;
  kin.P.setZero();
  kin.P(2, 0) = T(dh.d1);
  kin.P(0, 2) = T(dh.a2);
  kin.P(0, 3) = T(dh.a3);
  kin.P(1, 4) = -T(dh.d4);
  kin.P(2, 4) = -T(dh.d5);
  kin.P(1, 6) = -T(dh.d6);
  kin.R_6T << 1, 0, 0,
              0, 0, -1,
              0, 1, 0;
  return kin;
}

/// Looks a model up by name ("ur5e"); nullptr if there is none.
inline const URDH* find_ur(std::string_view name) {
  for (const URDH& m : ur_models)
    if (m.name == name) return &m;
  return nullptr;
}

template <typename T> Kinematics<T> ur3() { return ur_kin<T>(ur_models[0]); }
template <typename T> Kinematics<T> ur5() { return ur_kin<T>(ur_models[1]); }
template <typename T> Kinematics<T> ur10() { return ur_kin<T>(ur_models[2]); }
template <typename T> Kinematics<T> ur3e() { return ur_kin<T>(ur_models[3]); }
template <typename T> Kinematics<T> ur5e() { return ur_kin<T>(ur_models[4]); }
template <typename T> Kinematics<T> ur7e() { return ur_kin<T>(ur_models[5]); }
template <typename T> Kinematics<T> ur10e() { return ur_kin<T>(ur_models[6]); }
template <typename T> Kinematics<T> ur12e() { return ur_kin<T>(ur_models[7]); }
template <typename T> Kinematics<T> ur16e() { return ur_kin<T>(ur_models[8]); }
template <typename T> Kinematics<T> ur20() { return ur_kin<T>(ur_models[9]); }
template <typename T> Kinematics<T> ur30() { return ur_kin<T>(ur_models[10]); }

/// The Franka Panda (FER) at q = 0, written out exactly from Franka's modified DH table (a4 =
/// 0.0825, a5 = -0.0825, d1 = 0.333, d3 = 0.316, d5 = 0.384, a7 = 0.088, flange d = 0.107;
/// the frames of python/geoik/data/urdf7/franka_panda.urdf, from franka_description):
///   H = [ez, ey, ez, -ey, ez, -ey, -ez],
///   P = [0.333 ez, 0, 0.316 ez, 0.0825 ex, -0.0825 ex + 0.384 ez, 0, 0.088 ex, -0.107 ez],
///   R_7T = diag(1, -1, -1).
template <typename T> Kinematics<T, 7> franka_panda() {
  Kinematics<T, 7> k;
  k.H << 0, 0, 0, 0, 0, 0, 0,
         0, 1, 0, -1, 0, -1, 0,
         1, 0, 1, 0, 1, 0, -1;
  k.P << 0, 0, 0, T(0.0825), T(-0.0825), 0, T(0.088), 0,
         0, 0, 0, 0, 0, 0, 0, 0,
         T(0.333), 0, T(0.316), 0, T(0.384), 0, 0, T(-0.107);
  k.R_6T << 1, 0, 0, 0, -1, 0, 0, 0, -1;
  return k;
}

}  // namespace geoik::robots
