#pragma once
// A test double of our own hw::Manipulator (no physics): it records every call and reports
// every grasp as held, except for the map ids told to slip (not held, 1 cm up) or to be
// refused (not executed); a call can be made to fail. Its clock advances by the durations
// it is given. For the pick and place sessions' planning, order and map updates alone.
#include <set>
#include <string>
#include <vector>

#include "activemap/hw/manipulator.hpp"

namespace activemap::test {

struct ManipulatorCall {
  std::string what;  // grasp, move_hand, move_to, raise_hand, open_gripper, put_away, wait
  int map_id = -1;   // grasp: the target's map id
  double value = 0;  // move_hand: poses; open_gripper, wait: s; raise_hand: m; move_to, grasp: speed
};

class RecordingManipulator final : public hw::Manipulator {
 public:
  std::set<int> slips;      // map ids whose grasps do not hold
  std::set<int> refuses;    // map ids whose grasps are not executed
  std::string fail_on;      // a call that fails (e.g. "put_away")
  std::vector<ManipulatorCall> calls;

  Result<hw::GraspReport> grasp(const slam::MapObject& target, const hw::PlannedGrasp& grasp,
                                const hw::GraspMotion& motion) override {
    calls.push_back({"grasp", target.id, motion.approach_speed_mps});
    if (grasp.q_grasp.size() == 0) return Status::bad_input("grasp without joints");
    if (refuses.count(target.id)) return Status::failure("refused " + std::to_string(target.id));
    clock_s_ += motion.close_s + motion.hold_s;
    hw::GraspReport r;
    r.held = !slips.count(target.id);
    r.between_fingers = r.held;
    r.lift_m = r.held ? 0.10 : 0.01;
    if (!r.held) r.why = "slipped " + std::to_string(target.id);
    return r;
  }
  Status move_hand(const std::vector<slam::Isometry3>& T_world_ee, double) override {
    return record({"move_hand", -1, static_cast<double>(T_world_ee.size())});
  }
  Status move_to(const hw::arm::JointVector&, double speed_mps) override { return record({"move_to", -1, speed_mps}); }
  Status raise_hand(double height_m, double) override { return record({"raise_hand", -1, height_m}); }
  Status open_gripper(double duration_s) override {
    clock_s_ += duration_s;
    return record({"open_gripper", -1, duration_s});
  }
  Status put_away() override { return record({"put_away", -1, 0.0}); }
  Status wait(double duration_s) override {
    clock_s_ += duration_s;
    return record({"wait", -1, duration_s});
  }
  double time_s() const override { return clock_s_; }
  hw::ArmReading reading() const override { return {}; }  // no arm: nothing to read back

  // The map ids of the grasp calls, in order.
  std::vector<int> grasped_ids() const {
    std::vector<int> ids;
    for (const auto& c : calls)
      if (c.what == "grasp") ids.push_back(c.map_id);
    return ids;
  }
  // The names of the calls, in order.
  std::vector<std::string> call_names() const {
    std::vector<std::string> names;
    for (const auto& c : calls) names.push_back(c.what);
    return names;
  }

 private:
  Status record(ManipulatorCall c) {
    calls.push_back(c);
    if (c.what == fail_on) return Status::failure(c.what + " failed");
    return {};
  }
  double clock_s_ = 0.0;
};

}  // namespace activemap::test
