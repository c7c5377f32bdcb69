#include "activemap/slam/map/map_json.hpp"

#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "activemap/slam/io/atomic_file.hpp"

namespace activemap::slam {

namespace {
using nlohmann::json;

json vec(const Eigen::Vector3d& v) { return json::array({v.x(), v.y(), v.z()}); }

Eigen::Vector3d read_vec3(const json& j, const char* key, const std::string& where) {
  if (!j.contains(key) || !j[key].is_array() || j[key].size() != 3)
    throw MapFormatError(where + ": '" + key + "' must be a list of 3 numbers");
  Eigen::Vector3d v;
  for (int i = 0; i < 3; ++i) {
    if (!j[key][static_cast<size_t>(i)].is_number())
      throw MapFormatError(where + ": '" + key + "' must be a list of 3 numbers");
    v[i] = j[key][static_cast<size_t>(i)].get<double>();
  }
  if (!v.allFinite()) throw MapFormatError(where + ": '" + key + "' is not finite");
  return v;
}
}  // namespace

std::string object_map_to_json(const ObjectMap& map) {
  json j;
  j["format"] = "activemap.object_map";
  j["version"] = 1;
  j["frame"] = "world = arm base frame, z up, metres, radians";
  j["table_plane"] = {{"normal", vec(map.table.normal)}, {"d", map.table.d}};
  json objs = json::array();
  for (const auto& o : map.objects) {
    const Eigen::Quaterniond q(o.T_world_object().linear());
    json jo = {{"id", o.id},
               {"class", o.class_name},
               {"shape", to_string(o.shape)},
               {"centre", vec(o.centre)},
               {"rpy", vec(o.rpy)},
               {"quaternion_xyzw", {q.x(), q.y(), q.z(), q.w()}},
               {"half_extents", vec(o.half_extents)},
               {"size", vec(2.0 * o.half_extents)},
               {"observations", o.observations},
               {"class_votes", o.class_votes},
               {"entropy", o.entropy},
               {"completeness", o.completeness}};
    if (o.shape == ObjectShape::cylinder) {
      jo["radius"] = o.radius();
      jo["half_height"] = o.half_height();
    }
    if (o.covariance) {
      json c = json::array();
      for (int r = 0; r < 9; ++r)
        for (int k = 0; k < 9; ++k) c.push_back((*o.covariance)(r, k));
      jo["covariance_row_major"] = c;
    }
    objs.push_back(jo);
  }
  j["objects"] = objs;
  return j.dump(2) + "\n";
}

ObjectMap object_map_from_json(const std::string& text, const std::string& source) {
  json j;
  try {
    j = json::parse(text);
  } catch (const json::parse_error& e) {
    throw MapFormatError(source + ": not JSON: " + e.what());
  }
  if (!j.is_object() || !j.contains("objects") || !j["objects"].is_array())
    throw MapFormatError(source + ": missing 'objects' list");
  ObjectMap map;
  if (j.contains("table_plane")) {
    map.table.normal = read_vec3(j["table_plane"], "normal", source + ": table_plane");
    if (map.table.normal.norm() < 1e-9) throw MapFormatError(source + ": table_plane.normal is zero");
    map.table.normal.normalize();
    if (!j["table_plane"].contains("d") || !j["table_plane"]["d"].is_number())
      throw MapFormatError(source + ": table_plane.d must be a number");
    map.table.d = j["table_plane"]["d"].get<double>();
  }
  for (size_t i = 0; i < j["objects"].size(); ++i) {
    const json& jo = j["objects"][i];
    const std::string where = source + ": objects[" + std::to_string(i) + "]";
    if (!jo.is_object()) throw MapFormatError(where + ": not an object");
    MapObject o;
    if (!jo.contains("id") || !jo["id"].is_number_integer()) throw MapFormatError(where + ": 'id' must be an integer");
    o.id = jo["id"].get<int>();
    if (!jo.contains("class") || !jo["class"].is_string()) throw MapFormatError(where + ": 'class' must be text");
    o.class_name = jo["class"].get<std::string>();
    const auto shape = jo.contains("shape") && jo["shape"].is_string()
                           ? parse_object_shape(jo["shape"].get<std::string>())
                           : std::nullopt;
    if (!shape) throw MapFormatError(where + ": 'shape' must be cuboid or cylinder");
    o.shape = *shape;
    o.centre = read_vec3(jo, "centre", where);
    o.rpy = read_vec3(jo, "rpy", where);
    o.half_extents = read_vec3(jo, "half_extents", where);
    if (o.half_extents.minCoeff() <= 0.0) throw MapFormatError(where + ": half_extents must be > 0");
    o.observations = jo.value("observations", 0);
    o.class_votes = jo.value("class_votes", 0);
    o.entropy = jo.value("entropy", 0.0);
    o.completeness = jo.value("completeness", 0.0);
    if (jo.contains("covariance_row_major")) {
      const json& c = jo["covariance_row_major"];
      if (!c.is_array() || c.size() != 81) throw MapFormatError(where + ": covariance_row_major needs 81 numbers");
      Eigen::Matrix<double, 9, 9> m;
      for (int r = 0; r < 9; ++r)
        for (int k = 0; k < 9; ++k) m(r, k) = c[static_cast<size_t>(9 * r + k)].get<double>();
      o.covariance = m;
    }
    map.objects.push_back(std::move(o));
  }
  return map;
}

void write_object_map(const std::filesystem::path& file, const ObjectMap& map) {
  io::write_file_atomic(file, object_map_to_json(map));
}

ObjectMap read_object_map(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw MapFormatError("cannot read " + file.string());
  std::stringstream s;
  s << in.rdbuf();
  return object_map_from_json(s.str(), file.string());
}

}  // namespace activemap::slam
