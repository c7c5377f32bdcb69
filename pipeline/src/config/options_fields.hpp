#pragma once
// The one list of each options struct's fields: visit(name, field) for each, in order.
#include "activemap/pipeline/exploration_session.hpp"
#include "activemap/pipeline/mapping_session.hpp"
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
  v("up_world", o.map.up_world);
  v("max_tilt_known_up_deg", o.map.max_tilt_known_up_deg);
  v("max_tilt_camera_up_deg", o.map.max_tilt_camera_up_deg);
}

template <class Visitor>
void visit_fields(TrackedPoseOptions& o, Visitor& v) {
  v("seed", o.tracker.seed);
  v("use_prior", o.tracker.use_prior);
  v("local_ba", o.tracker.local_ba);
  v("restart_after_lost", o.restart_after_lost);
  v("relocalise_keyframes", o.tracker.relocalise.max_keyframes);
}

}  // namespace activemap::pipeline
