#pragma once
// What each virtual body of an AR run touched: ever (`touched`) and during the last frame's
// physics steps (`touching`, cleared by new_frame()). Shared by the simulated and the
// recorded AR paths (ar_command.cpp, ar_recorded.cpp) for their end-of-run report.
#include <algorithm>
#include <map>
#include <set>

#include "activemap/physics/world.hpp"

namespace activemap::app {

class BodyContacts {
 public:
  // Records every contact the world reports from now on.
  void attach(physics::World& world) {
    world.on_contact([this](const physics::Contact& c) { record(c); });
  }
  // For a caller with a contact callback of its own (the world keeps one): pass them on.
  void record(const physics::Contact& c) {
    for (auto* m : {&touched_, &touching_}) {
      (*m)[c.a].insert(c.b);
      (*m)[c.b].insert(c.a);
    }
  }
  void new_frame() { touching_.clear(); }
  bool ever_hit_map(physics::BodyId id) const { return any_map(touched_, id); }
  bool ever_touched(physics::BodyId id, physics::BodyId other) const {
    auto it = touched_.find(id);
    return it != touched_.end() && it->second.count(other) > 0;
  }
  bool touching_map(physics::BodyId id) const { return any_map(touching_, id); }

 private:
  using Log = std::map<physics::BodyId, std::set<physics::BodyId>>;
  static bool any_map(const Log& log, physics::BodyId id) {
    auto it = log.find(id);
    return it != log.end() && std::any_of(it->second.begin(), it->second.end(), physics::is_map_body);
  }
  Log touched_, touching_;
};

}  // namespace activemap::app
