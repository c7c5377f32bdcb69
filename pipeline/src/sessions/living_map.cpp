#include "activemap/pipeline/living_map.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>

namespace activemap::pipeline {
namespace {

slam::MapObject at_pose(slam::MapObject o, const slam::Isometry3& T_world_object) {
  o.centre = T_world_object.translation();
  o.rpy = slam::rpy_from_rotation(T_world_object.linear());
  return o;
}

}  // namespace

LivingMap::LivingMap(MapBuilder& builder, LivingMapOptions options) : builder_(builder), options_(options) {}

ManipulationObserver LivingMap::observer() {
  return [this](const ManipulationEvent& e) { on_event(e); };
}

void LivingMap::on_event(const ManipulationEvent& e) {
  using K = ManipulationEvent::Kind;
  switch (e.kind) {
    case K::grasp_started: {
      Grasp g;
      g.object = e.object;
      g.T_world_ee_grasp = e.T_world_ee_grasp;
      g.T_ee_object = e.T_world_ee_grasp.inverse() * e.object.T_world_object();
      grasp_ = g;
      set_hand(T_world_ee_);
      break;
    }
    case K::grasp_held:
      break;  // it follows the hand already (from the lift on)
    case K::grasp_failed:
      grasp_.reset();
      break;
    case K::placed: {
      const slam::ObjectMap now = builder_.map();
      const slam::MapObject* old = now.find(e.map_id);
      if (!old) {
        spdlog::warn("living map: placed object {} is not in the map", e.map_id);
      } else {
        const slam::Isometry3 T_new_old = e.object.T_world_object() * old->T_world_object().inverse();
        builder_.move_object(e.map_id, T_new_old);
        if (e.container_id >= 0) builder_.set_inside(e.map_id, e.container_id);
        if (e.container_id >= 0) containers_.push_back({e.map_id, e.container_id});
      }
      placed_.push_back(e.map_id);
      grasp_.reset();
      break;
    }
    case K::put_away:
      builder_.remove_object(e.map_id);
      put_away_.push_back(e.map_id);
      grasp_.reset();
      break;
  }
}

void LivingMap::set_hand(const slam::Isometry3& T_world_ee) {
  T_world_ee_ = T_world_ee;
  if (!grasp_) return;
  const Eigen::Vector3d d = T_world_ee.translation() - grasp_->T_world_ee_grasp.translation();
  if (!grasp_->reached && d.norm() <= options_.reach_m) grasp_->reached = true;
  if (grasp_->reached && d.z() > options_.lift_m) grasp_->attached = true;
}

std::optional<slam::MapObject> LivingMap::held() const {
  if (!grasp_ || !grasp_->attached) return std::nullopt;
  return at_pose(grasp_->object, T_world_ee_ * grasp_->T_ee_object);
}

slam::ObjectMap LivingMap::map() const {
  slam::ObjectMap m = builder_.map();
  const auto h = held();
  if (!h) return m;
  m.objects.erase(std::remove_if(m.objects.begin(), m.objects.end(), [&](const slam::MapObject& o) { return o.id == h->id; }),
                  m.objects.end());
  m.objects.push_back(*h);
  return m;
}

int LivingMap::container_of(int id) const {
  for (const auto& [placed, container] : containers_)
    if (placed == id) return container;
  return -1;
}

bool LivingMap::add_frame(const slam::RgbdFrame& frame, const slam::Isometry3& T_world_camera) {
  return builder_.add(frame, T_world_camera, nullptr);
}

}  // namespace activemap::pipeline
