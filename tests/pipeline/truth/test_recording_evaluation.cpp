// The evaluation of a recording: a map made in a tracker's world (the truth moved by a
// known rigid transform, tilted as a first camera's frame is) is aligned back by its
// trajectory and scores as the truth itself; without the alignment it is not matched; too
// few or collinear poses cannot be aligned.
#include <gtest/gtest.h>

#include <cmath>

#include "activemap/pipeline/recording_evaluation.hpp"

namespace activemap::pipeline {
namespace {

// A first camera's frame seen from the truth frame: turned about x (the camera looks
// down) and z, and away from the truth frame's origin.
slam::Isometry3 T_world_truth() {
  slam::Isometry3 T = slam::Isometry3::Identity();
  T.linear() = (Eigen::AngleAxisd(1.9, Eigen::Vector3d::UnitX()) *
                Eigen::AngleAxisd(0.6, Eigen::Vector3d::UnitZ()))
                   .toRotationMatrix();
  T.translation() = Eigen::Vector3d(-0.4, 1.1, 0.3);
  return T;
}

// A camera path in the truth frame (a curve, not a line), 30 Hz.
std::vector<slam::eval::StampedPose> truth_path() {
  std::vector<slam::eval::StampedPose> p;
  for (int i = 0; i < 20; ++i) {
    slam::Isometry3 T = slam::Isometry3::Identity();
    const double a = 0.1 * i;
    T.translation() =
        Eigen::Vector3d(1.3 + 0.2 * std::cos(a), 0.6 + 0.2 * std::sin(a), 1.6 + 0.01 * i);
    T.linear() = Eigen::AngleAxisd(a, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    p.push_back({100.0 + i / 30.0, T});
  }
  return p;
}

std::vector<slam::eval::StampedPose> moved(const std::vector<slam::eval::StampedPose>& path,
                                           const slam::Isometry3& A) {
  auto out = path;
  for (auto& p : out) p.T = A * p.T;
  return out;
}

TruthObjects truth_objects() {
  TruthObjects t;
  t.file = "truth.yaml";
  t.solids.push_back(slam::eval::ObjectSolid::cuboid("keyboard", "keyboard",
                                                     Eigen::Vector3d(1.0, 0.5, 0.75), 0.3,
                                                     Eigen::Vector3d(0.22, 0.08, 0.015)));
  t.solids.push_back(slam::eval::ObjectSolid::cylinder(
      "cup", "cup", Eigen::Vector3d(0.8, 0.7, 0.79), 0.035, 0.045));
  return t;
}

// The truth's objects as a map in the world A (world = A truth).
slam::ObjectMap map_in(const slam::Isometry3& A) {
  slam::ObjectMap map;
  int id = 0;
  for (const auto& s : truth_objects().solids) {
    slam::MapObject o;
    o.id = id++;
    o.class_name = s.class_name;
    o.shape = s.shape;
    o.centre = A * s.centre;
    o.rpy = slam::rpy_from_rotation(A.linear() * s.R_world_object);
    o.half_extents = s.half_extents;
    map.objects.push_back(o);
  }
  return map;
}

TEST(AlignToTruth, RecoversTheTrackersWorldFromItsTrajectory) {
  const auto truth = truth_path();
  const auto a = align_to_truth(moved(truth, T_world_truth()), truth, "tracked");
  ASSERT_TRUE(a) << a.why();
  EXPECT_TRUE(a->aligned);
  EXPECT_EQ(a->pairs, 20);
  EXPECT_LT(a->ate_rmse_m, 1e-9);
  EXPECT_LT((a->T_truth_world.matrix() - T_world_truth().inverse().matrix()).norm(), 1e-9);
  EXPECT_EQ(a->describe().rfind("se3 from 20 tracked poses (ATE rmse 0.0 mm)", 0), 0u)
      << a->describe();
  EXPECT_EQ(TrajectoryAlignment::none().describe(), "none (groundtruth poses)");
}

TEST(AlignToTruth, NeedsThreePairedPosesNotOnALine) {
  const auto truth = truth_path();
  auto estimate = moved(truth, T_world_truth());
  estimate.resize(2);
  const auto few = align_to_truth(estimate, truth, "tracked");
  ASSERT_FALSE(few);
  EXPECT_NE(few.why().find("2 of its 2 poses"), std::string::npos) << few.why();
  // Poses at times the truth does not cover pair with nothing.
  auto late = moved(truth, T_world_truth());
  for (auto& p : late) p.t += 60.0;
  EXPECT_FALSE(align_to_truth(late, truth, "tracked"));
  auto line = truth;
  for (size_t i = 0; i < line.size(); ++i)
    line[i].T.translation() = Eigen::Vector3d(0.01 * i, 0.0, 1.0);
  const auto collinear = align_to_truth(line, line, "tracked");
  ASSERT_FALSE(collinear);
  EXPECT_NE(collinear.why().find("collinear"), std::string::npos) << collinear.why();
}

TEST(RecordingEvaluation, ScoresAMapInTheTrackersWorldAfterItsAlignmentAsTheTruth) {
  const auto truth = truth_path();
  RecordingEvaluation eval(truth_objects(), truth, "tum:test");
  const slam::ObjectMap map = map_in(T_world_truth());
  EXPECT_FALSE(eval.score(map));  // no alignment yet
  slam::RgbdFrame frame;
  frame.timestamp = truth[5].t;
  EXPECT_FALSE(eval.truth_T_world_camera(frame));

  eval.set_alignment(*align_to_truth(moved(truth, T_world_truth()), truth, "tracked"));
  const auto m = eval.score(map);
  ASSERT_TRUE(m);
  EXPECT_EQ(m->matched, 2);
  EXPECT_EQ(m->false_positives, 0);
  EXPECT_NEAR(m->mean_iou3d, 1.0, 1e-6);
  EXPECT_NEAR(m->mean_iou2d, 1.0, 1e-6);
  EXPECT_LT(m->mean_cde_cm, 1e-6);
  EXPECT_LT(m->mean_yae_deg, 1e-4);
  EXPECT_EQ(m->rows[0].estimated_name, "keyboard_0");
  // The truth's camera pose in the map's world is the tracker's.
  const auto T = eval.truth_T_world_camera(frame);
  ASSERT_TRUE(T);
  EXPECT_LT((T->matrix() - (T_world_truth() * truth[5].T).matrix()).norm(), 1e-9);

  // Taken as already in the truth frame, the same map is 1 m off: nothing matches.
  eval.set_alignment(TrajectoryAlignment::none("groundtruth"));
  const auto unaligned = eval.score(map);
  ASSERT_TRUE(unaligned);
  EXPECT_EQ(unaligned->matched, 0);
  EXPECT_EQ(unaligned->missed, 2);
  EXPECT_EQ(unaligned->false_positives, 2);
  EXPECT_EQ(unaligned->mean_iou3d, 0.0);
  // ... and the truth's own map scores in full.
  const auto own = eval.score(map_in(slam::Isometry3::Identity()));
  EXPECT_NEAR(own->mean_iou3d, 1.0, 1e-6);
}

}  // namespace
}  // namespace activemap::pipeline
