#include "truth_input.hpp"

#include <spdlog/spdlog.h>

#include <cstdio>

#include "commands.hpp"

namespace activemap::app {

std::unique_ptr<pipeline::RecordingEvaluation> open_truth_for_command(
    const std::string& command, const std::filesystem::path& truth_file,
    std::vector<slam::eval::StampedPose> groundtruth, const std::string& poses,
    const std::string& source_name, int* rc) {
  *rc = kExitBadInput;
  auto truth = pipeline::read_truth_objects(truth_file);
  if (!truth) {
    std::fprintf(stderr, "activemap %s: --truth %s\n", command.c_str(), truth.why().c_str());
    return nullptr;
  }
  if (truth->solids.empty()) {
    std::fprintf(stderr, "activemap %s: --truth %s: no objects to score the map against\n",
                 command.c_str(), truth_file.string().c_str());
    return nullptr;
  }
  if (poses != "groundtruth" && groundtruth.empty()) {
    std::fprintf(stderr,
                 "activemap %s: --truth %s: %s has no ground-truth trajectory (groundtruth.txt) to "
                 "align the %s "
                 "map to the truth frame (with one, or give --poses groundtruth)\n",
                 command.c_str(), truth_file.string().c_str(), source_name.c_str(), poses.c_str());
    return nullptr;
  }
  const size_t n = truth->solids.size();
  auto evaluation = std::make_unique<pipeline::RecordingEvaluation>(
      std::move(*truth), std::move(groundtruth), source_name);
  if (poses == "groundtruth") evaluation->set_alignment(pipeline::TrajectoryAlignment::none(poses));
  spdlog::info("truth: {} objects from {}", n, truth_file.string());
  *rc = kExitOk;
  return evaluation;
}

bool align_map_to_truth(const std::string& command, const pipeline::PoseSource& poses,
                        const std::vector<slam::eval::StampedPose>& mapped_poses,
                        pipeline::RecordingEvaluation* evaluation) {
  if (!evaluation->alignment()) {
    const auto final_poses = poses.final_trajectory();
    const auto& estimate = final_poses && !final_poses->empty() ? *final_poses : mapped_poses;
    auto a = pipeline::align_to_truth(estimate, evaluation->groundtruth(), poses.name());
    if (!a) {
      std::fprintf(stderr, "activemap %s: --truth: %s\n", command.c_str(), a.why().c_str());
      return false;
    }
    evaluation->set_alignment(std::move(*a));
  }
  const auto& a = *evaluation->alignment();
  std::printf("truth alignment: %s\n", a.describe().c_str());
  if (a.aligned) {
    const Eigen::Vector3d t = a.T_truth_world.translation();
    const Eigen::AngleAxisd r(a.T_truth_world.linear());
    spdlog::info("T_truth_world: t = ({:.3f}, {:.3f}, {:.3f}) m, rotation {:.1f} deg", t.x(), t.y(),
                 t.z(), r.angle() * 180.0 / M_PI);
  }
  return true;
}

nlohmann::json truth_metrics_fields(const pipeline::RecordingEvaluation& evaluation) {
  nlohmann::json j;
  j["truth"] = evaluation.truth().file.string();
  const auto& a = evaluation.alignment();
  if (!a) return j;
  nlohmann::json al = {{"kind", a->aligned ? "se3" : "none"},
                       {"description", a->describe()},
                       {"poses", a->poses_name}};
  if (a->aligned) {
    al["pairs"] = a->pairs;
    al["ate_rmse_m"] = a->ate_rmse_m;
    std::vector<double> m;
    for (int r = 0; r < 4; ++r)
      for (int c = 0; c < 4; ++c) m.push_back(a->T_truth_world.matrix()(r, c));
    al["T_truth_world_row_major"] = m;
  }
  j["alignment"] = al;
  return j;
}

}  // namespace activemap::app
