#include "activemap/pipeline/manipulation_events.hpp"

namespace activemap::pipeline {

const char* manipulation_event_name(ManipulationEvent::Kind kind) {
  switch (kind) {
    case ManipulationEvent::Kind::grasp_started: return "grasp started";
    case ManipulationEvent::Kind::grasp_held: return "grasp held";
    case ManipulationEvent::Kind::grasp_failed: return "grasp failed";
    case ManipulationEvent::Kind::placed: return "placed";
    case ManipulationEvent::Kind::put_away: return "put away";
  }
  return "?";
}

}  // namespace activemap::pipeline
