#pragma once
// Leads in the object NBV (beyond the paper): a lead is a world box where a detection cut
// by the image border showed something the map does not hold (mapping/border_leads.hpp).
// A candidate view takes in a lead when every corner of the lead's box, grown by grow_m
// horizontally (the rest of the object lies beyond the cut), projects in front of the
// camera within [min_depth_m, max_depth_m] and at least margin_px inside the image.
#include <Eigen/Core>

#include "activemap/slam/geometry/pinhole_camera.hpp"
#include "activemap/slam/geometry/pose.hpp"

namespace activemap::slam::nbv {

struct ViewLead {
  int id = 0;
  Eigen::Vector3d min = Eigen::Vector3d::Zero();  // world, m
  Eigen::Vector3d max = Eigen::Vector3d::Zero();
};

struct LeadViewOptions {
  double grow_m = 0.05;      // the box grown by this on each horizontal side
  double margin_px = 30.0;   // corners at least this far inside the image
  double min_depth_m = 0.2, max_depth_m = 1.2;
};

bool view_takes_in_lead(const ViewLead& lead, const Isometry3& T_world_camera, const PinholeCamera& K,
                        const LeadViewOptions& options = {});

}  // namespace activemap::slam::nbv
