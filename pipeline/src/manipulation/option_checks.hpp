#pragma once
// The checks the pick and place sessions' validate() share: each returns false and says
// which option is out of range ("motion.hold_s must be >= 0 (got -1)").
#include <cmath>
#include <sstream>
#include <string>

#include "activemap/hw/grasp/grasp_planner.hpp"
#include "activemap/hw/manipulator.hpp"

namespace activemap::pipeline::manipulation {

inline bool fail(std::string* why, const std::string& name, const char* rule, double value) {
  if (why) {
    std::ostringstream s;
    s << name << " must be " << rule << " (got " << value << ")";
    *why = s.str();
  }
  return false;
}

inline bool positive(double v, const std::string& name, std::string* why) {
  return std::isfinite(v) && v > 0.0 ? true : fail(why, name, "> 0", v);
}

inline bool non_negative(double v, const std::string& name, std::string* why) {
  return std::isfinite(v) && v >= 0.0 ? true : fail(why, name, ">= 0", v);
}

inline bool valid_motion(const hw::GraspMotion& m, const std::string& prefix, std::string* why) {
  return positive(m.approach_speed_mps, prefix + ".approach_speed_mps", why) &&
         non_negative(m.close_s, prefix + ".close_s", why) && non_negative(m.hold_s, prefix + ".hold_s", why) &&
         non_negative(m.min_lift_m, prefix + ".min_lift_m", why);
}

inline bool valid_planner(const hw::grasp::GraspPlannerOptions& p, std::string* why) {
  return positive(p.pregrasp_m, "planner.pregrasp_m", why) && positive(p.lift_m, "planner.lift_m", why) &&
         non_negative(p.min_margin_m, "planner.min_margin_m", why) &&
         positive(p.straight_step_m, "planner.straight_step_m", why) &&
         non_negative(p.ik_restarts, "planner.ik_restarts", why) &&
         positive(p.ik_position_tolerance_m, "planner.ik_position_tolerance_m", why) &&
         positive(p.ik_orientation_tolerance_rad, "planner.ik_orientation_tolerance_rad", why);
}

}  // namespace activemap::pipeline::manipulation
