// A whole exploration through the pipeline's public API: once with the simulated arm and the
// simulator's evaluation, once through an hw::Arm that is not hw::SimArm (it forwards motion
// to the simulator and nothing else) and without any evaluation. Both complete with a map,
// and they are the same run: the session neither needs the simulator's arm nor steers by
// the truth.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "activemap/pipeline/default_assets.hpp"
#include "activemap/pipeline/exploration_session.hpp"
#include "activemap/pipeline/sim/simulated_rig.hpp"
#include "counting_source.hpp"

namespace activemap::pipeline {
namespace {

// An arm known only through hw::Arm: what a real driver offers.
class ForwardingArm final : public hw::Arm {
 public:
  explicit ForwardingArm(hw::Arm& inner) : inner_(inner) {}
  const hw::arm::ArmModel& model() const override { return inner_.model(); }
  hw::ArmSample read() override {
    ++reads;
    return inner_.read();
  }
  hw::ExecuteResult execute(const hw::arm::JointPath& path, const hw::ArmSampleCallback& on_sample,
                            double frame_period_s) override {
    ++paths;
    return inner_.execute(path, on_sample, frame_period_s);
  }
  double joint_sigma_rad() const override { return inner_.joint_sigma_rad(); }
  int reads = 0, paths = 0;

 private:
  hw::Arm& inner_;
};

const char* kScene = ACTIVEMAP_SOURCE_DIR "/assets/scenes/paper/scene1.yaml";

ExplorationOptions two_steps() {
  ExplorationOptions o;
  o.strategy = "object";
  o.steps = 2;
  o.seed = 3;
  return o;
}

sim::SimulatedRigOptions rig_options() {
  sim::SimulatedRigOptions r;
  r.arm_seed = 3;
  return r;
}

TEST(ExplorationSession, RunsThroughAnArmThatIsNotTheSimulatorsAndWithoutTruthTheSameAsWithThem) {
  auto rig_a = sim::SimulatedRig::open(kScene, rig_options());
  ASSERT_TRUE(rig_a) << rig_a.why();
  sim::SimulatedRig& a = **rig_a;
  ExplorationSession with_truth(a.camera(), a.arm(), a.detections(), *default_shape_table(), a.workspace(),
                                two_steps(), &a.evaluation());
  std::vector<std::string> lines;
  with_truth.set_progress([&](const std::string& l) { lines.push_back(l); });
  int steps = 0;
  while (with_truth.step()) ++steps;
  EXPECT_TRUE(with_truth.done());
  const ExploreResult ra = with_truth.take_result();

  auto rig_b = sim::SimulatedRig::open(kScene, rig_options());
  ASSERT_TRUE(rig_b) << rig_b.why();
  sim::SimulatedRig& b = **rig_b;
  ForwardingArm arm(b.arm());
  ExplorationSession blind(b.camera(), arm, b.detections(), *default_shape_table(), b.workspace(), two_steps());
  const ExploreResult rb = blind.run();

  // Completes with a map.
  EXPECT_GE(steps, 4);
  ASSERT_GE(ra.views.size(), 4u);
  EXPECT_FALSE(ra.map.objects.empty());
  EXPECT_EQ(lines.size(), ra.views.size());
  EXPECT_GT(arm.paths, 0);
  EXPECT_GT(arm.reads, 0);
  // The truth was only looked at.
  EXPECT_FALSE(ra.truth.empty());
  EXPECT_TRUE(rb.truth.empty());
  ASSERT_TRUE(ra.views[0].T_true);
  EXPECT_FALSE(rb.views[0].T_true);
  const auto metrics = a.evaluation().score(ra.map);
  ASSERT_TRUE(metrics);
  EXPECT_GT(metrics->mean_iou3d, 0.5);
  EXPECT_EQ(ra.arm_hits, 0) << "the map's collision scene kept the arm off the true objects";
  // The object history: every true object after every view, the last view's rows the final map's.
  ASSERT_EQ(ra.object_history.size(), ra.views.size() * metrics->rows.size());
  EXPECT_TRUE(rb.object_history.empty()) << "no truth, no history";
  const size_t last = ra.object_history.size() - metrics->rows.size();
  for (size_t i = 0; i < metrics->rows.size(); ++i) {
    EXPECT_EQ(ra.object_history[last + i].object, metrics->rows[i].name);
    EXPECT_EQ(ra.object_history[last + i].view, static_cast<int>(ra.views.size()) - 1);
    EXPECT_EQ(ra.object_history[last + i].iou3d, metrics->rows[i].iou3d) << metrics->rows[i].name;
  }
  // The same run.
  ASSERT_EQ(ra.views.size(), rb.views.size());
  for (size_t i = 0; i < ra.views.size(); ++i)
    EXPECT_EQ((ra.views[i].T_planned.matrix() - rb.views[i].T_planned.matrix()).norm(), 0.0) << i;
  EXPECT_EQ(ra.frames, rb.frames);
  EXPECT_EQ(ra.path_m, rb.path_m);
  ASSERT_EQ(ra.map.objects.size(), rb.map.objects.size());
  for (size_t i = 0; i < ra.map.objects.size(); ++i) {
    EXPECT_EQ(ra.map.objects[i].centre, rb.map.objects[i].centre) << i;
    EXPECT_EQ(ra.map.objects[i].half_extents, rb.map.objects[i].half_extents) << i;
  }
}

// The camera stops (unplugged) during the second init view: the exploration ends there,
// says why, and keeps what it mapped; it does not go on moving the arm blind.
TEST(ExplorationSession, ACameraThatStopsEndsTheExplorationWithItsReason) {
  auto rig = sim::SimulatedRig::open(kScene, rig_options());
  ASSERT_TRUE(rig) << rig.why();
  sim::SimulatedRig& r = **rig;
  test::CountingSource camera(r.camera(), {}, {}, 3);
  auto session = ExplorationSession::create(camera, r.arm(), r.detections(), *default_shape_table(), r.workspace(),
                                            two_steps());
  ASSERT_TRUE(session) << session.why();
  const ExploreResult& result = (*session)->run();
  EXPECT_TRUE((*session)->done());
  EXPECT_NE(result.stop_reason.find("the camera stopped: unplugged"), std::string::npos) << result.stop_reason;
  EXPECT_LE(result.views.size(), 4u);
  EXPECT_LE(result.frames, 3);
  EXPECT_EQ(camera.nexts, 4) << "asked once more, then never again";
}

TEST(ExplorationSession, OptionsAndWorkspaceAreValidated) {
  std::string why;
  ExplorationOptions o;
  EXPECT_TRUE(o.validate(&why)) << why;
  o.frame_spacing_m = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(o.validate(&why));
  o = {};
  o.strategy = "greedy";
  EXPECT_FALSE(o.validate(&why));
  EXPECT_NE(why.find("greedy"), std::string::npos);
  o = {};
  o.collision_margin_m = -0.01;
  EXPECT_FALSE(o.validate(&why));
  o = {};
  o.survey_weight = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(o.validate(&why));
  EXPECT_NE(why.find("survey_weight"), std::string::npos) << why;
  o = {};
  o.survey_weight = -1.0;
  EXPECT_FALSE(o.validate(&why));
  o = {};
  o.survey_done = 1.5;
  EXPECT_FALSE(o.validate(&why));
  Workspace w;
  EXPECT_TRUE(w.validate(&why));
  w.desk_size.x() = 0.0;
  EXPECT_FALSE(w.validate(&why));
  w = {};
  w.desk_size.y() = 1e30;
  EXPECT_FALSE(w.validate(&why));
  // create() says so as bad input.
  auto rig = sim::SimulatedRig::open(kScene, rig_options());
  ASSERT_TRUE(rig) << rig.why();
  sim::SimulatedRig& r = **rig;
  ExplorationOptions nan_spacing;
  nan_spacing.frame_spacing_m = std::numeric_limits<double>::quiet_NaN();
  auto refused = ExplorationSession::create(r.camera(), r.arm(), r.detections(), *default_shape_table(),
                                            r.workspace(), nan_spacing);
  ASSERT_FALSE(refused);
  EXPECT_EQ(refused.status().kind(), ErrorKind::kBadInput);
  auto no_desk = ExplorationSession::create(r.camera(), r.arm(), r.detections(), *default_shape_table(), w, {});
  EXPECT_FALSE(no_desk);
}

TEST(SimulatedRig, ABrokenSceneIsBadInputNamingTheFile) {
  auto rig = sim::SimulatedRig::open("/no/such/scene.yaml");
  ASSERT_FALSE(rig);
  EXPECT_EQ(rig.status().kind(), ErrorKind::kBadInput);
  EXPECT_NE(rig.why().find("scene.yaml"), std::string::npos) << rig.why();
}

}  // namespace
}  // namespace activemap::pipeline
