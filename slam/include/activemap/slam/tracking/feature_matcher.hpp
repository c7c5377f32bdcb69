#pragma once
// Matching a frame's ORB features to map points: by projection (guided search in a radius
// around each point's predicted pixel) or by descriptor alone (brute force, ratio test).
#include <cstdint>
#include <opencv2/core.hpp>
#include <vector>

#include "activemap/slam/frames/frame_features.hpp"
#include "activemap/slam/geometry/pinhole_camera.hpp"
#include "activemap/slam/geometry/pose.hpp"

namespace activemap::slam::tracking {

struct MatchCandidate {       // a map point offered for matching
  uint64_t point_id = 0;
  Eigen::Vector3d p_world;    // m
  cv::Mat descriptor;         // 1x32 CV_8U
};

struct Match {
  int keypoint = 0;           // index into the frame's features
  uint64_t point_id = 0;
  int distance = 0;           // Hamming distance (bits)
};

struct MatchOptions {
  double radius_px = 12.0;    // search radius around the projection
  int max_distance = 64;      // Hamming, of 256 bits
  double ratio = 0.9;         // best / second best (distinct keypoints), guided search
  double bf_ratio = 0.8;      // brute force ratio test
};

int hamming(const cv::Mat& a, const cv::Mat& b);

// One match per keypoint at most (the closest descriptor wins). `visible`, when given,
// gets the ids of the candidates that projected inside the image.
std::vector<Match> match_by_projection(const FrameFeatures& f, const PinholeCamera& K,
                                       const Isometry3& T_world_camera,
                                       const std::vector<MatchCandidate>& candidates,
                                       const MatchOptions& options, std::vector<uint64_t>* visible = nullptr);

std::vector<Match> match_by_descriptor(const FrameFeatures& f, const std::vector<MatchCandidate>& candidates,
                                       const MatchOptions& options);

}  // namespace activemap::slam::tracking
