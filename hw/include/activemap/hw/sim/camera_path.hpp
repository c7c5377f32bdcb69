#pragma once
// Scripted camera paths over a scene for tracking runs (T_world_camera per frame).
//  init : the four top views of SPEC section 5 (slam/nbv/init_views), visited in turn with
//         smooth interpolation (position linear, orientation slerp) between them;
//  orbit: a circle of radius 0.12 m, 0.42 m above the desk, around the point 60 % of the way
//         from the arm base to the desk centre, always looking at the desk centre.
#include <optional>
#include <string>
#include <vector>

#include "activemap/hw/sim/scene.hpp"

namespace activemap::hw::sim {

struct CameraPathOptions {
  int frames = 0;                 // 0: the path's default (init 61, orbit 90)
  double orbit_radius_m = 0.12;
  double orbit_height_m = 0.42;   // above the desk surface
};

// nullopt for an unknown name (known: "init", "orbit").
std::optional<std::vector<slam::Isometry3>> camera_path(const Scene& scene, const std::string& name,
                                                        const CameraPathOptions& options = {});

}  // namespace activemap::hw::sim
