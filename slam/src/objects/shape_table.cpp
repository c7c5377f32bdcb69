#include "activemap/slam/objects/shape_table.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>

#include "activemap/slam/io/input_limits.hpp"
#include "activemap/slam/io/regular_file.hpp"

namespace activemap::slam::objects {

namespace {
std::string where(const std::string& source, const YAML::Mark& mark) {
  return source + ":" + std::to_string(mark.line + 1) + ": error: ";
}
}  // namespace

std::optional<ShapeTable> ShapeTable::load(const std::string& path, std::string* error) {
  std::string text;
  try {
    text = io::read_regular_file(path, io::kMaxTextFileBytes, "a shape table");
  } catch (const io::FileInputError& e) {
    if (error) *error = path + ":0: error: " + e.what();
    return std::nullopt;
  }
  return parse(text, path, error);
}

std::optional<ShapeTable> ShapeTable::parse(const std::string& text, const std::string& source,
                                            std::string* error) {
  auto fail = [&](const YAML::Mark& mark, const std::string& msg) -> std::optional<ShapeTable> {
    if (error) *error = where(source, mark) + msg;
    return std::nullopt;
  };
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    return fail(e.mark, e.msg);
  }
  if (!root.IsMap()) return fail(root.Mark(), "expected a map with the key 'classes'");
  ShapeTable table;
  bool has_classes = false;
  for (const auto& kv : root) {
    const std::string key = kv.first.as<std::string>("");
    if (key != "classes")
      return fail(kv.first.Mark(), "unknown key '" + key + "' (known: classes)");
    has_classes = true;
    const YAML::Node& classes = kv.second;
    if (!classes.IsMap())
      return fail(classes.Mark(), "'classes' must be a map of class name -> cuboid | cylinder");
    for (const auto& c : classes) {
      if (!c.first.IsScalar() || c.first.Scalar().empty())
        return fail(c.first.Mark(), "a class name must be a non-empty string");
      const std::string name = c.first.Scalar();
      if (!c.second.IsScalar())
        return fail(c.second.Mark(),
                    "the shape of class '" + name + "' must be cuboid or cylinder");
      const auto shape = parse_object_shape(c.second.Scalar());
      if (!shape)
        return fail(c.second.Mark(), "unknown shape '" + c.second.Scalar() + "' for class '" +
                                         name + "' (known: cuboid, cylinder)");
      if (!table.table_.emplace(name, *shape).second)
        return fail(c.first.Mark(), "duplicate class '" + name + "'");
    }
  }
  if (!has_classes) return fail(root.Mark(), "missing key 'classes'");
  return table;
}

ObjectShape ShapeTable::lookup(std::string_view class_name) const {
  const auto it = table_.find(std::string(class_name));
  return it == table_.end() ? ObjectShape::unknown : it->second;
}

}  // namespace activemap::slam::objects
