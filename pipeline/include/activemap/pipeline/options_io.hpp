#pragma once
// The sessions' options as data (docs/pipeline.md, "Options and --config"). Each options
// struct names its fields once (options_fields.hpp); from that one list come the JSON of
// run.json's "config" and the reading of a YAML (or JSON) config file, so that a run can be
// repeated from its own run.json. Reading sets only the fields a mapping names; unknown
// keys and values of the wrong type are bad input with the file and line.
#include <yaml-cpp/yaml.h>

#include <nlohmann/json.hpp>
#include <string>

#include "activemap/pipeline/config_fields.hpp"
#include "activemap/pipeline/exploration_session.hpp"
#include "activemap/pipeline/mapping_session.hpp"
#include "activemap/pipeline/pick_session.hpp"
#include "activemap/pipeline/place_session.hpp"
#include "activemap/pipeline/pose_source.hpp"
#include "activemap/slam/status.hpp"

namespace activemap::pipeline {

nlohmann::json to_json(const ExplorationOptions& o);
nlohmann::json to_json(const MappingOptions& o);
nlohmann::json to_json(const TrackedPoseOptions& o);
nlohmann::json to_json(const TrajectoryPoseOptions& o);
nlohmann::json to_json(const PickSessionOptions& o);   // the session's own values and the planner's main ones
nlohmann::json to_json(const PlaceSessionOptions& o);

// `mapping` must be a YAML mapping; `file` names it in errors.
Status apply_yaml(const YAML::Node& mapping, const std::string& file, ExplorationOptions* o);
Status apply_yaml(const YAML::Node& mapping, const std::string& file, MappingOptions* o);
Status apply_yaml(const YAML::Node& mapping, const std::string& file, TrackedPoseOptions* o);
Status apply_yaml(const YAML::Node& mapping, const std::string& file, TrajectoryPoseOptions* o);

// Reads a config file: YAML, or the JSON of a run.json (whose "config" object is taken).
// Bad input when it cannot be read or parsed, is not a mapping, or has no "config" in a
// run.json.
Result<YAML::Node> load_config_file(const std::string& file);

// A command's config file (load_config_file) read into `o` by its field list
// (config_fields.hpp: the fields the file names are set, the rest kept).
template <class Options>
Status read_config_file(const std::string& file, Options* o) {
  auto root = load_config_file(file);
  if (!root) return root.status();
  return read_fields(*root, file, o);
}

}  // namespace activemap::pipeline
