#pragma once
// A TUM RGB-D benchmark folder (Sturm et al., IROS 2012): rgb.txt and depth.txt (or
// associations.txt), 16-bit depth PNGs (value = metres * depth_factor, 0 = invalid),
// optional groundtruth.txt, and intrinsics from --intrinsics or an intrinsics.yaml beside
// the lists (docs/formats.md). RGB and depth are associated by timestamp from rgb.txt and
// depth.txt (one-to-one, in order, at most max_dt_s apart: the most pairs, then the least
// total time difference); associations.txt is read only when those lists are missing. Bad input never throws: open() returns an error message, a
// bad frame a reason to skip it.
#include <array>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "activemap/slam/eval/trajectory_metrics.hpp"
#include "activemap/slam/frames/rgbd_frame.hpp"

namespace activemap::hw::replay {

struct TumIntrinsics {
  std::string name;                     // "fr1", "yaml", "custom", ...
  slam::PinholeCamera K;                // px
  std::array<double, 5> distortion{0, 0, 0, 0, 0};  // k1 k2 p1 p2 k3 of the colour image
  double depth_factor = 5000.0;         // PNG value per metre
};

// "fr1" | "fr2" | "fr3" (TUM's calibrations, fr1/fr2 with distortion) | "fx,fy,cx,cy"
// (640x480, no distortion). nullopt and *error otherwise.
std::optional<TumIntrinsics> intrinsics_from_option(const std::string& text, std::string* error);
// The small YAML beside the lists: fx fy cx cy (required), width height, distortion
// [k1, k2, p1, p2, k3], depth_factor. nullopt and *error (file:line) otherwise.
std::optional<TumIntrinsics> load_intrinsics_yaml(const std::filesystem::path& file, std::string* error);

struct TumEntry {
  double t_rgb = 0.0, t_depth = 0.0;   // s
  std::filesystem::path rgb, depth;    // absolute
};

struct TumReaderOptions {
  std::optional<TumIntrinsics> intrinsics;  // unset: intrinsics.yaml, else a guess from the folder name
  double max_dt_s = 0.02;                   // RGB-depth association
  int stride = 1;                           // every stride-th associated frame
  int max_frames = 0;                       // 0 = all
  // Rolling-shutter readout of the Kinect's colour camera (s, first to last row; the
  // timestamp is the first row's), set on every frame as RgbdFrame::rolling_shutter_s.
  // Fitted on fr1_xyz / fr1_desk: 12-21 ms all help, 16 ms is the middle (docs/tracking.md);
  // 0 = treat the images as global-shutter.
  double rolling_shutter_s = 0.016;
};

class TumFolderReader {
 public:
  // nullopt with *error when the folder cannot be used (no rgb.txt, no depth list, no
  // intrinsics, nothing associated). Recoverable problems go to warnings().
  static std::optional<TumFolderReader> open(const std::filesystem::path& dir, const TumReaderOptions& options,
                                             std::string* error);

  size_t size() const { return entries_.size(); }
  const std::vector<TumEntry>& entries() const { return entries_; }
  const TumIntrinsics& intrinsics() const { return intrinsics_; }
  const std::vector<slam::eval::StampedPose>& groundtruth() const { return groundtruth_; }
  const std::vector<std::string>& warnings() const { return warnings_; }
  // Frame i (index = i). nullopt and *why for a missing or corrupt image or a depth image
  // of the wrong size or type.
  std::optional<slam::RgbdFrame> read(size_t i, std::string* why) const;

 private:
  std::filesystem::path dir_;
  std::vector<TumEntry> entries_;
  TumIntrinsics intrinsics_;
  std::vector<slam::eval::StampedPose> groundtruth_;
  std::vector<std::string> warnings_;
  double rolling_shutter_s_ = 0.0;
};

// Reads a TUM trajectory file ("t tx ty tz qx qy qz qw", '#' comments). Bad lines are
// skipped and counted in *bad_lines.
std::vector<slam::eval::StampedPose> read_tum_trajectory(const std::filesystem::path& file, int* bad_lines = nullptr);
// TUM trajectory text of poses (T_world_camera), timestamps with 6 decimals.
std::string tum_trajectory_text(const std::vector<slam::eval::StampedPose>& poses);

}  // namespace activemap::hw::replay
