#pragma once
// The one list of each options struct's fields: visit(name, field) for each, in order.
#include "activemap/pipeline/exploration_session.hpp"
#include "activemap/pipeline/mapping_session.hpp"
#include "activemap/pipeline/pick_session.hpp"
#include "activemap/pipeline/place_session.hpp"
#include "activemap/pipeline/pose_source.hpp"

namespace activemap::pipeline {

template <class Visitor>
void visit_fields(ExplorationOptions& o, Visitor& v) {
  v("strategy", o.strategy);
  v("seed", o.seed);
  v("steps", o.steps);
  v("frame_spacing_m", o.frame_spacing_m);
  v("frame_turn_rad", o.frame_turn_rad);
  v("occlusion_penalty", o.occlusion_penalty);
  v("cluster_azimuth_step_deg", o.cluster_azimuth_step_deg);
  v("cluster_elevation_steps", o.cluster_elevation_steps);
  v("object_samples", o.object_samples);
  v("min_candidates", o.min_candidates);
  v("travel_scale_m", o.travel_scale_m);
  v("follow_leads", o.follow_leads);
  v("class_uncertainty", o.class_uncertainty);
  v("survey_weight", o.survey_weight);
  v("survey_done", o.survey_done);
  v("random_views", o.random_views);
  v("collision_margin_m", o.collision_margin_m);
  v("restart_after_lost", o.restart_after_lost);
  v("relocalise_keyframes", o.relocalise_keyframes);
}

template <class Visitor>
void visit_fields(MappingOptions& o, Visitor& v) {
  v("map_every", o.map_every);
  v("max_frames", o.max_frames);
  v("mapper_seed", o.map.mapper.seed);
  v("max_object_points", o.map.mapper.max_object_points);
  v("up_world", o.map.up_world);
  v("max_tilt_known_up_deg", o.map.max_tilt_known_up_deg);
  v("max_tilt_camera_up_deg", o.map.max_tilt_camera_up_deg);
}

template <class Visitor>
void visit_fields(KeyframeGateOptions& o, Visitor& v) {
  v("max_translation_m", o.max_translation_m);
  v("max_rotation_rad", o.max_rotation_rad);
  v("max_frames", o.max_frames);
}

template <class Visitor>
void visit_fields(TrajectoryPoseOptions& o, Visitor& v) {
  v("max_gap_s", o.max_gap_s);
  v("keyframe_translation_m", o.keyframes.max_translation_m);
  v("keyframe_rotation_rad", o.keyframes.max_rotation_rad);
  v("keyframe_max_frames", o.keyframes.max_frames);
}

template <class Visitor>
void visit_fields(TrackedPoseOptions& o, Visitor& v) {
  v("seed", o.tracker.seed);
  v("use_prior", o.tracker.use_prior);
  v("local_ba", o.tracker.local_ba);
  v("restart_after_lost", o.restart_after_lost);
  v("relocalise_keyframes", o.tracker.relocalise.max_keyframes);
}

// The grasp planner's main distances and the motion of a grasp, shared by pick and place.
template <class Visitor>
void visit_grasp_fields(hw::grasp::GraspPlannerOptions& p, hw::GraspMotion& m, Visitor& v) {
  v("pregrasp_m", p.pregrasp_m);
  v("lift_m", p.lift_m);
  v("min_margin_m", p.min_margin_m);
  v("approach_speed_mps", m.approach_speed_mps);
  v("close_s", m.close_s);
  v("hold_s", m.hold_s);
  v("min_lift_m", m.min_lift_m);
}

template <class Visitor>
void visit_fields(PickSessionOptions& o, Visitor& v) {
  visit_grasp_fields(o.planner, o.motion, v);
  v("best_first", o.best_first);
  v("replan_radius_m", o.replan_radius_m);
  v("failed_open_s", o.failed_open_s);
  v("failed_raise_m", o.failed_raise_m);
  v("failed_raise_speed_mps", o.failed_raise_speed_mps);
}

template <class Visitor>
void visit_fields(PlaceSessionOptions& o, Visitor& v) {
  visit_grasp_fields(o.planner, o.motion, v);
  v("carry_speed_mps", o.carry_speed_mps);
  v("release_open_s", o.release_open_s);
  v("failed_open_s", o.failed_open_s);
  v("failed_raise_m", o.failed_raise_m);
  v("failed_raise_speed_mps", o.failed_raise_speed_mps);
  v("settle_s", o.settle_s);
}

}  // namespace activemap::pipeline
