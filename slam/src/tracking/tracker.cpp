#include "activemap/slam/tracking/tracker.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <ctime>

namespace activemap::slam::tracking {

const char* state_name(TrackingState s) {
  switch (s) {
    case TrackingState::kInitialised: return "initialised";
    case TrackingState::kTracking: return "tracking";
    case TrackingState::kRelocalised: return "relocalised";
    case TrackingState::kLostPrior: return "lost_prior";
    case TrackingState::kLost: return "lost";
    case TrackingState::kSkipped: return "skipped";
  }
  return "?";
}

namespace {
// A span measured in wall-clock and in this thread's CPU time (ms).
struct SpanClock {
  std::chrono::steady_clock::time_point wall0 = std::chrono::steady_clock::now();
  double cpu0_ms = thread_cpu_ms();
  static double thread_cpu_ms() {
    timespec ts{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return static_cast<double>(ts.tv_sec) * 1e3 + static_cast<double>(ts.tv_nsec) * 1e-6;
  }
  void stamp(TrackResult* r) const {
    r->track_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - wall0).count();
    r->track_cpu_ms = thread_cpu_ms() - cpu0_ms;
  }
};

cv::Vec3b colour_at(const RgbdFrame& frame, const cv::KeyPoint& kp) {
  const int x = std::clamp(static_cast<int>(std::lround(kp.pt.x)), 0, frame.bgr.cols - 1);
  const int y = std::clamp(static_cast<int>(std::lround(kp.pt.y)), 0, frame.bgr.rows - 1);
  if (frame.bgr.type() == CV_8UC3) return frame.bgr.at<cv::Vec3b>(y, x);
  const uint8_t g = frame.bgr.at<uint8_t>(y, x);
  return {g, g, g};
}

std::vector<PoseCorrespondence> correspondences(const FrameFeatures& f, const LocalMap& map,
                                                const std::vector<Match>& m) {
  std::vector<PoseCorrespondence> c;
  c.reserve(m.size());
  for (const auto& x : m) {
    const size_t k = static_cast<size_t>(x.keypoint);
    c.push_back({map.points().at(x.point_id).p_world, f.uv[k], f.depth[k], std::pow(1.2, f.keypoints[k].octave)});
  }
  return c;
}

std::vector<Match> inliers_of(const std::vector<Match>& m, const RefineResult& r) {
  std::vector<Match> out;
  for (size_t i = 0; i < m.size(); ++i)
    if (r.inlier[i]) out.push_back(m[i]);
  return out;
}
}  // namespace

double Tracker::velocity_scale(double dt) const {
  const double span = t_last_ - t_prev_;
  if (!(span > 1e-6) || !(dt > 0.0)) return 1.0;
  return std::clamp(dt / span, 0.0, 4.0);
}

namespace {
FeatureOptions without_lines(FeatureOptions o) {
  o.detect_lines = false;  // on demand: Tracker::last_lines()
  return o;
}
}  // namespace

Tracker::Tracker(TrackerOptions options) : options_(options), builder_(without_lines(options_.features)) {}

const std::vector<LineSegment2>& Tracker::last_lines() const {
  if (!last_lines_) {
    last_lines_.emplace();
    if (options_.features.detect_lines) *last_lines_ = builder_.build_lines(last_frame_, last_gray_);
  }
  return *last_lines_;
}

void Tracker::keep_last(const RgbdFrame& frame, const FrameFeatures& f, const cv::Mat& gray) {
  last_features_ = f;
  last_frame_ = RgbdFrame{};  // what build_lines needs: the camera and its distortion
  last_frame_.K = frame.K;
  last_frame_.distortion = frame.distortion;
  // A grey input image is the caller's buffer: copied, so that a source reusing it cannot
  // change the lines asked for later.
  last_gray_ = gray.data == frame.bgr.data ? gray.clone() : gray;
  last_lines_.reset();
}

Isometry3 Tracker::predict(const RgbdFrame& frame) const {
  if (options_.use_prior && frame.prior && last_prior_)
    return T_last_ * (last_prior_->T_world_camera.inverse() * frame.prior->T_world_camera);
  if (have_prev_) return T_last_ * scaled_motion(T_prev_.inverse() * T_last_, velocity_scale(frame.timestamp - t_last_));
  return T_last_;
}

std::vector<MatchCandidate> Tracker::local_candidates() const {
  std::vector<MatchCandidate> c;
  for (uint64_t id : map_.points_seen_by(map_.window(options_.local_window))) {
    const MapPoint& p = map_.points().at(id);
    c.push_back({id, p.p_world, p.descriptor});
  }
  return c;
}

void Tracker::start_map(const RgbdFrame& frame, const FrameFeatures& f, const Isometry3& T, TrackResult* r,
                        std::shared_ptr<const DepthPyramid> depth) {
  insert_keyframe(frame, f, T, {}, std::move(depth));
  r->state = TrackingState::kInitialised;
  r->keyframe = true;
  r->inliers = static_cast<int>(map_.keyframes().back().observations.size());
}

Keyframe& Tracker::insert_keyframe(const RgbdFrame& frame, const FrameFeatures& f, const Isometry3& T,
                                   const std::vector<Match>& inlier_matches,
                                   std::shared_ptr<const DepthPyramid> depth) {
  Keyframe kf;
  kf.depth = std::move(depth);
  kf.frame_index = frame.index;
  kf.timestamp = frame.timestamp;
  kf.T_world_camera = T;
  kf.K = frame.K;
  if (options_.use_prior) kf.prior = frame.prior;
  kf.features = f;
  Keyframe& k = map_.add_keyframe(std::move(kf));
  for (const auto& m : inlier_matches) {
    map_.add_observation(k, m.point_id, m.keypoint);
    if (MapPoint* p = map_.point(m.point_id)) p->descriptor = f.descriptors.row(m.keypoint).clone();
  }
  // New points from the unmatched keypoints with depth, nearest first (best depth).
  std::vector<int> fresh;
  for (size_t i = 0; i < f.size(); ++i)
    if (f.has_depth(i) && k.point_of_keypoint[i] < 0) fresh.push_back(static_cast<int>(i));
  std::stable_sort(fresh.begin(), fresh.end(), [&](int a, int b) {
    return f.depth[static_cast<size_t>(a)] < f.depth[static_cast<size_t>(b)];
  });
  const size_t limit = map_.keyframes().size() == 1 ? fresh.size() : static_cast<size_t>(options_.max_new_points);
  if (fresh.size() > limit) fresh.resize(limit);
  for (int i : fresh) {
    const auto& kp = f.keypoints[static_cast<size_t>(i)];
    const uint64_t id = map_.add_point(T * f.p_camera[static_cast<size_t>(i)], f.descriptors.row(i),
                                       colour_at(frame, kp), k.id);
    map_.add_observation(k, id, i);
  }
  frames_since_keyframe_ = 0;
  drop_old_depth();
  return k;
}

void Tracker::drop_old_depth() {
  auto& kfs = map_.keyframes();
  const size_t keep = options_.depth.keep_keyframes;
  for (size_t i = 0; i + keep < kfs.size(); ++i) kfs[i].depth.reset();
}

std::optional<std::pair<size_t, DepthIcpResult>> Tracker::relocalise_on_depth(const DepthPyramid& current,
                                                                              const Isometry3& T_pred) const {
  const auto& kfs = map_.keyframes();
  std::optional<std::pair<size_t, DepthIcpResult>> best;
  size_t tried = 0;
  for (size_t i = kfs.size(); i-- > 0 && tried < options_.depth.relocalise_keyframes;) {
    if (!kfs[i].depth) continue;
    ++tried;
    for (const Isometry3& start : {T_pred, kfs[i].T_world_camera}) {
      DepthIcpResult a = align_depth(*kfs[i].depth, kfs[i].T_world_camera, current, start, options_.depth.icp);
      if (a.ok && (!best || a.inlier_fraction > best->second.inlier_fraction)) best = std::make_pair(i, a);
    }
  }
  return best;
}

void Tracker::cull_points(uint64_t keyframe_id) {
  std::vector<uint64_t> bad;
  for (const auto& [id, p] : map_.points())
    if (p.first_keyframe + 2 <= keyframe_id && p.visible >= 8 && p.found < 0.25 * p.visible) bad.push_back(id);
  for (uint64_t id : bad) map_.remove_point(id);
}

void Tracker::record(const RgbdFrame& frame, const TrackResult& r, const FrameFeatures* f,
                     const std::vector<Match>* inliers) {
  FrameRecord rec;
  rec.timestamp = frame.timestamp;
  rec.index = frame.index;
  rec.state = r.state;
  rec.keyframe = r.keyframe;
  if (options_.use_prior) rec.prior = frame.prior;
  if (f && inliers && !r.keyframe && r.state == TrackingState::kTracking)
    for (const auto& m : *inliers) {
      const size_t k = static_cast<size_t>(m.keypoint);
      rec.observations.push_back({m.point_id, f->uv[k], f->depth[k], std::pow(1.2, f->keypoints[k].octave)});
    }
  const bool relative = !map_.empty() && (r.state == TrackingState::kTracking ||
                                          r.state == TrackingState::kRelocalised ||
                                          r.state == TrackingState::kInitialised);
  if (relative) {
    rec.reference_keyframe = static_cast<int64_t>(map_.keyframes().size()) - 1;
    rec.T_ref_camera = map_.keyframes().back().T_world_camera.inverse() * r.T_world_camera;
  } else {
    rec.T_ref_camera = r.T_world_camera;
  }
  records_.push_back(rec);
}

std::vector<Isometry3> Tracker::final_poses() const {
  std::vector<Isometry3> out;
  out.reserve(records_.size());
  for (const auto& r : records_) {
    if (r.reference_keyframe < 0) {
      out.push_back(r.T_ref_camera);
      continue;
    }
    const Keyframe& kf = map_.keyframes()[static_cast<size_t>(r.reference_keyframe)];
    Isometry3 T = kf.T_world_camera * r.T_ref_camera;
    if (options_.refine_final_poses && !r.keyframe && !r.observations.empty()) {
      std::vector<PoseCorrespondence> c;
      c.reserve(r.observations.size());
      for (const auto& o : r.observations) {
        auto it = map_.points().find(o.point_id);
        if (it != map_.points().end()) c.push_back({it->second.p_world, o.uv, o.depth, o.sigma_px});
      }
      if (static_cast<int>(c.size()) >= options_.min_inliers) {
        const RefineResult ref = refine_pose(c, kf.K, T, r.prior ? &*r.prior : nullptr, options_.refine);
        if (ref.inliers >= options_.min_inliers) T = ref.T_world_camera;
      }
    }
    out.push_back(T);
  }
  return out;
}

TrackResult Tracker::track(const RgbdFrame& frame) {
  const SpanClock clock;
  TrackResult r;
  r.T_world_camera = frame.prior ? frame.prior->T_world_camera : T_last_;
  if (frame.bgr.empty() || frame.depth.empty() || frame.depth.size() != frame.bgr.size() ||
      frame.depth.type() != CV_32F) {
    r.note = "frame without a usable colour or depth image";
    clock.stamp(&r);
    record(frame, r);
    return r;
  }
  cv::Mat gray;
  FrameFeatures f = builder_.build(frame, &gray);
  if (options_.compensate_depth_time && frame.depth_time_offset != 0.0 && have_prev_ && t_last_ > t_prev_) {
    // Constant velocity: the camera moves by T_prev^-1 T_last every (t_last - t_prev).
    const Isometry3 T_rgb_depth =
        scaled_motion(T_prev_.inverse() * T_last_, frame.depth_time_offset / (t_last_ - t_prev_));
    compensate_depth_time(&f, frame.K, T_rgb_depth);
  }
  // Rolling shutter: keypoints moved to the first row's time, with the constant-velocity
  // motion of the last two frames now and with the refined pose's motion below.
  const bool rolling = options_.compensate_rolling_shutter && frame.rolling_shutter_s != 0.0;
  const FrameFeatures f_raw = rolling ? f : FrameFeatures{};
  if (rolling && have_prev_ && t_last_ > t_prev_)
    compensate_rolling_shutter(&f, f_raw, frame.K, frame.rolling_shutter_s, T_prev_.inverse() * T_last_,
                               t_last_ - t_prev_);
  r.features = static_cast<int>(f.size());
  const OdometryPrior* prior = options_.use_prior && frame.prior ? &*frame.prior : nullptr;
  OdometryPrior motion_prior;

  // The depth image as geometry: built once per frame when needed (keyframes, few features).
  std::shared_ptr<const DepthPyramid> depth_pyramid;
  auto pyramid = [&]() -> const std::shared_ptr<const DepthPyramid>& {
    if (!depth_pyramid)
      depth_pyramid = std::make_shared<const DepthPyramid>(build_depth_pyramid(frame.depth, frame.K, options_.depth.pyramid));
    return depth_pyramid;
  };
  const bool use_depth = options_.depth.enabled;

  if (map_.empty()) {
    const Isometry3 T = frame.prior ? frame.prior->T_world_camera : Isometry3::Identity();
    r.T_world_camera = T;
    // A textureless first view starts the map on its depth alone.
    const bool depth_start = use_depth && pyramid()->valid_normals(0) >= options_.depth.icp.min_inliers;
    if (f.valid_depth_count < options_.min_init_points && !depth_start) {
      r.note = "too few features with depth to start the map (" + std::to_string(f.valid_depth_count) + ")";
      clock.stamp(&r);
      record(frame, r);
      return r;
    }
    start_map(frame, f, T, &r, use_depth ? pyramid() : nullptr);
    T_last_ = T;
    t_last_ = frame.timestamp;
    have_last_ = true;
    last_prior_ = frame.prior;
    keep_last(frame, f, gray);
    clock.stamp(&r);
    record(frame, r);
    return r;
  }

  // 1. Predicted pose, local map, guided matching (wider, then brute force, when poor).
  const Isometry3 T_pred = predict(frame);
  if (!prior && have_prev_ && options_.motion_prior_sigma_m > 0.0 && options_.motion_prior_sigma_rad > 0.0) {
    motion_prior.T_world_camera = T_pred;
    motion_prior.covariance.setZero();
    motion_prior.covariance.diagonal().head<3>().setConstant(std::pow(options_.motion_prior_sigma_rad, 2));
    motion_prior.covariance.diagonal().tail<3>().setConstant(std::pow(options_.motion_prior_sigma_m, 2));
    prior = &motion_prior;
  }
  const std::vector<MatchCandidate> cand = local_candidates();
  std::vector<Match> matches = match_by_projection(f, frame.K, T_pred, cand, options_.matching);
  constexpr size_t kFew = 60;
  // Widen also when far fewer than the last frame's inliers were found (a poor prediction
  // finds some points near their old place and misses the rest, more so in a big local map).
  if (matches.size() < kFew || lost_ || static_cast<int>(matches.size()) < last_inliers_ / 2) {
    MatchOptions wide = options_.matching;
    wide.radius_px *= 3.0;
    auto m2 = match_by_projection(f, frame.K, T_pred, cand, wide);
    if (m2.size() > matches.size()) matches = std::move(m2);
  }
  if (matches.size() < kFew) {
    auto m3 = match_by_descriptor(f, cand, options_.matching);
    if (m3.size() > matches.size()) matches = std::move(m3);
  }
  r.matches = static_cast<int>(matches.size());

  // 2. PnP-RANSAC for the initial pose, then refinement; 3. a second, tight guided search.
  Isometry3 T = T_pred;
  int inliers = 0;
  std::vector<Match> inlier_matches;
  if (matches.size() >= 6) {
    std::vector<Eigen::Vector3d> P;
    std::vector<Eigen::Vector2d> uv;
    for (const auto& m : matches) {
      P.push_back(map_.points().at(m.point_id).p_world);
      uv.push_back(f.uv[static_cast<size_t>(m.keypoint)]);
    }
    PnpOptions po = options_.pnp;
    po.seed = options_.seed * 1000003ULL + frame.index + 1;
    const PnpResult pnp = solve_pnp_ransac(P, uv, frame.K, po);
    if (pnp.ok) T = pnp.T_world_camera;
    RefineResult ref = refine_pose(correspondences(f, map_, matches), frame.K, T, prior, options_.refine);
    if (rolling && have_last_ && frame.timestamp > t_last_) {
      // The motion from the last frame to this one as refined: redo the compensation, refine again.
      f = f_raw;
      compensate_rolling_shutter(&f, f_raw, frame.K, frame.rolling_shutter_s,
                                 T_last_.inverse() * ref.T_world_camera, frame.timestamp - t_last_);
      ref = refine_pose(correspondences(f, map_, matches), frame.K, ref.T_world_camera, prior, options_.refine);
    }
    MatchOptions tight = options_.matching;
    tight.radius_px = 5.0;
    std::vector<uint64_t> visible;
    std::vector<Match> m2 = match_by_projection(f, frame.K, ref.T_world_camera, cand, tight, &visible);
    if (m2.size() >= matches.size() / 2) {
      RefineResult ref2 = refine_pose(correspondences(f, map_, m2), frame.K, ref.T_world_camera, prior, options_.refine);
      if (ref2.inliers >= ref.inliers) {
        ref = std::move(ref2);
        matches = std::move(m2);
      }
    }
    T = ref.T_world_camera;
    inliers = ref.inliers;
    inlier_matches = inliers_of(matches, ref);
    for (uint64_t id : visible)
      if (MapPoint* p = map_.point(id)) ++p->visible;
    for (const auto& m : inlier_matches)
      if (MapPoint* p = map_.point(m.point_id)) ++p->found;
  }

  // 3b. Few feature inliers (fewer still with an odometry prior): the depth alignment against
  //     the last keyframe joins the refinement (alone when no feature survives).
  bool depth_tracked = false;
  DepthIcpResult icp;
  std::optional<size_t> depth_reference;
  const Keyframe& last_kf = map_.keyframes().back();
  const bool has_odometry = options_.use_prior && frame.prior.has_value();
  const bool fuse_depth =
      inliers < (has_odometry ? options_.depth.fuse_below_inliers : options_.depth.fuse_below_inliers_without_prior);
  if (use_depth && fuse_depth && last_kf.depth) {
    const Isometry3 start = inliers >= options_.min_inliers ? T : T_pred;
    icp = align_depth(*last_kf.depth, last_kf.T_world_camera, *pyramid(), start, options_.depth.icp);
    if (icp.ok) {
      const InformationPrior dp{icp.T_world_camera, icp.information};
      const RefineResult ref =
          refine_pose(correspondences(f, map_, matches), frame.K, icp.T_world_camera, prior, options_.refine, &dp);
      T = ref.T_world_camera;
      inliers = ref.inliers;
      inlier_matches = inliers_of(matches, ref);
      depth_tracked = true;
      depth_reference = map_.keyframes().size() - 1;
      r.depth_pairs = icp.inliers;
    }
  }

  // 4. Loss: relocalise against keyframes, else on depth, else the prior, else the prediction.
  if (inliers < options_.min_inliers && !depth_tracked) {
    const auto reloc = relocalise(f, frame.K, map_, options_.relocalise);
    bool found = false;
    if (reloc) {
      std::vector<Match> m = match_by_projection(f, frame.K, reloc->T_world_camera, cand, options_.matching);
      RefineResult ref = refine_pose(correspondences(f, map_, m), frame.K, reloc->T_world_camera, prior, options_.refine);
      if (ref.inliers >= options_.min_inliers) {
        T = ref.T_world_camera;
        inliers = ref.inliers;
        inlier_matches = inliers_of(m, ref);
        r.state = TrackingState::kRelocalised;
        r.note = "relocalised against keyframe " + std::to_string(reloc->keyframe_id);
        found = true;
      }
    }
    if (!found && use_depth) {
      if (const auto d = relocalise_on_depth(*pyramid(), T_pred)) {
        const InformationPrior dp{d->second.T_world_camera, d->second.information};
        const RefineResult ref = refine_pose({}, frame.K, d->second.T_world_camera, prior, options_.refine, &dp);
        T = ref.T_world_camera;
        inliers = 0;
        inlier_matches.clear();
        icp = d->second;
        depth_tracked = true;
        depth_reference = d->first;
        r.depth_pairs = icp.inliers;
        r.state = TrackingState::kRelocalised;
        r.note = "relocalised on depth against keyframe " + std::to_string(map_.keyframes()[d->first].id);
        found = true;
      }
    }
    if (!found) {
      r.note = "lost: " + std::to_string(inliers) + " inliers";
      if (use_depth) r.note += std::string(", depth: ") + (icp.why[0] ? icp.why : "no keyframe depth");
      if (frame.prior && options_.use_prior) {
        T = frame.prior->T_world_camera;
        r.state = TrackingState::kLostPrior;
      } else {
        T = T_pred;
        r.state = TrackingState::kLost;
      }
      inlier_matches.clear();
    }
  } else {
    r.state = TrackingState::kTracking;
    if (depth_tracked && inliers < options_.min_inliers)
      r.note = "held by depth: " + std::to_string(inliers) + " feature inliers, " + std::to_string(icp.inliers) +
               " depth pairs";
  }
  r.depth_tracked = depth_tracked;
  lost_ = r.state == TrackingState::kLostPrior || r.state == TrackingState::kLost;
  r.T_world_camera = T;
  r.inliers = inliers;
  last_inliers_ = lost_ ? 0 : inliers;
  ++frames_since_keyframe_;

  // 5. Keyframe and local bundle adjustment (after the tracking time is taken).
  bool make_keyframe = false;
  if (!lost_) {
    const Keyframe& last = map_.keyframes().back();
    KeyframeQuery q{T, last.T_world_camera, inliers, static_cast<int>(last.observations.size()),
                    frames_since_keyframe_};
    q.depth_tracked = depth_tracked;
    q.depth_overlap = depth_tracked ? icp.inlier_fraction : 1.0;
    make_keyframe = need_keyframe(q, options_.keyframes) || r.state == TrackingState::kRelocalised;
    if (make_keyframe) {
      Keyframe& k = insert_keyframe(frame, f, T, inlier_matches, use_depth ? pyramid() : nullptr);
      if (depth_tracked && depth_reference) {
        // The alignment's pose relative to its reference, its information in RelativePoseCost's
        // parametrisation (translation in the reference's frame).
        const Isometry3& T_w_ref = map_.keyframes()[*depth_reference].T_world_camera;
        Eigen::Matrix<double, 6, 6> M = Eigen::Matrix<double, 6, 6>::Identity();
        M.block<3, 3>(3, 3) = T_w_ref.rotation();
        k.depth_link = Keyframe::DepthLink{*depth_reference, T_w_ref.inverse() * icp.T_world_camera,
                                           M.transpose() * icp.information * M};
      }
    }
  }
  r.keyframe = make_keyframe;
  if (rolling && !lost_ && !first_keyframe_compensated_) {
    // The first keyframe had no motion to compensate its rolling shutter with: use the
    // motion to this frame, and move the points it created.
    Keyframe& k0 = map_.keyframes().front();
    const FrameFeatures raw = k0.features;
    compensate_rolling_shutter(&k0.features, raw, k0.K, frame.rolling_shutter_s, k0.T_world_camera.inverse() * T,
                               frame.timestamp - k0.timestamp);
    for (auto& o : k0.observations) {
      const size_t i = static_cast<size_t>(o.keypoint);
      o.uv = k0.features.uv[i];
      o.depth = k0.features.depth[i];
      MapPoint* p = map_.point(o.point_id);
      if (p && p->first_keyframe == k0.id && k0.features.has_depth(i))
        p->p_world = k0.T_world_camera * k0.features.p_camera[i];
    }
  }
  first_keyframe_compensated_ = true;
  keep_last(frame, f, gray);
  clock.stamp(&r);
  record(frame, r, &f, &inlier_matches);  // before BA: a keyframe's record is relative to itself
  if (make_keyframe) {
    const auto tb = std::chrono::steady_clock::now();
    cull_points(map_.keyframes().back().id);
    if (options_.local_ba) {
      run_local_ba(map_, options_.ba);
      T = map_.keyframes().back().T_world_camera;
    }
    r.ba_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - tb).count();
  }
  T_prev_ = T_last_;
  t_prev_ = t_last_;
  have_prev_ = have_last_;
  T_last_ = T;
  t_last_ = frame.timestamp;
  have_last_ = true;
  last_prior_ = frame.prior;
  return r;
}

}  // namespace activemap::slam::tracking
