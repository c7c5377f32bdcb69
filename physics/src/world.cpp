// Skeleton of physics::World (issue 7); the Bullet implementation follows.
#include "activemap/physics/world.hpp"

#include <stdexcept>

namespace activemap::physics {

struct World::Impl {
  WorldConfig config;
  std::vector<BodyId> fallen;
};

namespace {
[[noreturn]] void not_yet() { throw std::logic_error("physics::World: not implemented yet"); }
}  // namespace

World::World(const WorldConfig& config) : impl_(std::make_unique<Impl>()) { impl_->config = config; }
World::~World() = default;
void World::set_desk(const slam::TablePlane&) { not_yet(); }
void World::sync_map(const slam::ObjectMap&) { not_yet(); }
BodyId World::add_virtual_body(const VirtualBodyShape&, double, const Eigen::Isometry3d&, bool) { not_yet(); }
void World::remove_body(BodyId) { not_yet(); }
void World::set_body_pose(BodyId, const Eigen::Isometry3d&) { not_yet(); }
bool World::has_body(BodyId) const { not_yet(); }
std::vector<BodyId> World::virtual_bodies() const { not_yet(); }
void World::step(double) { not_yet(); }
double World::time_s() const { not_yet(); }
long World::internal_steps() const { not_yet(); }
Eigen::Isometry3d World::T_world_body(BodyId) const { not_yet(); }
Eigen::Isometry3d World::T_world_body_latest(BodyId) const { not_yet(); }
Eigen::Vector3d World::linear_velocity(BodyId) const { not_yet(); }
Eigen::Vector3d World::angular_velocity(BodyId) const { not_yet(); }
Eigen::Vector3d World::centre_of_mass_world(BodyId) const { not_yet(); }
double World::mass_kg(BodyId) const { not_yet(); }
double World::volume_m3(BodyId) const { not_yet(); }
double World::kinetic_energy_J() const { not_yet(); }
double World::potential_energy_J() const { not_yet(); }
void World::on_contact(std::function<void(const Contact&)>) { not_yet(); }
double World::max_penetration_m() const { not_yet(); }
const std::vector<BodyId>& World::fallen_bodies() const { return impl_->fallen; }

}  // namespace activemap::physics
