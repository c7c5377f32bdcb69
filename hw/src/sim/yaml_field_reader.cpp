#include "yaml_field_reader.hpp"

#include <cmath>
#include <sstream>

namespace activemap::hw::sim {

namespace {
std::string scalar_text(const YAML::Node& n) {
  if (n.IsScalar()) return "'" + n.Scalar() + "'";
  if (n.IsSequence()) return "a list";
  if (n.IsMap()) return "a mapping";
  return "nothing";
}
}  // namespace

YamlFieldReader::YamlFieldReader(const YAML::Node& map, std::string where,
                                 const std::filesystem::path& file,
                                 std::vector<SceneError>* errors)
    : map_(map), where_(std::move(where)), file_(file), errors_(errors) {
  is_map_ = map_.IsMap();
  if (!is_map_) error(line(), where_ + ": expected a mapping of keys, got " + scalar_text(map_));
}

int YamlFieldReader::line() const { return map_.Mark().line >= 0 ? map_.Mark().line + 1 : 0; }

int YamlFieldReader::line_of(const std::string& key) const {
  if (is_map_) {
    for (auto it = map_.begin(); it != map_.end(); ++it) {
      if (it->first.Scalar() == key) {
        const auto m = it->second.Mark();
        if (m.line >= 0) return m.line + 1;
        return it->first.Mark().line + 1;
      }
    }
  }
  return line();
}

bool YamlFieldReader::has(const std::string& key) const {
  if (!is_map_) return false;
  const YAML::Node& m = map_;
  return static_cast<bool>(m[key]);
}

YAML::Node YamlFieldReader::node(const std::string& key) {
  known_.insert(key);
  if (!is_map_) return YAML::Node();
  const YAML::Node& m = map_;  // const access never inserts the key
  return m[key];
}

void YamlFieldReader::error(int line, const std::string& message) {
  errors_->push_back(SceneError{file_, line, message});
}

std::optional<double> YamlFieldReader::to_double(const YAML::Node& n, const std::string& key) {
  if (!n.IsScalar()) {
    error(key, where_ + "." + key + ": expected a number, got " + scalar_text(n));
    return std::nullopt;
  }
  double v = 0.0;
  if (!YAML::convert<double>::decode(n, v) || !std::isfinite(v)) {
    error(key, where_ + "." + key + ": expected a finite number, got " + scalar_text(n));
    return std::nullopt;
  }
  return v;
}

bool YamlFieldReader::read_double(const std::string& key, double* out, bool required,
                                  std::optional<double> min, std::optional<double> max) {
  const YAML::Node n = node(key);
  if (!n) {
    if (required) error(line(), where_ + ": missing required key '" + key + "'");
    return false;
  }
  const auto v = to_double(n, key);
  if (!v) return false;
  if ((min && *v < *min) || (max && *v > *max)) {
    std::ostringstream s;
    s << where_ << "." << key << ": " << *v << " is out of range";
    if (min && max) s << " [" << *min << ", " << *max << "]";
    else if (min) s << " (must be >= " << *min << ")";
    else s << " (must be <= " << *max << ")";
    error(key, s.str());
    return false;
  }
  *out = *v;
  return true;
}

bool YamlFieldReader::read_int(const std::string& key, int* out, bool required,
                               std::optional<int> min, std::optional<int> max) {
  const YAML::Node n = node(key);
  if (!n) {
    if (required) error(line(), where_ + ": missing required key '" + key + "'");
    return false;
  }
  int v = 0;
  if (!n.IsScalar() || !YAML::convert<int>::decode(n, v)) {
    error(key, where_ + "." + key + ": expected an integer, got " + scalar_text(n));
    return false;
  }
  if ((min && v < *min) || (max && v > *max)) {
    std::ostringstream s;
    s << where_ << "." << key << ": " << v << " is out of range";
    if (min) s << " (min " << *min << ")";
    if (max) s << " (max " << *max << ")";
    error(key, s.str());
    return false;
  }
  *out = v;
  return true;
}

bool YamlFieldReader::read_u64(const std::string& key, uint64_t* out, bool required) {
  const YAML::Node n = node(key);
  if (!n) {
    if (required) error(line(), where_ + ": missing required key '" + key + "'");
    return false;
  }
  uint64_t v = 0;
  if (!n.IsScalar() || n.Scalar().starts_with("-") || !YAML::convert<uint64_t>::decode(n, v)) {
    error(key, where_ + "." + key + ": expected a non-negative integer, got " + scalar_text(n));
    return false;
  }
  *out = v;
  return true;
}

bool YamlFieldReader::read_bool(const std::string& key, bool* out, bool required) {
  const YAML::Node n = node(key);
  if (!n) {
    if (required) error(line(), where_ + ": missing required key '" + key + "'");
    return false;
  }
  bool v = false;
  if (!n.IsScalar() || !YAML::convert<bool>::decode(n, v)) {
    error(key, where_ + "." + key + ": expected true or false, got " + scalar_text(n));
    return false;
  }
  *out = v;
  return true;
}

bool YamlFieldReader::read_string(const std::string& key, std::string* out, bool required) {
  const YAML::Node n = node(key);
  if (!n) {
    if (required) error(line(), where_ + ": missing required key '" + key + "'");
    return false;
  }
  if (!n.IsScalar() || n.Scalar().empty()) {
    error(key, where_ + "." + key + ": expected a non-empty text, got " + scalar_text(n));
    return false;
  }
  *out = n.Scalar();
  return true;
}

bool YamlFieldReader::read_vector(const std::string& key, int count, Eigen::VectorXd* out,
                                  bool required) {
  const YAML::Node n = node(key);
  if (!n) {
    if (required) error(line(), where_ + ": missing required key '" + key + "'");
    return false;
  }
  if (!n.IsSequence() || static_cast<int>(n.size()) != count) {
    error(key, where_ + "." + key + ": expected a list of " + std::to_string(count) +
                   " numbers, got " +
                   (n.IsSequence() ? "a list of " + std::to_string(n.size()) : scalar_text(n)));
    return false;
  }
  Eigen::VectorXd v(count);
  for (int i = 0; i < count; ++i) {
    const auto d = to_double(n[static_cast<size_t>(i)], key);
    if (!d) return false;
    v[i] = *d;
  }
  *out = v;
  return true;
}

bool YamlFieldReader::read_vec2(const std::string& key, Eigen::Vector2d* out, bool required) {
  Eigen::VectorXd v;
  if (!read_vector(key, 2, &v, required)) return false;
  *out = v;
  return true;
}

bool YamlFieldReader::read_vec3(const std::string& key, Eigen::Vector3d* out, bool required) {
  Eigen::VectorXd v;
  if (!read_vector(key, 3, &v, required)) return false;
  *out = v;
  return true;
}

void YamlFieldReader::report_unknown_keys() {
  if (!is_map_) return;
  for (auto it = map_.begin(); it != map_.end(); ++it) {
    const std::string key = it->first.Scalar();
    if (known_.count(key)) continue;
    std::string list;
    for (const auto& k : known_) list += (list.empty() ? "" : ", ") + k;
    error(it->first.Mark().line + 1,
          where_ + ": unknown key '" + key + "' (known keys: " + list + ")");
  }
}

}  // namespace activemap::hw::sim
