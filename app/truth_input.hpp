#pragma once
// A command's --truth FILE on a recorded input with a ground-truth trajectory (today a TUM
// folder's groundtruth.txt): the evaluation that scores the map against the file's true
// objects (pipeline/recording_evaluation.hpp), and after the run the alignment of the
// map's world to the truth frame.
#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "activemap/pipeline/pose_source.hpp"
#include "activemap/pipeline/recording_evaluation.hpp"

namespace activemap::app {

// Reads the truth file; with poses other than "groundtruth" the recording must have a
// ground-truth trajectory to align to. On bad input prints "activemap COMMAND: --truth
// ..." and returns null with *rc = 2. With ground-truth poses the alignment is set (none).
std::unique_ptr<pipeline::RecordingEvaluation> open_truth_for_command(
    const std::string& command, const std::filesystem::path& truth_file,
    std::vector<slam::eval::StampedPose> groundtruth, const std::string& poses,
    const std::string& source_name, int* rc);

// After the run: unless the map was made with the ground-truth poses, aligns the poses the
// map was made with (the pose source's final trajectory, else `mapped_poses`) to the ground
// truth and sets the alignment. Prints "activemap COMMAND: ..." and returns false (exit 1)
// when they cannot be aligned. Logs the alignment.
bool align_map_to_truth(const std::string& command, const pipeline::PoseSource& poses,
                        const std::vector<slam::eval::StampedPose>& mapped_poses,
                        pipeline::RecordingEvaluation* evaluation);

// metrics.json's "truth" and "alignment" (kind, description, poses, pairs, ATE, the
// transform T_truth_world as 16 row-major numbers).
nlohmann::json truth_metrics_fields(const pipeline::RecordingEvaluation& evaluation);

}  // namespace activemap::app
