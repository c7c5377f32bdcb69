// The object-driven view utility f, s(x) and the stop rule (SPEC 4).
#include "activemap/slam/nbv/view_utility.hpp"

#include <cmath>
#include <numbers>

#include "activemap/slam/objects/image_box.hpp"

namespace activemap::slam::nbv {

namespace {

double plogp(double p) { return p > 0.0 && std::isfinite(p) ? -p * std::log(p) : 0.0; }

// An object without a grid yet counts as wholly unknown.
completeness::ObjectCompleteness stats_or_unknown(const completeness::CompletenessMap& grids, int id) {
  if (auto s = grids.stats(id)) return *s;
  completeness::ObjectCompleteness s;
  s.object_id = id;
  s.normalised_entropy = std::numbers::ln2;
  return s;
}

}  // namespace

double class_probability(const MapObject& o) {
  if (o.class_votes <= 0 || o.observations <= 0) return 1.0;
  return (o.class_votes + 1.0) / (o.observations + 2.0);
}

int object_still_uncertain(const completeness::ObjectCompleteness& c, const VolumeHistory& volumes,
                           const MapObject* object, const UtilityOptions& options) {
  const bool observed = c.normalised_entropy < 0.5 || c.occupied_ratio > 0.5;
  const bool settled = volumes.count(c.object_id) >= 3 && volumes.p_v(c.object_id) > 0.8;
  const bool class_settled =
      !options.class_uncertainty || !object || class_probability(*object) >= options.class_settled_p;
  return observed && settled && class_settled ? 0 : 1;
}

bool exploration_done(const completeness::CompletenessMap& grids, const ObjectMap& map, const VolumeHistory& volumes,
                      const UtilityOptions& options) {
  bool any = false;
  for (const auto& o : map.objects) {
    if (!valid_object(o)) continue;
    any = true;
    if (object_still_uncertain(stats_or_unknown(grids, o.id), volumes, &o, options) != 0) return false;
  }
  return any;
}

ViewScore score_view(const completeness::CompletenessMap& grids, const ObjectMap& map, const VolumeHistory& volumes,
                     const Isometry3& T_world_camera, const PinholeCamera& K, const UtilityOptions& options) {
  ViewScore score;
  const auto predicted = grids.predict(map, T_world_camera, K);
  for (std::size_t i = 0; i < predicted.size(); ++i) {
    const auto& pv = predicted[i];
    if (pv.visible_cells <= 0) continue;  // in the image but wholly hidden: not "in view"
    // R_IoU: mean IoU of this object's box with the boxes of its neighbours in the view
    // (the other objects in the image whose boxes overlap it); 0 without neighbours.
    const objects::ImageBox box{pv.x1, pv.y1, pv.x2, pv.y2};
    double iou_sum = 0.0;
    int neighbours = 0;
    for (std::size_t j = 0; j < predicted.size(); ++j) {
      if (j == i) continue;
      const double iou = objects::box_iou(box, {predicted[j].x1, predicted[j].y1, predicted[j].x2, predicted[j].y2});
      if (iou > 0.0) {
        iou_sum += iou;
        ++neighbours;
      }
    }
    const auto c = stats_or_unknown(grids, pv.object_id);
    ObjectViewFeatures x;
    x.object_id = pv.object_id;
    x.visible_entropy = pv.visible_entropy;
    x.occupied_ratio = c.occupied_ratio;
    x.normalised_entropy = c.normalised_entropy;
    x.r_iou = neighbours > 0 ? iou_sum / neighbours : 0.0;
    x.h_iou = plogp(x.r_iou / 2.0);
    x.p_v = volumes.p_v(pv.object_id);
    x.h_v = plogp(x.p_v);
    const MapObject* object = map.find(pv.object_id);
    if (options.class_uncertainty && object) {
      x.p_class = class_probability(*object);
      x.h_class = plogp(x.p_class) + plogp(1.0 - x.p_class);
    }
    x.s = object_still_uncertain(c, volumes, object, options);
    double term =
        (1.0 - x.occupied_ratio) * x.visible_entropy + options.lambda * (x.h_iou + x.h_v + x.h_class);
    if (options.occlusion_penalty) term *= 1.0 - x.r_iou;
    x.term = term * x.s;
    score.utility += x.term;
    score.objects.push_back(x);
  }
  return score;
}

}  // namespace activemap::slam::nbv
