#include "activemap/slam/map/map_json.hpp"

#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>

#include "activemap/slam/io/atomic_file.hpp"
#include "activemap/slam/io/input_limits.hpp"
#include "activemap/slam/io/regular_file.hpp"

namespace activemap::slam {

namespace {
using nlohmann::json;

constexpr const char* kMapFormatName = "activemap.object_map";
constexpr int kMapFormatVersion = 1;
constexpr int kMaxMapJsonDepth = 16;  // map.json nests 4 levels deep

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

std::string number(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

// An optional number field in [lo, hi]; 0 when absent.
double read_optional_number(const json& j, const char* key, const std::string& where, double lo, double hi) {
  if (!j.contains(key)) return 0.0;
  const json& v = j[key];
  if (!v.is_number() || !(v.get<double>() >= lo && v.get<double>() <= hi))
    throw MapFormatError(where + ": '" + key + "' must be a number in [" + number(lo) + ", " + number(hi) +
                         "], found " + v.dump());
  return v.get<double>();
}

// An optional integer field; 0 when absent.
int64_t read_optional_integer(const json& j, const char* key, const std::string& where) {
  if (!j.contains(key)) return 0;
  const json& v = j[key];
  if (!v.is_number_integer()) throw MapFormatError(where + ": '" + key + "' must be an integer, found " + v.dump());
  if (v.is_number_unsigned() && v.get<uint64_t>() > static_cast<uint64_t>(std::numeric_limits<int64_t>::max()))
    return std::numeric_limits<int64_t>::max();
  return v.get<int64_t>();
}
}  // namespace

std::string object_map_to_json(const ObjectMap& map) {
  json j;
  j["format"] = kMapFormatName;
  j["version"] = kMapFormatVersion;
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
    // Nesting deeper than any map needs is refused before it costs stack or memory.
    bool too_deep = false;
    j = json::parse(text, [&](int depth, json::parse_event_t event, json&) {
      if ((event == json::parse_event_t::object_start || event == json::parse_event_t::array_start) &&
          depth > kMaxMapJsonDepth)
        too_deep = true;
      return !too_deep;
    });
    if (too_deep)
      throw MapFormatError(source + ": nesting deeper than " + std::to_string(kMaxMapJsonDepth) +
                           " levels (not a map.json)");
  } catch (const json::exception& e) {
    throw MapFormatError(source + ": not JSON: " + e.what());
  }
  if (!j.is_object() || !j.contains("objects") || !j["objects"].is_array())
    throw MapFormatError(source + ": missing 'objects' list");
  if (j.contains("format") && !(j["format"].is_string() && j["format"].get<std::string>() == kMapFormatName))
    throw MapFormatError(source + ": 'format' must be \"" + std::string(kMapFormatName) + "\", found " +
                         j["format"].dump());
  if (j.contains("version") &&
      !(j["version"].is_number_integer() && j["version"].get<int64_t>() == kMapFormatVersion))
    throw MapFormatError(source + ": 'version' must be " + std::to_string(kMapFormatVersion) +
                         " (this program reads version " + std::to_string(kMapFormatVersion) + "), found " +
                         j["version"].dump());
  if (j["objects"].size() > io::kMaxMapObjects)
    throw MapFormatError(source + ": " + std::to_string(j["objects"].size()) + " objects, more than the limit of " +
                         std::to_string(io::kMaxMapObjects));
  ObjectMap map;
  if (j.contains("table_plane")) {
    if (!j["table_plane"].is_object()) throw MapFormatError(source + ": table_plane must be an object");
    map.table.normal = read_vec3(j["table_plane"], "normal", source + ": table_plane");
    if (map.table.normal.norm() < 1e-9) throw MapFormatError(source + ": table_plane.normal is zero");
    map.table.normal.normalize();
    if (!j["table_plane"].contains("d") || !j["table_plane"]["d"].is_number())
      throw MapFormatError(source + ": table_plane.d must be a number");
    map.table.d = j["table_plane"]["d"].get<double>();
    if (!(std::abs(map.table.d) <= io::kMaxWorldCoordinate_m))
      throw MapFormatError(source + ": table_plane.d must be a finite number within +-" +
                           number(io::kMaxWorldCoordinate_m) + " m, found " + j["table_plane"]["d"].dump());
  }
  map.objects.reserve(j["objects"].size());
  for (size_t i = 0; i < j["objects"].size(); ++i) {
    const json& jo = j["objects"][i];
    const std::string where = source + ": objects[" + std::to_string(i) + "]";
    if (!jo.is_object()) throw MapFormatError(where + ": not an object");
    MapObject o;
    if (!jo.contains("id") || !jo["id"].is_number_integer()) throw MapFormatError(where + ": 'id' must be an integer");
    const int64_t id = jo["id"].get<int64_t>();
    if (id < 0 || id > std::numeric_limits<int>::max())
      throw MapFormatError(where + ": 'id' must be an integer in [0, " +
                           std::to_string(std::numeric_limits<int>::max()) + "], found " + jo["id"].dump());
    o.id = static_cast<int>(id);
    if (!jo.contains("class") || !jo["class"].is_string()) throw MapFormatError(where + ": 'class' must be text");
    o.class_name = jo["class"].get<std::string>();
    const auto shape = jo.contains("shape") && jo["shape"].is_string()
                           ? parse_object_shape(jo["shape"].get<std::string>())
                           : std::nullopt;
    if (!shape || *shape == ObjectShape::unknown) throw MapFormatError(where + ": 'shape' must be cuboid or cylinder");
    o.shape = *shape;
    o.centre = read_vec3(jo, "centre", where);
    if (o.centre.cwiseAbs().maxCoeff() > io::kMaxWorldCoordinate_m)
      throw MapFormatError(where + ": 'centre' must lie within +-" + number(io::kMaxWorldCoordinate_m) +
                           " m of the base, found " + jo["centre"].dump());
    o.rpy = read_vec3(jo, "rpy", where);
    if (o.rpy.cwiseAbs().maxCoeff() > 100.0)
      throw MapFormatError(where + ": 'rpy' must be angles in radians (|angle| <= 100), found " + jo["rpy"].dump());
    o.half_extents = read_vec3(jo, "half_extents", where);
    if (o.half_extents.minCoeff() <= 0.0) throw MapFormatError(where + ": half_extents must be > 0");
    if (o.half_extents.maxCoeff() > 0.5 * io::kMaxObjectSize_m)
      throw MapFormatError(where + ": half_extents must be at most " + number(0.5 * io::kMaxObjectSize_m) +
                           " m, found " + jo["half_extents"].dump());
    const int64_t observations = read_optional_integer(jo, "observations", where);
    if (observations < 0 || observations > std::numeric_limits<int>::max())
      throw MapFormatError(where + ": 'observations' must be a count >= 0, found " + jo["observations"].dump());
    o.observations = static_cast<int>(observations);
    const int64_t class_votes = read_optional_integer(jo, "class_votes", where);
    if (class_votes < 0 || class_votes > observations)
      throw MapFormatError(where + ": 'class_votes' must be a count from 0 to 'observations' (" +
                           std::to_string(observations) + "), found " + jo["class_votes"].dump());
    o.class_votes = static_cast<int>(class_votes);
    o.entropy = read_optional_number(jo, "entropy", where, 0.0, 1e9);
    o.completeness = read_optional_number(jo, "completeness", where, 0.0, 1.0);
    if (jo.contains("covariance_row_major")) {
      const json& c = jo["covariance_row_major"];
      if (!c.is_array() || c.size() != 81) throw MapFormatError(where + ": covariance_row_major needs 81 numbers");
      Eigen::Matrix<double, 9, 9> m;
      for (int r = 0; r < 9; ++r)
        for (int k = 0; k < 9; ++k) {
          const json& v = c[static_cast<size_t>(9 * r + k)];
          if (!v.is_number()) throw MapFormatError(where + ": covariance_row_major needs 81 numbers");
          m(r, k) = v.get<double>();
        }
      if (!m.allFinite()) throw MapFormatError(where + ": covariance_row_major is not finite");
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
  std::string text;
  try {
    text = io::read_regular_file(file, io::kMaxTextFileBytes, "a map.json");
  } catch (const io::FileInputError& e) {
    throw MapFormatError(e.what());
  }
  return object_map_from_json(text, file.string());
}

}  // namespace activemap::slam
