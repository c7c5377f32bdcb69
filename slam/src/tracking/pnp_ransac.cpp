#include "activemap/slam/tracking/pnp_ransac.hpp"

#include <opencv2/calib3d.hpp>
#include <opencv2/core/eigen.hpp>

namespace activemap::slam::tracking {

PnpResult solve_pnp_ransac(const std::vector<Eigen::Vector3d>& p_world, const std::vector<Eigen::Vector2d>& uv,
                           const PinholeCamera& K, const PnpOptions& options) {
  PnpResult r;
  if (p_world.size() != uv.size() || p_world.size() < 6) return r;
  std::vector<cv::Point3d> obj(p_world.size());
  std::vector<cv::Point2d> img(uv.size());
  for (size_t i = 0; i < p_world.size(); ++i) {
    obj[i] = {p_world[i].x(), p_world[i].y(), p_world[i].z()};
    img[i] = {uv[i].x(), uv[i].y()};
  }
  const cv::Matx33d Km(K.fx, 0, K.cx, 0, K.fy, K.cy, 0, 0, 1);
  cv::Mat rvec, tvec, inliers;
  cv::theRNG().state = options.seed == 0 ? 1 : options.seed;  // solvePnPRansac draws from cv::theRNG
  bool ok = false;
  try {
    ok = cv::solvePnPRansac(obj, img, Km, cv::noArray(), rvec, tvec, false, options.iterations,
                            static_cast<float>(options.reprojection_px), options.confidence, inliers,
                            cv::SOLVEPNP_EPNP);
  } catch (const cv::Exception&) {
    ok = false;  // degenerate configuration
  }
  if (!ok || inliers.rows < options.min_inliers) return r;
  // Refine on the inliers (Levenberg-Marquardt, reprojection only).
  std::vector<cv::Point3d> obj_in;
  std::vector<cv::Point2d> img_in;
  for (int k = 0; k < inliers.rows; ++k) {
    const int i = inliers.at<int>(k);
    r.inliers.push_back(i);
    obj_in.push_back(obj[static_cast<size_t>(i)]);
    img_in.push_back(img[static_cast<size_t>(i)]);
  }
  try {
    cv::solvePnPRefineLM(obj_in, img_in, Km, cv::noArray(), rvec, tvec);
  } catch (const cv::Exception&) {
  }
  cv::Mat R;
  cv::Rodrigues(rvec, R);
  Eigen::Matrix3d Re;
  Eigen::Vector3d te;
  cv::cv2eigen(R, Re);
  cv::cv2eigen(tvec, te);
  Isometry3 T_cw = Isometry3::Identity();
  T_cw.linear() = Re;
  T_cw.translation() = te;
  if (!T_cw.matrix().allFinite()) return PnpResult{};
  r.T_world_camera = T_cw.inverse();
  r.ok = true;
  return r;
}

}  // namespace activemap::slam::tracking
