// The cabinet scene (assets/scenes/cabinet.yaml: a 0.80 x 0.45 x 0.55 m grey cabinet on the
// floor) along the ring path (2.0 m away, no arm), every 2nd of 24 frames mapped with true
// poses, sensor and detector noise on: the cabinet is in the map, close to its true box.
#include <gtest/gtest.h>

#include "activemap/hw/replay/detection_source.hpp"
#include "activemap/hw/replay/sim_sequence.hpp"
#include "activemap/hw/sim/scene_loader.hpp"
#include "activemap/pipeline/default_assets.hpp"
#include "activemap/pipeline/mapping_session.hpp"
#include "activemap/pipeline/sim/scene_evaluation.hpp"

namespace activemap::pipeline {
namespace {

TEST(CabinetMap, TheRingPathMapsTheCabinetCloseToItsTrueBox) {
  const hw::sim::Scene scene = hw::sim::load_scene_or_throw(
      std::filesystem::path(ACTIVEMAP_SOURCE_DIR) / "assets/scenes/cabinet.yaml");
  hw::replay::SimSequenceOptions so;
  so.path = "ring";
  so.prior = false;  // no arm reaches a camera 2 m away
  so.seed = 1;
  hw::replay::SimSequence seq(scene, so);
  ASSERT_EQ(seq.frames(), 24u);
  for (const auto& T : seq.path()) {
    const double d = (T.translation() - Eigen::Vector3d(2.0, 0.0, 0.275)).norm();
    EXPECT_GT(d, 1.5) << "the ring is 1.5 - 2.5 m from the cabinet";
    EXPECT_LT(d, 2.5);
  }
  std::vector<slam::eval::StampedPose> truth;
  for (size_t i = 0; i < seq.frames(); ++i) truth.push_back({seq.timestamp(i), seq.path()[i]});
  auto poses = TrajectoryPoses::make(truth);
  ASSERT_TRUE(poses) << poses.why();
  sim::SceneEvaluation evaluation(scene,
                                  [&](const slam::RgbdFrame& f) -> std::optional<slam::Isometry3> {
                                    return seq.path().at(f.index);
                                  });
  MappingOptions mo;
  mo.map_every = 2;
  mo.map.up_world = Eigen::Vector3d::UnitZ();
  auto detections = hw::replay::make_frame_detections();
  MappingSession session(seq, *poses, *detections, *default_shape_table(), mo, &evaluation);
  const MappingResult r = session.run();
  EXPECT_EQ(r.mapped_frames, 12);
  const auto metrics = evaluation.score(r.map);
  ASSERT_TRUE(metrics);
  EXPECT_EQ(metrics->matched, 1);
  EXPECT_GE(metrics->mean_iou3d, 0.9) << "the cabinet's 3D IoU";
  EXPECT_EQ(r.map.objects.size(), 1u) << "one object, no fragments";
}

}  // namespace
}  // namespace activemap::pipeline
