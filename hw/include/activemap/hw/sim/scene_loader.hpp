#pragma once
// Loads and validates a scene file (YAML). Every problem is reported with file:line and
// what is wrong: unknown key, wrong type or value, overlapping objects, object off the
// desk, missing texture / mesh / URDF.
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "activemap/hw/sim/scene.hpp"

namespace activemap::hw::sim {

struct SceneError {
  std::filesystem::path file;
  int line = 0;  // 1-based; 0 when the error concerns the whole file
  std::string message;
  std::string str() const;  // "file:line: message"
};

struct SceneLoadResult {
  std::optional<Scene> scene;  // set only when errors is empty
  std::vector<SceneError> errors;
};

SceneLoadResult load_scene(const std::filesystem::path& file);

// Same, but throws SceneLoadFailure listing every error.
class SceneLoadFailure : public std::runtime_error {
 public:
  explicit SceneLoadFailure(std::vector<SceneError> errors);
  const std::vector<SceneError>& errors() const { return errors_; }

 private:
  std::vector<SceneError> errors_;
};
Scene load_scene_or_throw(const std::filesystem::path& file);

// The `detector:` section of a preset file (assets/detector/realistic.yaml); throws
// SceneLoadFailure with file:line on an unreadable file or a bad value.
DetectorSpec load_detector_preset(const std::filesystem::path& file);

}  // namespace activemap::hw::sim
