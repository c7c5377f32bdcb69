#include "activemap/slam/mapping/border_leads.hpp"

#include <cmath>
#include <limits>

namespace activemap::slam {

BorderLeads::BorderLeads(double merge_radius_m) : merge_radius_m_(merge_radius_m) {}

void BorderLeads::add(const std::string& class_name, const std::vector<Eigen::Vector3d>& points_world) {
  if (points_world.empty()) return;
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector3d hi = -lo;
  for (const auto& p : points_world) {
    if (!p.allFinite()) return;
    c += p;
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  c /= static_cast<double>(points_world.size());
  for (BorderLead& l : leads_) {
    if (l.class_name != class_name || (l.centre - c).norm() > merge_radius_m_) continue;
    l.centre = (l.centre * l.sightings + c) / (l.sightings + 1);
    l.min = l.min.cwiseMin(lo);
    l.max = l.max.cwiseMax(hi);
    ++l.sightings;
    return;
  }
  BorderLead l;
  l.id = next_id_++;
  l.class_name = class_name;
  l.centre = c;
  l.min = lo;
  l.max = hi;
  l.sightings = 1;
  leads_.push_back(l);
}

std::vector<BorderLead> BorderLeads::open(const ObjectMap& map, double margin_m) const {
  std::vector<BorderLead> out;
  for (const BorderLead& l : leads_) {
    bool explained = false;
    for (const MapObject& o : map.objects) explained = explained || footprint_holds(o, l.centre, margin_m);
    if (!explained) out.push_back(l);
  }
  return out;
}

}  // namespace activemap::slam
