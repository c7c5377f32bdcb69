#include "activemap/pipeline/truth_objects.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <set>
#include <sstream>

namespace activemap::pipeline {

namespace {

constexpr double kDegToRad = M_PI / 180.0;

// "file:line: " for a node that has a mark.
std::string at(const std::filesystem::path& file, const YAML::Node& node) {
  std::string s = file.string();
  const YAML::Mark m = node.Mark();
  if (m.line >= 0) s += ":" + std::to_string(m.line + 1);
  return s + ": ";
}

// One object's fields, read with the errors naming the object.
class ObjectReader {
 public:
  ObjectReader(const std::filesystem::path& file, const YAML::Node& node, std::string where)
      : file_(file), node_(node), where_(std::move(where)) {}

  Status error(const YAML::Node& n, const std::string& what) const {
    return Status::bad_input(at(file_, n ? n : node_) + where_ + ": " + what);
  }

  Status known_keys(const std::set<std::string>& keys) const {
    for (const auto& kv : node_) {
      const std::string k = kv.first.as<std::string>("");
      if (!keys.count(k)) {
        std::string list;
        for (const auto& key : keys) list += (list.empty() ? "" : ", ") + key;
        return error(kv.first, "unknown key '" + k + "' (known: " + list + ")");
      }
    }
    return {};
  }

  Status text(const char* key, bool required, std::string* out) const {
    const YAML::Node n = node_[key];
    if (!n) return required ? error(node_, std::string("missing field '") + key + "'") : Status();
    if (!n.IsScalar() || n.Scalar().empty())
      return error(n, std::string(key) + ": expected a word");
    *out = n.Scalar();
    return {};
  }

  Status number(const YAML::Node& n, const std::string& what, double* out) const {
    double v = 0.0;
    try {
      if (!n.IsScalar()) return error(n, what + ": expected a number");
      v = n.as<double>();
    } catch (const YAML::Exception&) {
      return error(n, what + ": '" + n.Scalar() + "' is not a number");
    }
    if (!std::isfinite(v)) return error(n, what + ": not a finite number (" + n.Scalar() + ")");
    *out = v;
    return {};
  }

  // A list of `sizes` numbers (one of them).
  Status numbers(const char* key, std::initializer_list<size_t> sizes,
                 std::vector<double>* out) const {
    const YAML::Node n = node_[key];
    if (!n) return error(node_, std::string("missing field '") + key + "'");
    bool size_ok = false;
    for (size_t s : sizes) size_ok = size_ok || (n.IsSequence() && n.size() == s);
    if (!size_ok) {
      std::string counts;
      for (size_t s : sizes) counts += (counts.empty() ? "" : " or ") + std::to_string(s);
      return error(n, std::string(key) + ": expected a list of " + counts + " numbers");
    }
    out->assign(n.size(), 0.0);
    for (size_t i = 0; i < n.size(); ++i)
      if (Status s = number(n[i], std::string(key) + "[" + std::to_string(i) + "]", &(*out)[i]); !s)
        return s;
    return {};
  }

  const YAML::Node& node() const { return node_; }

 private:
  const std::filesystem::path& file_;
  YAML::Node node_;
  std::string where_;
};

Result<slam::eval::ObjectSolid> read_object(const std::filesystem::path& file,
                                            const YAML::Node& node, size_t index) {
  std::string where = "objects[" + std::to_string(index) + "]";
  if (!node.IsMap())
    return Status::bad_input(at(file, node) + where +
                             ": expected a mapping (class, shape, centre, size, ...)");
  std::string name, class_name, shape;
  if (const YAML::Node n = node["name"]; n && n.IsScalar())
    where += " (" + n.Scalar() + ")";
  else if (const YAML::Node c = node["class"]; c && c.IsScalar())
    where += " (" + c.Scalar() + ")";
  const ObjectReader r(file, node, where);
  if (Status s =
          r.known_keys({"name", "class", "shape", "centre", "yaw_deg", "yaw_rad", "size", "note"});
      !s)
    return s;
  if (Status s = r.text("name", false, &name); !s) return s;
  if (Status s = r.text("class", true, &class_name); !s) return s;
  if (Status s = r.text("shape", true, &shape); !s) return s;
  if (shape != "cuboid" && shape != "cylinder")
    return r.error(node["shape"], "shape: unknown shape '" + shape + "' (cuboid or cylinder)");
  if (name.empty()) name = class_name + "_" + std::to_string(index);
  std::vector<double> centre, size;
  if (Status s = r.numbers("centre", {3}, &centre); !s) return s;
  const Eigen::Vector3d c(centre[0], centre[1], centre[2]);
  const bool cylinder = shape == "cylinder";
  if (Status s = r.numbers(
          "size", cylinder ? std::initializer_list<size_t>{2, 3} : std::initializer_list<size_t>{3},
          &size);
      !s)
    return s;
  for (size_t i = 0; i < size.size(); ++i)
    if (!(size[i] > 0.0)) {
      char value[32];
      std::snprintf(value, sizeof value, "%g", size[i]);
      return r.error(node["size"], "size[" + std::to_string(i) + "]: " + value +
                                       " m: every extent must be positive");
    }
  if (cylinder) {
    if (node["yaw_deg"] || node["yaw_rad"])
      return r.error(node["yaw_deg"] ? node["yaw_deg"] : node["yaw_rad"], "a cylinder has no yaw");
    if (size.size() == 3 && std::abs(size[0] - size[1]) > 1e-9)
      return r.error(node["size"],
                     "size: a cylinder's is [d, h] or [d, d, h], not two different diameters");
    const double d = size[0], h = size.back();
    return slam::eval::ObjectSolid::cylinder(name, class_name, c, d / 2.0, h / 2.0);
  }
  if (node["yaw_deg"] && node["yaw_rad"])
    return r.error(node["yaw_rad"], "give yaw_deg or yaw_rad, not both");
  if (!node["yaw_deg"] && !node["yaw_rad"])
    return r.error(node, "missing field 'yaw_deg' (or 'yaw_rad') of a cuboid");
  double yaw = 0.0;
  if (node["yaw_deg"]) {
    if (Status s = r.number(node["yaw_deg"], "yaw_deg", &yaw); !s) return s;
    yaw *= kDegToRad;
  } else if (Status s = r.number(node["yaw_rad"], "yaw_rad", &yaw); !s) {
    return s;
  }
  return slam::eval::ObjectSolid::cuboid(name, class_name, c, yaw,
                                         Eigen::Vector3d(size[0], size[1], size[2]) / 2.0);
}

}  // namespace

Result<TruthObjects> parse_truth_objects(const std::string& yaml_text,
                                         const std::filesystem::path& file) {
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::Exception& e) {
    return Status::bad_input(file.string() + ":" + std::to_string(e.mark.line + 1) +
                             ": YAML syntax error: " + e.msg);
  }
  if (!root.IsMap())
    return Status::bad_input(file.string() + ": expected a mapping with 'objects' (a list)");
  for (const auto& kv : root) {
    const std::string k = kv.first.as<std::string>("");
    if (k != "objects" && k != "frame")
      return Status::bad_input(at(file, kv.first) + "unknown key '" + k +
                               "' (known: frame, objects)");
  }
  const YAML::Node objects = root["objects"];
  if (!objects)
    return Status::bad_input(file.string() + ": missing field 'objects' (a list of true objects)");
  if (!objects.IsSequence())
    return Status::bad_input(at(file, objects) + "objects: expected a list");
  TruthObjects t;
  t.file = file;
  std::set<std::string> names;
  for (size_t i = 0; i < objects.size(); ++i) {
    auto solid = read_object(file, objects[i], i);
    if (!solid) return solid.status();
    if (!names.insert(solid->name).second)
      return Status::bad_input(at(file, objects[i]) + "objects[" + std::to_string(i) +
                               "]: duplicate name '" + solid->name + "'");
    t.solids.push_back(std::move(*solid));
  }
  return t;
}

Result<TruthObjects> read_truth_objects(const std::filesystem::path& file) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec))
    return Status::bad_input(file.string() + ": not a readable file");
  if (std::filesystem::file_size(file, ec) > (1u << 20))
    return Status::bad_input(file.string() + ": over 1 MiB: not a truth file");
  std::ifstream in(file);
  if (!in.is_open()) return Status::bad_input(file.string() + ": cannot be opened");
  std::stringstream ss;
  ss << in.rdbuf();
  return parse_truth_objects(ss.str(), file);
}

}  // namespace activemap::pipeline
