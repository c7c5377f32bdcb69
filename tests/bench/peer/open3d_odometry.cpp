// Open3D RGB-D odometry (Park et al. 2017 hybrid photometric + geometric term),
// frame-to-frame, on a TUM folder; same reader, intrinsics and ATE code as activemap.
// Usage: peer_open3d_odometry DIR INTRINSICS STRIDE OUT.json
#include <open3d/Open3D.h>

#include <algorithm>
#include <cstring>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <opencv2/imgproc.hpp>

#include "activemap/hw/replay/tum_folder_reader.hpp"

using namespace activemap;

namespace {
std::shared_ptr<open3d::geometry::RGBDImage> to_open3d(const slam::RgbdFrame& f) {
  cv::Mat rgb;
  cv::cvtColor(f.bgr, rgb, cv::COLOR_BGR2RGB);
  open3d::geometry::Image colour, depth;
  colour.Prepare(rgb.cols, rgb.rows, 3, 1);
  std::memcpy(colour.data_.data(), rgb.data, colour.data_.size());
  depth.Prepare(f.depth.cols, f.depth.rows, 1, 4);
  cv::Mat d = f.depth.clone();
  std::memcpy(depth.data_.data(), d.data, depth.data_.size());
  return open3d::geometry::RGBDImage::CreateFromColorAndDepth(colour, depth, 1.0, 4.0, true);
}
}  // namespace

int main(int argc, char** argv) {
  if (argc != 5) {
    std::fprintf(stderr, "usage: %s DIR fr1|fr2|fr3|fx,fy,cx,cy STRIDE OUT.json\n", argv[0]);
    return 2;
  }
  open3d::utility::SetVerbosityLevel(open3d::utility::VerbosityLevel::Error);
  hw::replay::TumReaderOptions o;
  std::string err;
  o.intrinsics = hw::replay::intrinsics_from_option(argv[2], &err);
  o.stride = std::max(1, std::atoi(argv[3]));
  if (!o.intrinsics) {
    std::fprintf(stderr, "%s\n", err.c_str());
    return 2;
  }
  auto reader = hw::replay::TumFolderReader::open(argv[1], o, &err);
  if (!reader) {
    std::fprintf(stderr, "%s\n", err.c_str());
    return 2;
  }
  const auto& K = reader->intrinsics().K;
  const open3d::camera::PinholeCameraIntrinsic intr(K.width, K.height, K.fx, K.fy, K.cx, K.cy);
  std::vector<slam::eval::StampedPose> est;
  std::vector<double> ms;
  std::shared_ptr<open3d::geometry::RGBDImage> prev;
  Eigen::Matrix4d T_world = Eigen::Matrix4d::Identity();
  int ok_frames = 0;
  for (size_t i = 0; i < reader->size(); ++i) {
    auto f = reader->read(i, &err);
    if (!f) continue;
    auto cur = to_open3d(*f);
    if (prev) {
      const auto t0 = std::chrono::steady_clock::now();
      // source = current, target = previous: T maps current-camera points into the previous camera.
      const auto [success, T, info] = open3d::pipelines::odometry::ComputeRGBDOdometry(
          *cur, *prev, intr, Eigen::Matrix4d::Identity(),
          open3d::pipelines::odometry::RGBDOdometryJacobianFromHybridTerm(),
          open3d::pipelines::odometry::OdometryOption());
      ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
      if (success) {
        T_world = T_world * T;
        ++ok_frames;
      }
    }
    slam::eval::StampedPose p;
    p.t = f->timestamp;
    p.T.matrix() = T_world;
    est.push_back(p);
    prev = cur;
  }
  const auto e = slam::eval::trajectory_errors(slam::eval::associate(est, reader->groundtruth()));
  std::sort(ms.begin(), ms.end());
  nlohmann::json j;
  j["method"] = "Open3D " + std::to_string(OPEN3D_VERSION_MAJOR) + "." + std::to_string(OPEN3D_VERSION_MINOR) +
                " RGB-D odometry, hybrid term, frame-to-frame";
  j["sequence"] = std::string(argv[1]);
  j["stride"] = o.stride;
  j["frames"] = est.size();
  j["tracked_frames"] = ok_frames + 1;
  j["ate_rmse_m"] = e.ate_rmse_m;
  j["rpe_trans_rmse_m"] = e.rpe_trans_rmse_m;
  j["ms_per_frame_median"] = ms.empty() ? 0.0 : ms[ms.size() / 2];
  std::ofstream(argv[4]) << j.dump(2) << "\n";
  std::printf("%s stride %d: ATE %.2f mm, %.1f ms/frame\n", argv[1], o.stride, e.ate_rmse_m * 1e3,
              ms.empty() ? 0.0 : ms[ms.size() / 2]);
  return 0;
}
