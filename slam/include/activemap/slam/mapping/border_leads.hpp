#pragma once
// Leads to objects the map does not hold yet (beyond SPEC 2.2, for the object NBV).
// SPEC 2.2 starts no object from a detection within 10 px of the image border; such a
// detection, when it matches no map object, leaves its points here instead. A later
// sighting of the same class whose points' centre lies within merge_radius_m of a lead's
// joins it (the lead keeps the union of the points' bounding boxes). A lead is open while
// no map object explains it: no object whose footprint, grown by margin_m, holds the
// lead's centre (any class: the detector confuses classes). The object strategy aims views
// at open leads so that a desk corner the init views only cut gets seen whole.
#include <Eigen/Core>
#include <string>
#include <vector>

#include "activemap/slam/map/object_map.hpp"

namespace activemap::slam {

struct BorderLead {
  int id = 0;
  std::string class_name;
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();  // world, m: the mean of all sightings' point centres
  Eigen::Vector3d min = Eigen::Vector3d::Zero();     // world, m: bounding box of the points
  Eigen::Vector3d max = Eigen::Vector3d::Zero();
  int sightings = 0;
};

class BorderLeads {
 public:
  explicit BorderLeads(double merge_radius_m = 0.10);
  // One cut-off detection's points (world, m); nothing happens for an empty set or
  // non-finite points.
  void add(const std::string& class_name, const std::vector<Eigen::Vector3d>& points_world);
  // The leads no object of `map` explains, oldest first.
  std::vector<BorderLead> open(const ObjectMap& map, double margin_m = 0.03) const;
  const std::vector<BorderLead>& all() const { return leads_; }

 private:
  double merge_radius_m_;
  int next_id_ = 1;
  std::vector<BorderLead> leads_;
};

}  // namespace activemap::slam
