/// geoik: closed-form robot inverse kinematics by IK-Geo subproblem decomposition.
#pragma once

#include "geoik/types.hpp"
#include "geoik/solution_set.hpp"
#include "geoik/rot.hpp"
#include "geoik/cos_sin.hpp"
#include "geoik/atan2.hpp"
#include "geoik/sp1.hpp"
#include "geoik/sp2.hpp"
#include "geoik/sp3.hpp"
#include "geoik/sp4.hpp"
#include "geoik/kinematics.hpp"
#include "geoik/dh_to_kin.hpp"
#include "geoik/axes.hpp"
#include "geoik/ur_form.hpp"
#include "geoik/ur_ik.hpp"
#include "geoik/presets.hpp"
