#include "activemap/slam/tracking/relocaliser.hpp"

#include "activemap/slam/tracking/feature_matcher.hpp"

namespace activemap::slam::tracking {

std::optional<Relocalisation> relocalise(const FrameFeatures& f, const PinholeCamera& K, const LocalMap& map,
                                         const RelocaliseOptions& options) {
  std::optional<Relocalisation> best;
  const auto& kfs = map.keyframes();
  const size_t start = kfs.size() > static_cast<size_t>(options.max_keyframes)
                           ? kfs.size() - static_cast<size_t>(options.max_keyframes) : 0;
  MatchOptions mo;
  mo.bf_ratio = options.ratio;
  for (size_t k = kfs.size(); k-- > start;) {
    std::vector<MatchCandidate> cand;
    for (const auto& o : kfs[k].observations) {
      auto it = map.points().find(o.point_id);
      if (it == map.points().end()) continue;
      cand.push_back({o.point_id, it->second.p_world, kfs[k].features.descriptors.row(o.keypoint)});
    }
    const auto m = match_by_descriptor(f, cand, mo);
    if (static_cast<int>(m.size()) < options.min_inliers) continue;
    std::vector<Eigen::Vector3d> P;
    std::vector<Eigen::Vector2d> uv;
    for (const auto& x : m) {
      P.push_back(map.points().at(x.point_id).p_world);
      uv.push_back(f.uv[static_cast<size_t>(x.keypoint)]);
    }
    PnpOptions po = options.pnp;
    po.min_inliers = options.min_inliers;
    const PnpResult r = solve_pnp_ransac(P, uv, K, po);
    if (!r.ok) continue;
    const int n = static_cast<int>(r.inliers.size());
    if (!best || n > best->inliers) best = Relocalisation{r.T_world_camera, kfs[k].id, n};
  }
  return best;
}

}  // namespace activemap::slam::tracking
