#include "bag_input.hpp"

#include <spdlog/spdlog.h>

#include <cstdio>

#include "activemap/hw/replay/tum_folder_reader.hpp"

namespace activemap::app {

std::optional<BagInput> open_bag_input_for_command(const std::string& command,
                                                   const BagOptions& bag,
                                                   const std::string& intrinsics, int stride,
                                                   int max_frames, bool wants_groundtruth) {
  auto fail = [&](const std::string& why) -> std::optional<BagInput> {
    std::fprintf(stderr, "activemap %s: %s\n", command.c_str(), why.c_str());
    return std::nullopt;
  };
  if (wants_groundtruth && bag.groundtruth.empty())
    return fail(
        "--poses groundtruth: a bag holds no ground truth; give its trajectory with --groundtruth "
        "FILE (TUM "
        "format), or use --poses tracked");
  BagInput in;
  if (!bag.groundtruth.empty()) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(bag.groundtruth, ec))
      return fail("--groundtruth " + bag.groundtruth.string() + ": no such file");
    int bad_lines = 0;
    in.groundtruth = hw::replay::read_tum_trajectory(bag.groundtruth, &bad_lines);
    if (in.groundtruth.empty())
      return fail("--groundtruth " + bag.groundtruth.string() +
                  ": no pose (lines \"t tx ty tz qx qy qz qw\")");
    if (bad_lines > 0)
      spdlog::warn("--groundtruth {}: skipped {} bad lines", bag.groundtruth.string(), bad_lines);
  }
  hw::replay::RosbagReaderOptions ro;
  ro.topics = bag.topics;
  ro.stride = stride;
  ro.max_frames = max_frames;
  ro.rolling_shutter_s = bag.rolling_shutter_s;
  if (!intrinsics.empty()) {
    std::string error;
    const auto given = hw::replay::intrinsics_from_option(intrinsics, &error);
    if (!given) return fail("--intrinsics: " + error);
    ro.intrinsics = given->K;
    ro.distortion = given->distortion;
  }
  auto source = hw::replay::RosbagFrameSource::open(bag.file, ro);
  if (!source) return fail(source.why());
  for (const auto& w : source->warnings()) spdlog::warn("{}", w);
  const auto K = source->intrinsics();
  spdlog::info(
      "bag {}: {} frames (stride {}) from {} and {}, intrinsics ({}) {}x{} fx {:.1f} fy {:.1f} cx "
      "{:.1f} "
      "cy {:.1f}, {} ground-truth poses",
      bag.file.string(), source->pairs().size(), stride, bag.topics.rgb, bag.topics.depth,
      intrinsics.empty() ? bag.topics.info : "--intrinsics " + intrinsics, K.width, K.height, K.fx,
      K.fy, K.cx, K.cy, in.groundtruth.size());
  in.frames = std::make_unique<hw::replay::RosbagFrameSource>(std::move(*source));
  return in;
}

}  // namespace activemap::app
