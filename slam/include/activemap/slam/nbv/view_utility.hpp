#pragma once
// The object-driven next-best-view utility (SPEC 4):
//   f(view) = sum over objects x in view of ((1 - R_o) H_obj + lambda (H_IoU + H_V)) s(x),
// lambda = 0.2; H_obj = the entropy of the cells the view would see (ray-cast
// prediction); H = -p ln p with p = R_IoU / 2 for H_IoU (R_IoU = mean 2D IoU of the
// object's projected box with its neighbours' boxes in that view) and p = p_V =
// exp(-z^2 / 2), z = (V_t - mean(V_0..t-1)) / (0.1 mean(V_0..t-1)) for H_V (the object's
// volume history). Occlusion-penalising variant (switch): the term is weighted by
// (1 - R_IoU). s(x) = 0 when (H_bar < 0.5 or R_o > 0.5) and p_V > 0.8 with at least 3
// volume estimates, else 1. Exploration stops when s(x) = 0 for every object or after
// 10 NBV steps.
// Beyond the paper (switch class_uncertainty): the object's class is uncertain too. With k
// of its n detections of its class (MapObject::class_votes, observations), p_c = (k + 1) /
// (n + 2) (the Beta(1, 1) posterior mean that the class is right), H_c = -p_c ln p_c -
// (1 - p_c) ln(1 - p_c) joins the lambda term: lambda (H_IoU + H_V + H_c); and s(x) = 1
// while p_c < class_settled_p (0.8: three detections that agree, or seven of eight).
#include <map>
#include <vector>

#include "activemap/slam/completeness/completeness_map.hpp"

namespace activemap::slam::nbv {

struct UtilityOptions {
  double lambda = 0.2;
  bool occlusion_penalty = false;  // the (1 - R_IoU)-weighted variant
  bool class_uncertainty = false;  // H_c in f and p_c in s(x) (beyond the paper)
  double class_settled_p = 0.8;
  int max_steps = 10;
};

// Volumes of each object after each keyframe (or NBV step): p_V of SPEC 4.
class VolumeHistory {
 public:
  void add(const ObjectMap& map);            // appends every object's current volume
  int count(int object_id) const;            // estimates so far
  double p_v(int object_id) const;           // in [0, 1]; 0 with fewer than 2 estimates
 private:
  std::map<int, std::vector<double>> volumes_;
};

// The per-object features x of one candidate view (written to views.json).
struct ObjectViewFeatures {
  int object_id = 0;
  double visible_entropy = 0.0;   // H_obj of the cells the view would see
  double occupied_ratio = 0.0;    // R_o
  double normalised_entropy = 0.0;  // H_bar
  double r_iou = 0.0, h_iou = 0.0;
  double p_v = 0.0, h_v = 0.0;
  double p_class = 1.0, h_class = 0.0;  // class_uncertainty: p_c and H_c (else 1 and 0)
  int s = 1;                      // s(x)
  double term = 0.0;              // this object's share of f
};

struct ViewScore {
  double utility = 0.0;
  std::vector<ObjectViewFeatures> objects;
};

ViewScore score_view(const completeness::CompletenessMap& grids, const ObjectMap& map, const VolumeHistory& volumes,
                     const Isometry3& T_world_camera, const PinholeCamera& K, const UtilityOptions& options = {});

// s(x) of one object (its completeness stats and volume history; with class_uncertainty
// and the object given, its class votes too).
int object_still_uncertain(const completeness::ObjectCompleteness& c, const VolumeHistory& volumes,
                           const MapObject* object = nullptr, const UtilityOptions& options = {});

// p_c of an object: (class_votes + 1) / (observations + 2); 1 when its votes were not counted.
double class_probability(const MapObject& object);

// True when s(x) = 0 for every object of the map (an empty map is never "done").
bool exploration_done(const completeness::CompletenessMap& grids, const ObjectMap& map, const VolumeHistory& volumes,
                      const UtilityOptions& options = {});

}  // namespace activemap::slam::nbv
