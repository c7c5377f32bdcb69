#pragma once
// Typed, checked access to the fields of one YAML mapping. Every problem (wrong type,
// bad value, missing required key, unknown key) is appended to an error list with the
// line it is on, so a scene check reports all problems of a file at once.
#include <yaml-cpp/yaml.h>

#include <Eigen/Core>
#include <filesystem>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "activemap/hw/sim/scene_loader.hpp"

namespace activemap::hw::sim {

class YamlFieldReader {
 public:
  // `where` names the mapping in messages, e.g. "desk" or "objects[2] (red_cup)".
  YamlFieldReader(const YAML::Node& map, std::string where, const std::filesystem::path& file,
                  std::vector<SceneError>* errors);

  bool ok() const { return is_map_; }
  int line() const;                      // 1-based line of the mapping
  int line_of(const std::string& key) const;  // line of the key's value (or the mapping)
  bool has(const std::string& key) const;
  YAML::Node node(const std::string& key);  // marks the key as known

  // Each reader marks the key as known. When the key is absent the output is left
  // unchanged (the default) and false is returned; `required` adds an error then.
  bool read_double(const std::string& key, double* out, bool required = false,
                   std::optional<double> min = std::nullopt, std::optional<double> max = std::nullopt);
  bool read_int(const std::string& key, int* out, bool required = false,
                std::optional<int> min = std::nullopt, std::optional<int> max = std::nullopt);
  bool read_u64(const std::string& key, uint64_t* out, bool required = false);
  bool read_bool(const std::string& key, bool* out, bool required = false);
  bool read_string(const std::string& key, std::string* out, bool required = false);
  // A sequence of exactly n numbers.
  bool read_vector(const std::string& key, int n, Eigen::VectorXd* out, bool required = false);
  bool read_vec2(const std::string& key, Eigen::Vector2d* out, bool required = false);
  bool read_vec3(const std::string& key, Eigen::Vector3d* out, bool required = false);

  // Reports every key that no reader asked for, with the list of known keys.
  void report_unknown_keys();

  void error(int line, const std::string& message);
  void error(const std::string& key, const std::string& message) { error(line_of(key), message); }
  const std::string& where() const { return where_; }

 private:
  std::optional<double> to_double(const YAML::Node& n, const std::string& key);

  YAML::Node map_;
  std::string where_;
  std::filesystem::path file_;
  std::vector<SceneError>* errors_;
  std::set<std::string> known_;
  bool is_map_ = false;
};

}  // namespace activemap::hw::sim
