#include "activemap/pipeline/options_io.hpp"

#include <filesystem>

#include "activemap/pipeline/config_fields.hpp"
#include "options_fields.hpp"

namespace activemap::pipeline {


nlohmann::json to_json(const ExplorationOptions& o) { return write_fields(o); }
nlohmann::json to_json(const MappingOptions& o) { return write_fields(o); }
nlohmann::json to_json(const TrackedPoseOptions& o) { return write_fields(o); }
nlohmann::json to_json(const TrajectoryPoseOptions& o) { return write_fields(o); }
nlohmann::json to_json(const PickSessionOptions& o) { return write_fields(o); }
nlohmann::json to_json(const PlaceSessionOptions& o) { return write_fields(o); }

Status apply_yaml(const YAML::Node& m, const std::string& f, ExplorationOptions* o) { return read_fields(m, f, o); }
Status apply_yaml(const YAML::Node& m, const std::string& f, MappingOptions* o) { return read_fields(m, f, o); }
Status apply_yaml(const YAML::Node& m, const std::string& f, TrackedPoseOptions* o) { return read_fields(m, f, o); }
Status apply_yaml(const YAML::Node& m, const std::string& f, TrajectoryPoseOptions* o) { return read_fields(m, f, o); }

Result<YAML::Node> load_config_file(const std::string& file) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec)) return Status::bad_input(file + ": not a readable file");
  if (std::filesystem::file_size(file, ec) > (16u << 20)) return Status::bad_input(file + ": over 16 MiB: not a config file");
  YAML::Node root;
  try {
    root = YAML::LoadFile(file);
  } catch (const YAML::Exception& e) {
    return Status::bad_input(file + ":" + std::to_string(e.mark.line + 1) + ": " + e.msg);
  }
  if (!root.IsMap()) return Status::bad_input(file + ": expected a mapping of options");
  // A run.json: the options are its "config".
  if (root["command"] && root["argv"]) {
    const YAML::Node c = root["config"];
    if (!c || !c.IsMap()) return Status::bad_input(file + ": a run.json without a \"config\" object (an older run?)");
    return c;
  }
  return root;
}

}  // namespace activemap::pipeline
