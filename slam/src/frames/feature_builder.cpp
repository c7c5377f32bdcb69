#include "activemap/slam/frames/feature_builder.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

namespace activemap::slam {

FeatureBuilder::FeatureBuilder(FeatureOptions options) : options_(options), orb_(options.orb) {}

namespace {
// Undistorts pixels in place (OpenCV radial-tangential model), px -> px.
void undistort_pixels(const RgbdFrame& frame, std::vector<cv::Point2f>* pts) {
  if (pts->empty() || !frame.has_distortion()) return;
  const cv::Matx33d K(frame.K.fx, 0, frame.K.cx, 0, frame.K.fy, frame.K.cy, 0, 0, 1);
  const cv::Mat dist(1, 5, CV_64F, const_cast<double*>(frame.distortion.data()));
  std::vector<cv::Point2f> out;
  // OpenCV's default is 5 fixed-point iterations, short of convergence towards the corners
  // with fr1's distortion (k2 -0.95, k3 1.16): iterate to 1e-6 (normalised units).
  cv::undistortPoints(*pts, out, K, dist, cv::noArray(), K,
                      cv::TermCriteria(cv::TermCriteria::COUNT | cv::TermCriteria::EPS, 30, 1e-6));
  *pts = std::move(out);
}
}  // namespace

void compensate_depth_time(FrameFeatures* f, const PinholeCamera& K, const Isometry3& T_rgb_depth) {
  for (size_t i = 0; i < f->size(); ++i) {
    if (!f->has_depth(i)) continue;
    const double z = (T_rgb_depth * f->p_camera[i]).z();
    if (!(z > 0.0)) continue;
    f->depth[i] = z;
    f->p_camera[i] = K.backproject(f->uv[i].x(), f->uv[i].y(), z);
  }
}

Isometry3 scaled_motion(const Isometry3& step, double s) {
  const Eigen::AngleAxisd aa(step.rotation());
  Isometry3 T = Isometry3::Identity();
  T.linear() = Eigen::AngleAxisd(aa.angle() * s, aa.axis()).toRotationMatrix();
  T.translation() = step.translation() * s;
  return T;
}

void compensate_rolling_shutter(FrameFeatures* f, const FrameFeatures& raw, const PinholeCamera& K, double readout_s,
                                const Isometry3& motion, double motion_dt) {
  if (readout_s == 0.0 || !(motion_dt > 1e-9) || K.height <= 0 || f->size() != raw.size()) return;
  std::vector<double> z;
  for (size_t i = 0; i < raw.size(); ++i)
    if (raw.has_depth(i)) z.push_back(raw.depth[i]);
  if (z.empty()) return;
  std::nth_element(z.begin(), z.begin() + static_cast<std::ptrdiff_t>(z.size() / 2), z.end());
  const double z_median = z[z.size() / 2];
  for (size_t i = 0; i < raw.size(); ++i) {
    const double t_row = raw.keypoints[i].pt.y / K.height * readout_s;
    const Isometry3 T_first_row = scaled_motion(motion, t_row / motion_dt);
    const bool d = raw.has_depth(i);
    const Eigen::Vector3d X = T_first_row * K.backproject(raw.uv[i].x(), raw.uv[i].y(), d ? raw.depth[i] : z_median);
    if (!(X.z() > 0.0)) continue;
    f->uv[i] = {K.fx * X.x() / X.z() + K.cx, K.fy * X.y() / X.z() + K.cy};
    if (d) {
      f->depth[i] = X.z();
      f->p_camera[i] = X;
    }
  }
}

std::vector<LineSegment2> FeatureBuilder::build_lines(const RgbdFrame& frame, const cv::Mat& gray) const {
  if (gray.empty()) return {};
  std::vector<LineSegment2> lines = extract_lines(gray, options_.lines);
  if (frame.has_distortion() && !lines.empty()) {
    std::vector<cv::Point2f> ends;
    ends.reserve(2 * lines.size());
    for (const auto& l : lines) {
      ends.emplace_back(static_cast<float>(l.a.x()), static_cast<float>(l.a.y()));
      ends.emplace_back(static_cast<float>(l.b.x()), static_cast<float>(l.b.y()));
    }
    undistort_pixels(frame, &ends);
    for (size_t i = 0; i < lines.size(); ++i) {
      lines[i].a = {ends[2 * i].x, ends[2 * i].y};
      lines[i].b = {ends[2 * i + 1].x, ends[2 * i + 1].y};
    }
  }
  return lines;
}

FrameFeatures FeatureBuilder::build(const RgbdFrame& frame, cv::Mat* gray_out) const {
  FrameFeatures f;
  if (gray_out) *gray_out = cv::Mat();
  if (frame.bgr.empty() || frame.bgr.depth() != CV_8U) return f;
  cv::Mat gray;
  if (frame.bgr.channels() == 3) cv::cvtColor(frame.bgr, gray, cv::COLOR_BGR2GRAY);
  else if (frame.bgr.channels() == 1) gray = frame.bgr;
  else return f;

  orb_.extract(gray, &f.keypoints, &f.descriptors);
  const size_t n = f.keypoints.size();
  std::vector<cv::Point2f> pts(n);
  for (size_t i = 0; i < n; ++i) pts[i] = f.keypoints[i].pt;
  undistort_pixels(frame, &pts);
  f.uv.resize(n);
  f.depth.assign(n, 0.0);
  f.p_camera.assign(n, Eigen::Vector3d::Zero());
  const bool depth_ok = !frame.depth.empty() && frame.depth.type() == CV_32F && frame.depth.size() == frame.bgr.size();
  for (size_t i = 0; i < n; ++i) {
    f.uv[i] = {pts[i].x, pts[i].y};
    if (!depth_ok) continue;
    const int x = static_cast<int>(std::lround(f.keypoints[i].pt.x));
    const int y = static_cast<int>(std::lround(f.keypoints[i].pt.y));
    if (x < 0 || y < 0 || x >= frame.depth.cols || y >= frame.depth.rows) continue;
    const double z = frame.depth.at<float>(y, x);
    if (!std::isfinite(z) || z < options_.min_depth_m || z > options_.max_depth_m) continue;
    f.depth[i] = z;
    f.p_camera[i] = frame.K.backproject(f.uv[i].x(), f.uv[i].y(), z);
    ++f.valid_depth_count;
  }

  if (options_.detect_lines) f.lines = build_lines(frame, gray);
  if (gray_out) *gray_out = gray;
  return f;
}

}  // namespace activemap::slam
