#pragma once
// Scripted camera paths over a scene for tracking runs (T_world_camera per frame).
//  init : the four top views of SPEC section 5 (slam/nbv/init_views), visited in turn with
//         smooth interpolation (position linear, orientation slerp) between them;
//  orbit: a circle of radius 0.12 m, 0.42 m above the desk, around the point 60 % of the way
//         from the arm base to the desk centre, always looking at the desk centre;
//  ring : a circle around the scene's objects, no arm involved (for objects too large or too
//         far for the arm, e.g. a cabinet on the floor): the camera looks at the centre of the
//         objects' bounding box from `ring_elevation_deg` above the horizon, at the distance
//         where their bounding sphere spans `ring_fill` of the image height (a 0.80 x 0.45 x
//         0.55 m cabinet: 2.0 m); no objects: the desk's centre and half diagonal.
#include <optional>
#include <string>
#include <vector>

#include "activemap/hw/sim/scene.hpp"

namespace activemap::hw::sim {

struct CameraPathOptions {
  int frames = 0;                 // 0: the path's default (init 61, orbit 90, ring 24)
  double orbit_radius_m = 0.12;
  double orbit_height_m = 0.42;   // above the desk surface
  double ring_elevation_deg = 35.0;  // ring: the camera's angle above the horizontal
  double ring_fill = 0.6;            // ring: bounding sphere diameter / image height, (0, 1]
};

// nullopt for an unknown name (known: "init", "orbit", "ring"). Default frames: init 61,
// orbit 90, ring 24.
std::optional<std::vector<slam::Isometry3>> camera_path(const Scene& scene, const std::string& name,
                                                        const CameraPathOptions& options = {});

}  // namespace activemap::hw::sim
