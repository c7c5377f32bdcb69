#include "activemap/hw/sim/scene_loader.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <numbers>
#include <set>
#include <sstream>

#include "activemap/hw/asset_paths.hpp"
#include "activemap/hw/sim/obj_mesh_loader.hpp"
#include "activemap/slam/geometry/footprint.hpp"
#include "activemap/slam/io/input_limits.hpp"
#include "activemap/slam/io/regular_file.hpp"
#include "yaml_field_reader.hpp"

namespace activemap::hw::sim {

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
constexpr double kOverlapTolerance = 1e-3;  // m of footprint penetration tolerated

// A value the file gave outside [-limit, limit] (metres) is an error naming the field: a
// desk of 1e30 m is a typo, not a scene.
template <typename Vector>
void check_magnitude(YamlFieldReader& r, const std::string& key, const Vector& v, double limit_m,
                     const char* what) {
  if (!(v.cwiseAbs().maxCoeff() <= limit_m)) {
    std::ostringstream m;
    m << r.where() << "." << key << ": " << what << " must be at most " << limit_m << " m, found "
      << v.cwiseAbs().maxCoeff() << " m";
    r.error(key, m.str());
  }
}

// A pose "[x, y, z, roll, pitch, yaw]" in metres and degrees.
bool read_pose(YamlFieldReader& r, const std::string& key, slam::Isometry3* T) {
  Eigen::VectorXd v;
  if (!r.read_vector(key, 6, &v)) return false;
  *T = slam::pose_from_xyz_rpy(v.head<3>(), v.tail<3>() * kDeg);
  return true;
}

std::filesystem::path read_path(YamlFieldReader& r, const std::string& key,
                                const std::filesystem::path& scene_dir, const char* what,
                                bool required) {
  std::string s;
  if (!r.read_string(key, &s, required)) return {};
  const auto resolved = resolve_asset(s, scene_dir);
  if (resolved.empty())
    r.error(key, r.where() + "." + key + ": " + what + " '" + s +
                     "' not found (looked beside the scene, in " + asset_root().string() +
                     " and in the current folder)");
  return resolved;
}

void read_desk(const YAML::Node& n, const std::filesystem::path& file,
               const std::filesystem::path& dir, std::vector<SceneError>* errors, DeskSpec* desk) {
  YamlFieldReader r(n, "desk", file, errors);
  if (!r.ok()) return;
  r.read_vec2("size", &desk->size);
  if (desk->size.minCoeff() <= 0.0) r.error("size", "desk.size: both extents must be > 0");
  check_magnitude(r, "size", desk->size, slam::io::kMaxDeskSize_m, "each extent");
  r.read_vec2("centre", &desk->centre);
  check_magnitude(r, "centre", desk->centre, slam::io::kMaxWorldCoordinate_m, "each coordinate");
  r.read_double("height", &desk->height, false, -slam::io::kMaxWorldCoordinate_m, slam::io::kMaxWorldCoordinate_m);
  r.read_double("thickness", &desk->thickness, false, 0.001, 1.0);
  r.read_double("texture_tile", &desk->texture_tile_m, false, 0.0, 100.0);
  desk->texture = read_path(r, "texture", dir, "texture", false);
  r.report_unknown_keys();
}

void read_lights(const YAML::Node& n, const std::filesystem::path& file,
                 std::vector<SceneError>* errors, Scene* scene) {
  YamlFieldReader r(n, "lights", file, errors);
  if (!r.ok()) return;
  r.read_double("ambient", &scene->ambient, false, 0.0, 1.0);
  const YAML::Node list = r.node("directional");
  if (list) {
    if (!list.IsSequence()) {
      r.error("directional", "lights.directional: expected a list of lights");
    } else {
      scene->lights.clear();
      if (list.size() > 4) r.error("directional", "lights.directional: at most 4 lights");
      for (size_t i = 0; i < list.size() && i < 4; ++i) {
        YamlFieldReader lr(list[i], "lights.directional[" + std::to_string(i) + "]", file, errors);
        if (!lr.ok()) continue;
        LightSpec l;
        lr.read_vec3("direction", &l.direction, true);
        if (l.direction.norm() < 1e-9) lr.error("direction", lr.where() + ".direction: zero vector");
        else l.direction.normalize();
        lr.read_vec3("colour", &l.colour);
        lr.read_double("intensity", &l.intensity, false, 0.0, 10.0);
        lr.report_unknown_keys();
        scene->lights.push_back(l);
      }
    }
  }
  r.report_unknown_keys();
}

void read_camera(const YAML::Node& n, const std::filesystem::path& file,
                 std::vector<SceneError>* errors, CameraSpec* cam) {
  YamlFieldReader r(n, "camera", file, errors);
  if (!r.ok()) return;
  auto& K = cam->intrinsics;
  r.read_int("width", &K.width, false, 16, 8192);
  r.read_int("height", &K.height, false, 16, 8192);
  r.read_double("fx", &K.fx, false, 1.0);
  r.read_double("fy", &K.fy, false, 1.0);
  r.read_double("cx", &K.cx, false);
  r.read_double("cy", &K.cy, false);
  r.read_double("near", &cam->near_m, false, 1e-4);
  r.read_double("far", &cam->far_m, false, 1e-3);
  if (cam->far_m <= cam->near_m) r.error("far", "camera.far must be greater than camera.near");
  r.report_unknown_keys();
}

void read_noise(const YAML::Node& n, const std::filesystem::path& file,
                std::vector<SceneError>* errors, SensorNoiseSpec* s) {
  YamlFieldReader r(n, "sensor_noise", file, errors);
  if (!r.ok()) return;
  r.read_bool("enabled", &s->enabled);
  Eigen::Vector3d sig;
  if (r.read_vec3("depth_sigma", &sig)) {
    if (sig.x() < 0 || sig.y() < 0) r.error("depth_sigma", "sensor_noise.depth_sigma: a and b must be >= 0");
    s->depth_sigma_a = sig.x();
    s->depth_sigma_b = sig.y();
    s->depth_sigma_z0 = sig.z();
  }
  r.read_double("disparity_step_px", &s->disparity_step_px, false, 0.0, 10.0);
  r.read_double("baseline", &s->baseline_m, false, 1e-3, 1.0);
  r.read_double("min_range", &s->min_range_m, false, 0.0);
  r.read_double("max_range", &s->max_range_m, false, 0.01);
  r.read_double("edge_threshold", &s->edge_threshold_m, false, 0.0);
  r.read_double("edge_threshold_rel", &s->edge_threshold_rel, false, 0.0);
  r.read_double("rgb_sigma", &s->rgb_sigma, false, 0.0, 100.0);
  r.read_u64("seed", &s->seed);
  if (s->max_range_m <= s->min_range_m)
    r.error("max_range", "sensor_noise.max_range must be greater than min_range");
  r.report_unknown_keys();
}

void read_arm(const YAML::Node& n, const std::filesystem::path& file,
              const std::filesystem::path& dir, std::vector<SceneError>* errors, ArmSpec* arm) {
  YamlFieldReader r(n, "arm", file, errors);
  if (!r.ok()) return;
  arm->urdf = read_path(r, "urdf", dir, "URDF", false);
  read_pose(r, "base_pose", &arm->T_world_base);
  arm->has_camera_mount = read_pose(r, "camera_mount", &arm->T_ee_camera);
  const YAML::Node home = r.node("home_joints");
  if (home) {
    if (!home.IsSequence() || home.size() == 0) {
      r.error("home_joints", "arm.home_joints: expected a list of joint angles (degrees)");
    } else {
      Eigen::VectorXd v;
      if (r.read_vector("home_joints", static_cast<int>(home.size()), &v)) {
        arm->home_joints.clear();
        for (int i = 0; i < v.size(); ++i) arm->home_joints.push_back(v[i] * kDeg);
      }
    }
  }
  double noise_deg = arm->encoder_noise_rad / kDeg;
  if (r.read_double("encoder_noise_deg", &noise_deg, false, 0.0, 10.0))
    arm->encoder_noise_rad = noise_deg * kDeg;
  r.read_u64("seed", &arm->seed);
  r.report_unknown_keys();
}

// observer: {eye, target, width, height, fx, fy, cx, cy}; what is not given comes from
// default_observer (the desk and arm already read). cx, cy default to the image centre.
void read_observer(const YAML::Node& n, const std::filesystem::path& file, std::vector<SceneError>* errors,
                   Scene* scene) {
  YamlFieldReader r(n, "observer", file, errors);
  if (!r.ok()) return;
  ObserverSpec& o = scene->observer;
  o.given = true;
  auto& K = o.intrinsics;
  r.read_int("width", &K.width, false, 16, 8192);
  r.read_int("height", &K.height, false, 16, 8192);
  r.read_double("fx", &K.fx, false, 1.0);
  r.read_double("fy", &K.fy, false, 1.0);
  K.cx = 0.5 * (K.width - 1);
  K.cy = 0.5 * (K.height - 1);
  r.read_double("cx", &K.cx, false);
  r.read_double("cy", &K.cy, false);
  const ObserverSpec fallback = default_observer(scene->desk, scene->arm.T_world_base.translation(), K);
  o.eye = fallback.eye;
  o.target = fallback.target;
  const bool has_eye = r.read_vec3("eye", &o.eye);
  const bool has_target = r.read_vec3("target", &o.target);
  if (has_eye) check_magnitude(r, "eye", o.eye, slam::io::kMaxWorldCoordinate_m, "each coordinate");
  if (has_target) check_magnitude(r, "target", o.target, slam::io::kMaxWorldCoordinate_m, "each coordinate");
  if ((o.target - o.eye).norm() < 1e-3) {
    const std::string key = has_eye ? "eye" : has_target ? "target" : "";
    r.error(key.empty() ? r.line() : r.line_of(key),
            "observer: eye and target are less than 1 mm apart (the camera would look nowhere)");
  }
  r.report_unknown_keys();
}

void read_detector(const YAML::Node& n, const std::filesystem::path& file,
                   const std::filesystem::path& dir, std::vector<SceneError>* errors, DetectorSpec* d) {
  YamlFieldReader r(n, "detector", file, errors);
  if (!r.ok()) return;
  r.read_bool("enabled", &d->enabled);
  std::string model;
  if (r.read_string("model", &model)) {
    if (const auto m = parse_detector_model(model)) d->model = *m;
    else r.error("model", "detector.model: '" + model + "' is not jitter, onnx or realistic");
  }
  r.read_bool("masks", &d->masks);
  d->onnx = read_path(r, "onnx", dir, "detector network", false);
  r.read_double("score_threshold", &d->score_threshold, false, 0.0, 1.0);
  const YAML::Node classes = r.node("classes");
  if (classes) {
    if (!classes.IsMap()) {
      r.error("classes", "detector.classes: expected a mapping detector name -> scene class (e.g. book: box)");
    } else {
      d->classes.clear();
      for (auto it = classes.begin(); it != classes.end(); ++it) {
        if (!it->second.IsScalar() || it->second.Scalar().empty())
          r.error(it->second.Mark().line + 1,
                  "detector.classes." + it->first.Scalar() + ": expected a scene class name");
        else d->classes[it->first.Scalar()] = it->second.Scalar();
      }
    }
  }
  r.read_double("miss_rate_small", &d->miss_rate_small, false, 0.0, 1.0);
  r.read_int("small_px", &d->small_px, false, 0, 100000);
  r.read_double("miss_rate_truncated", &d->miss_rate_truncated, false, 0.0, 1.0);
  r.read_double("false_positives_per_image", &d->false_positives_per_image, false, 0.0, 100.0);
  if (r.read_vec2("false_positive_size_px", &d->false_positive_size_px) &&
      (d->false_positive_size_px.x() < 2.0 || d->false_positive_size_px.y() < d->false_positive_size_px.x()))
    r.error("false_positive_size_px", "detector.false_positive_size_px: need 2 <= min <= max");
  Eigen::Vector2d fp_score;
  if (r.read_vec2("false_positive_score", &fp_score)) {
    d->false_positive_score_mean = fp_score.x();
    d->false_positive_score_sigma = fp_score.y();
  }
  Eigen::Vector2d jitter;
  if (r.read_vec2("jitter_px", &jitter)) {
    if (jitter.x() < 0 || jitter.y() < jitter.x())
      r.error("jitter_px", "detector.jitter_px: need 0 <= min <= max");
    d->jitter_min_px = jitter.x();
    d->jitter_max_px = jitter.y();
  }
  r.read_double("miss_rate", &d->miss_rate, false, 0.0, 1.0);
  r.read_double("confusion_rate", &d->confusion_rate, false, 0.0, 1.0);
  Eigen::Vector2d score;
  if (r.read_vec2("score", &score)) {
    d->score_mean = score.x();
    d->score_sigma = score.y();
  }
  r.read_int("min_pixels", &d->min_pixels, false, 1);
  r.read_u64("seed", &d->seed);
  const YAML::Node conf = r.node("confusions");
  if (conf) {
    if (!conf.IsMap()) {
      r.error("confusions", "detector.confusions: expected a mapping class -> [classes]");
    } else {
      d->confusions.clear();
      for (auto it = conf.begin(); it != conf.end(); ++it) {
        std::vector<std::string> alts;
        const YAML::Node alt_list = it->second;
        if (alt_list.IsSequence()) {
          for (size_t k = 0; k < alt_list.size(); ++k)
            if (alt_list[k].IsScalar()) alts.push_back(alt_list[k].Scalar());
        }
        if (alts.empty())
          r.error(it->second.Mark().line + 1,
                  "detector.confusions." + it->first.Scalar() + ": expected a list of classes");
        d->confusions[it->first.Scalar()] = alts;
      }
    }
  }
  if (d->model == DetectorModel::kOnnx && d->onnx.empty() && !r.has("onnx")) {
    std::error_code ec;
    const auto fallback = asset_root() / "detector" / "FastestDet.onnx";
    if (!std::filesystem::is_regular_file(fallback, ec))
      r.error("model", "detector.model: onnx needs the network, " + fallback.string() + " is missing (give onnx: PATH)");
  }
  r.report_unknown_keys();
}

// Which mesh axis points up: x, y, z, -x, -y, -z. Returns the rotation taking it to +z.
std::optional<Eigen::Matrix3d> up_rotation(const std::string& up) {
  Eigen::Vector3d a;
  if (up == "z") a = Eigen::Vector3d::UnitZ();
  else if (up == "-z") a = -Eigen::Vector3d::UnitZ();
  else if (up == "y") a = Eigen::Vector3d::UnitY();
  else if (up == "-y") a = -Eigen::Vector3d::UnitY();
  else if (up == "x") a = Eigen::Vector3d::UnitX();
  else if (up == "-x") a = -Eigen::Vector3d::UnitX();
  else return std::nullopt;
  return Eigen::Quaterniond::FromTwoVectors(a, Eigen::Vector3d::UnitZ()).toRotationMatrix();
}

// Loads the mesh, normalises it and sets the object's ground truth to the mesh's oriented
// bounding box standing on the desk (T_object_mesh, size, yaw).
void prepare_mesh_object(YamlFieldReader& r, const std::string& up, double file_yaw,
                         SceneObject* o) {
  ObjMesh obj;
  try {
    obj = load_obj_mesh(o->mesh);
  } catch (const ObjLoadError& e) {
    r.error("mesh", r.where() + ".mesh: " + e.what());
    return;
  }
  const auto R_up = up_rotation(up);
  if (!R_up) {
    r.error("up", r.where() + ".up: '" + up + "' is not one of x, y, z, -x, -y, -z");
    return;
  }
  Eigen::Affine3d upright = Eigen::Affine3d::Identity();
  upright.linear() = *R_up * o->mesh_scale;
  std::vector<Eigen::Vector2d> xy;
  double zmin = 1e300, zmax = -1e300;
  for (const auto& p : obj.mesh.positions) {
    const Eigen::Vector3d q = upright * p.cast<double>();
    xy.emplace_back(q.x(), q.y());
    zmin = std::min(zmin, q.z());
    zmax = std::max(zmax, q.z());
  }
  const slam::OrientedRect2 rect = slam::min_area_rect(xy);
  const Eigen::Vector3d centre(rect.centre.x(), rect.centre.y(), 0.5 * (zmin + zmax));
  if (o->shape == Shape::kCylinder) {
    const double d = 2.0 * rect.half_extent.maxCoeff();
    o->size = {d, d, zmax - zmin};
  } else {
    o->size = {2.0 * rect.half_extent.x(), 2.0 * rect.half_extent.y(), zmax - zmin};
  }
  if (o->size.minCoeff() < 1e-3) {
    r.error("scale", r.where() + ": the scaled mesh is flat or tiny (size " +
                         std::to_string(o->size.x()) + " x " + std::to_string(o->size.y()) +
                         " x " + std::to_string(o->size.z()) + " m); check scale and up");
    return;
  }
  // object frame <- mesh: undo the box's yaw and centre after making the mesh upright.
  Eigen::Affine3d T = Eigen::Affine3d::Identity();
  T.linear() = Eigen::AngleAxisd(-rect.yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  T = T * Eigen::Translation3d(-centre) * upright;
  o->T_object_mesh = T;
  o->yaw = slam::wrap_angle(file_yaw + rect.yaw);
  if (o->texture.empty()) o->texture = obj.diffuse_texture;
  o->mesh_data = std::make_shared<render::MeshData>(std::move(obj.mesh));
}

void read_object(const YAML::Node& n, size_t index, const std::filesystem::path& file,
                 const std::filesystem::path& dir, std::vector<SceneError>* errors,
                 SceneObject* o) {
  YamlFieldReader r(n, "objects[" + std::to_string(index) + "]", file, errors);
  o->line = r.line();
  if (!r.ok()) return;
  r.read_string("name", &o->name, true);
  r.read_string("class", &o->class_name, true);
  const std::string where = "objects[" + std::to_string(index) + "]" +
                            (o->name.empty() ? "" : " (" + o->name + ")");
  YamlFieldReader rr(n, where, file, errors);  // same mapping, named for messages
  rr.node("name");
  rr.node("class");
  std::string shape;
  const bool has_shape = rr.read_string("shape", &shape);
  if (has_shape) {
    if (shape == "cuboid") o->shape = Shape::kCuboid;
    else if (shape == "cylinder") o->shape = Shape::kCylinder;
    else rr.error("shape", where + ".shape: '" + shape + "' is not cuboid or cylinder");
  }
  rr.read_vec2("position", &o->position, true);
  check_magnitude(rr, "position", o->position, slam::io::kMaxWorldCoordinate_m, "each coordinate");
  double yaw_deg = 0.0;
  rr.read_double("yaw", &yaw_deg, false, -3600.0, 3600.0);
  rr.read_double("mass", &o->mass, false, 1e-4, 100.0);
  rr.read_vec3("colour", &o->colour);
  o->texture = read_path(rr, "texture", dir, "texture", false);
  rr.read_double("texture_tile", &o->texture_tile_m, false, 0.0, 100.0);
  const bool has_mesh = rr.has("mesh");
  if (has_mesh) {
    o->mesh = read_path(rr, "mesh", dir, "mesh", true);
    rr.read_double("scale", &o->mesh_scale, false, 1e-6, 1e6);
    std::string up = "z";
    rr.read_string("up", &up);
    if (rr.has("size")) {
      rr.node("size");
      rr.error("size", where + ": a mesh object takes its size from the mesh; remove 'size' "
                              "(use 'scale')");
    }
    if (!o->mesh.empty()) prepare_mesh_object(rr, up, yaw_deg * kDeg, o);
  } else {
    if (!has_shape && !rr.has("shape"))
      rr.error(rr.line(), where + ": missing required key 'shape' (cuboid or cylinder), or "
                                 "give a 'mesh'");
    rr.read_vec3("size", &o->size, true);
    if (o->size.minCoeff() <= 0.0) rr.error("size", where + ".size: all extents must be > 0");
    check_magnitude(rr, "size", o->size, slam::io::kMaxObjectSize_m, "each extent");
    if (o->shape == Shape::kCylinder && std::abs(o->size.x() - o->size.y()) > 1e-9)
      rr.error("size", where + ".size: a cylinder needs [d, d, h] (equal x and y), got [" +
                           std::to_string(o->size.x()) + ", " + std::to_string(o->size.y()) +
                           ", ...]");
    o->yaw = slam::wrap_angle(yaw_deg * kDeg);
    for (const char* k : {"scale", "up"}) {
      if (rr.has(k)) {
        rr.node(k);
        rr.error(k, where + "." + k + ": only for mesh objects");
      }
    }
  }
  rr.report_unknown_keys();
}

slam::Polygon2 footprint(const SceneObject& o) {
  if (o.shape == Shape::kCylinder) return slam::disc_polygon(o.position, 0.5 * o.size.x());
  return slam::rect_polygon({o.position, o.yaw, 0.5 * o.size.head<2>()});
}

void check_layout(const Scene& s, std::vector<SceneError>* errors) {
  const Eigen::Vector2d lo = s.desk.min_corner(), hi = s.desk.max_corner();
  std::vector<slam::Polygon2> prints;
  for (const auto& o : s.objects) prints.push_back(footprint(o));
  for (size_t i = 0; i < s.objects.size(); ++i) {
    const auto& o = s.objects[i];
    if (!slam::polygon_inside_box(prints[i], lo, hi, 1e-6)) {
      std::ostringstream m;
      m << "object '" << o.name << "' is off the desk: its footprint leaves the desk area x ["
        << lo.x() << ", " << hi.x() << "] y [" << lo.y() << ", " << hi.y() << "] m";
      errors->push_back({s.file, o.line, m.str()});
    }
    for (size_t j = 0; j < i; ++j) {
      if (slam::convex_polygons_overlap(prints[i], prints[j], kOverlapTolerance)) {
        errors->push_back({s.file, o.line,
                           "object '" + o.name + "' overlaps object '" + s.objects[j].name +
                               "' (line " + std::to_string(s.objects[j].line) + ")"});
      }
    }
  }
}

}  // namespace

std::string SceneError::str() const {
  std::string s = file.string();
  if (line > 0) s += ":" + std::to_string(line);
  return s + ": " + message;
}

SceneLoadResult load_scene(const std::filesystem::path& file) {
  SceneLoadResult result;
  auto& errors = result.errors;
  std::error_code ec;
  if (!std::filesystem::exists(file, ec)) {
    errors.push_back({file, 0, "scene file not found"});
    return result;
  }
  YAML::Node root;
  try {
    root = YAML::Load(slam::io::read_regular_file(file, slam::io::kMaxTextFileBytes, "a scene file"));
  } catch (const slam::io::FileInputError& e) {
    // The message names the file already; SceneError::str() puts it in front again.
    const std::string m = e.what();
    const std::string prefix = file.string() + ": ";
    errors.push_back({file, 0, m.rfind(prefix, 0) == 0 ? m.substr(prefix.size()) : m});
    return result;
  } catch (const YAML::ParserException& e) {
    errors.push_back({file, e.mark.line + 1, "YAML syntax error: " + e.msg});
    return result;
  } catch (const YAML::Exception& e) {
    errors.push_back({file, 0, std::string("cannot read: ") + e.what()});
    return result;
  }
  Scene scene;
  scene.file = std::filesystem::absolute(file, ec);
  const std::filesystem::path dir = scene.file.parent_path();
  scene.lights = {LightSpec{{0.3, 0.2, -1.0}, {1, 1, 1}, 0.55}, LightSpec{{-0.4, -0.3, -0.6}, {1, 1, 1}, 0.25}};
  for (auto& l : scene.lights) l.direction.normalize();
  scene.detector.confusions = {{"cup", {"mug"}},   {"mug", {"cup"}},       {"can", {"cup", "bottle"}},
                               {"bottle", {"can"}}, {"bowl", {"cup"}},      {"box", {"book", "block"}},
                               {"book", {"box"}},   {"block", {"box"}}};

  YamlFieldReader top(root, "scene", file, &errors);
  if (!top.ok()) return result;
  if (auto n = top.node("desk")) read_desk(n, file, dir, &errors, &scene.desk);
  if (auto n = top.node("lights")) read_lights(n, file, &errors, &scene);
  if (auto n = top.node("camera")) read_camera(n, file, &errors, &scene.camera);
  if (auto n = top.node("sensor_noise")) read_noise(n, file, &errors, &scene.noise);
  if (auto n = top.node("arm")) read_arm(n, file, dir, &errors, &scene.arm);
  // No arm: or no arm.urdf: the documented default arm (docs/formats.md), the Kinova MICO.
  if (scene.arm.urdf.empty()) scene.arm.urdf = resolve_asset("robot/kinova_mico/urdf/m1n6s200_standalone.urdf", dir);
  if (auto n = top.node("detector")) read_detector(n, file, dir, &errors, &scene.detector);
  if (auto n = top.node("observer")) read_observer(n, file, &errors, &scene);
  else scene.observer = default_observer(scene.desk, scene.arm.T_world_base.translation());
  const YAML::Node objects = top.node("objects");
  if (!objects) {
    top.error(top.line(), "missing required key 'objects' (a list, may be empty: objects: [])");
  } else if (!objects.IsSequence()) {
    top.error("objects", "objects: expected a list of objects");
  } else if (objects.size() > slam::io::kMaxSceneObjects) {
    top.error("objects", "objects: " + std::to_string(objects.size()) + " objects, more than the limit of " +
                             std::to_string(slam::io::kMaxSceneObjects));
  } else {
    std::set<std::string> names;
    for (size_t i = 0; i < objects.size(); ++i) {
      SceneObject o;
      const size_t before = errors.size();
      read_object(objects[i], i, file, dir, &errors, &o);
      if (!o.name.empty() && !names.insert(o.name).second)
        errors.push_back({file, o.line, "duplicate object name '" + o.name + "'"});
      if (errors.size() == before) scene.objects.push_back(std::move(o));
    }
  }
  top.report_unknown_keys();
  check_layout(scene, &errors);  // over the objects that loaded
  if (errors.empty()) result.scene = std::move(scene);
  return result;
}

SceneLoadFailure::SceneLoadFailure(std::vector<SceneError> errors)
    : std::runtime_error([&] {
        std::string s = "invalid scene:";
        for (const auto& e : errors) s += "\n  " + e.str();
        return s;
      }()),
      errors_(std::move(errors)) {}

Scene load_scene_or_throw(const std::filesystem::path& file) {
  SceneLoadResult r = load_scene(file);
  if (!r.scene) throw SceneLoadFailure(std::move(r.errors));
  return std::move(*r.scene);
}

DetectorSpec load_detector_preset(const std::filesystem::path& file) {
  std::vector<SceneError> errors;
  DetectorSpec d;
  try {
    const YAML::Node top =
        YAML::Load(slam::io::read_regular_file(file, slam::io::kMaxTextFileBytes, "a detector preset"));
    const YAML::Node n = top.IsMap() ? top["detector"] : YAML::Node();
    if (!n) errors.push_back({file, 1, "no detector: section"});
    else read_detector(n, file, file.parent_path(), &errors, &d);
  } catch (const slam::io::FileInputError& e) {
    errors.push_back({file, 0, e.what()});
  } catch (const YAML::Exception& e) {
    errors.push_back({file, e.mark.line + 1, std::string("YAML: ") + e.what()});
  }
  if (!errors.empty()) throw SceneLoadFailure(std::move(errors));
  return d;
}

}  // namespace activemap::hw::sim
