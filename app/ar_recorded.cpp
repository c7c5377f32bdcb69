// activemap ar over recorded frames: read the frames, pose (and map) them, resolve the
// placements on the table plane, then per frame one physics step of the frames' time
// difference and one composite over the recorded colour image. docs/ar.md.
#include "ar_recorded.hpp"

#include <spdlog/spdlog.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <map>
#include <numbers>
#include <set>
#include <sstream>

#include "activemap/physics/world.hpp"
#include "activemap/pipeline/default_assets.hpp"
#include "activemap/pipeline/mapping_session.hpp"
#include "activemap/pipeline/options_io.hpp"
#include "activemap/render/ar_compositor.hpp"
#include "activemap/render/render_error.hpp"
#include "activemap/render/video_writer.hpp"
#include "activemap/render/window_viewer.hpp"
#include "activemap/slam/io/atomic_file.hpp"
#include "activemap/slam/map/map_json.hpp"
#include "ar_model.hpp"
#include "body_contacts.hpp"
#include "ar_table_point.hpp"
#include "map_outputs.hpp"
#include "number_list.hpp"
#include "run_info.hpp"
#include "output_folder.hpp"

namespace activemap::app {

namespace {

using Clock = std::chrono::steady_clock;
constexpr double kDeg = std::numbers::pi / 180.0;
// Depth occlusion: a recorded depth pixel hides a virtual one only when it is this much
// nearer (m): the table's own depth (noise of a few mm at 1 m) must not cut the bottom of a
// model resting on it, nor its contact shadow.
constexpr double kDepthSlackM = 0.015;

double seconds(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double>(b - a).count();
}

int bad_input(const std::string& msg) {
  std::fprintf(stderr, "activemap ar: %s\n", msg.c_str());
  return kExitBadInput;
}
int failure(const std::string& msg) {
  std::fprintf(stderr, "activemap ar: %s\n", msg.c_str());
  return kExitFailure;
}

// Frames held in memory, given again to the mapping session.
class MemoryFrameSource final : public hw::FrameSource {
 public:
  MemoryFrameSource(const std::vector<slam::RgbdFrame>& frames, std::string name,
                    slam::PinholeCamera K)
      : frames_(frames), name_(std::move(name)), K_(K) {}
  std::string name() const override { return name_; }
  slam::PinholeCamera intrinsics() const override { return K_; }
  hw::FrameRead next() override {
    hw::FrameRead r;
    if (cursor_ >= frames_.size()) {
      r.why = "end of the frames";
      return r;
    }
    r.kind = hw::FrameRead::Kind::kFrame;
    r.frame = frames_[cursor_++];
    r.index = r.frame.index;
    return r;
  }
  bool skip() override { return cursor_ < frames_.size() && ++cursor_ > 0; }
  std::optional<size_t> size() const override { return frames_.size(); }

 private:
  const std::vector<slam::RgbdFrame>& frames_;
  std::string name_;
  slam::PinholeCamera K_;
  size_t cursor_ = 0;
};

// A pose source that keeps every estimate it gives, by frame index.
class RecordingPoses final : public pipeline::PoseSource {
 public:
  explicit RecordingPoses(pipeline::PoseSource& inner) : inner_(inner) {}
  std::string name() const override { return inner_.name(); }
  pipeline::PoseEstimate estimate(const slam::RgbdFrame& frame) override {
    pipeline::PoseEstimate e = inner_.estimate(frame);
    if (e.usable)
      poses_[frame.index] = e.T_world_camera;
    else
      poses_.emplace(frame.index, std::nullopt);
    return e;
  }
  bool needs_every_frame() const override { return inner_.needs_every_frame(); }
  std::optional<std::vector<slam::eval::StampedPose>> final_trajectory() const override {
    return inner_.final_trajectory();
  }
  const std::map<uint64_t, std::optional<slam::Isometry3>>& poses() const { return poses_; }

 private:
  pipeline::PoseSource& inner_;
  std::map<uint64_t, std::optional<slam::Isometry3>> poses_;
};

enum class Release { drop, place, fixed };
const char* release_name(Release r) {
  return r == Release::drop ? "drop" : r == Release::place ? "place" : "fixed";
}

struct Placement {
  Release kind = Release::drop;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  // world; bottom centre of the model
  bool on_plane = false;     // --place "x y [z]": projected onto the table plane
  bool two_numbers = false;  // --place "x y": z from the plane
  std::optional<Eigen::Vector3d>
      pixel;           // --place-on-table / --drop-on-table: u, v (px), height (m)
  std::string option;  // for messages
};

// The options' placements, not yet resolved on the table. Empty string: all fine.
std::string parse_placements(const ArCommandOptions& o, std::vector<Placement>* out) {
  std::string error;
  auto add = [&](const std::vector<std::string>& texts, const char* option, size_t n,
                 Release kind) -> bool {
    for (const std::string& t : texts) {
      Placement p;
      p.kind = kind;
      p.option = std::string(option) + " \"" + t + "\"";
      const auto v = parse_number_list(t, n, &error);
      if (!v) return false;
      p.position = {(*v)[0], (*v)[1], (*v)[2]};
      out->push_back(p);
    }
    return true;
  };
  if (!add(o.drop, "--drop", 3, Release::drop)) return "--drop: " + error;
  if (!add(o.fixed, "--fixed", 3, Release::fixed)) return "--fixed: " + error;
  for (const std::string& t : o.place) {
    Placement p;
    p.kind = Release::place;
    p.on_plane = true;
    p.option = "--place \"" + t + "\"";
    if (const auto v3 = parse_number_list(t, 3, &error)) {
      p.position = {(*v3)[0], (*v3)[1], (*v3)[2]};
    } else if (const auto v2 = parse_number_list(t, 2, &error)) {
      p.position = {(*v2)[0], (*v2)[1], 0.0};
      p.two_numbers = true;
    } else {
      return "--place \"" + t + "\": give \"x y\" or \"x y z\" (m, world)";
    }
    out->push_back(p);
  }
  for (const std::string& t : o.place_on_table) {
    const auto v = parse_number_list(t, 2, &error);
    if (!v)
      return "--place-on-table \"" + t + "\": " + error +
             " (give \"u v\", pixels of the first frame)";
    Placement p;
    p.kind = Release::place;
    p.pixel = Eigen::Vector3d((*v)[0], (*v)[1], 0.0);
    p.option = "--place-on-table \"" + t + "\"";
    out->push_back(p);
  }
  for (const std::string& t : o.drop_on_table) {
    const auto v = parse_number_list(t, 3, &error);
    if (!v)
      return "--drop-on-table \"" + t + "\": " + error +
             " (give \"u v H\": pixels, m above the table)";
    if (!((*v)[2] >= 0.0) || (*v)[2] > 5.0)
      return "--drop-on-table \"" + t + "\": H must be in [0, 5] m";
    Placement p;
    p.kind = Release::drop;
    p.pixel = Eigen::Vector3d((*v)[0], (*v)[1], (*v)[2]);
    p.option = "--drop-on-table \"" + t + "\"";
    out->push_back(p);
  }
  if (out->empty())
    return "give at least one --drop, --place, --fixed, --place-on-table or --drop-on-table";
  return {};
}

std::vector<render::ArSolid> solids_of(const slam::ObjectMap& map) {
  std::vector<render::ArSolid> out;
  for (const slam::MapObject& o : map.objects) {
    if (!slam::valid_object(o) || o.shape == slam::ObjectShape::unknown) continue;
    render::ArSolid s;
    s.kind = o.shape == slam::ObjectShape::cylinder ? render::ArSolid::Kind::cylinder
                                                    : render::ArSolid::Kind::cuboid;
    s.T_world_solid = o.T_world_object();
    s.half_extents = o.half_extents;
    out.push_back(s);
  }
  return out;
}

// The map object (valid solid) that holds a hull point of a model at T_world_body, or null:
// a model that starts inside a solid is pushed out of it by the physics (a jump, not a fall).
const slam::MapObject* overlapped_object(const slam::ObjectMap& map,
                                         const std::vector<Eigen::Vector3d>& hull,
                                         const Eigen::Isometry3d& T_world_body) {
  for (const slam::MapObject& o : map.objects) {
    if (!slam::valid_object(o) || o.shape == slam::ObjectShape::unknown) continue;
    const Eigen::Isometry3d T_object_body = o.T_world_object().inverse() * T_world_body;
    const Eigen::Vector3d& h = o.half_extents;
    for (const Eigen::Vector3d& q : hull) {
      const Eigen::Vector3d p = T_object_body * q;
      const bool inside = o.shape == slam::ObjectShape::cylinder
                              ? p.head<2>().norm() < h.x() && std::abs(p.z()) < h.z()
                              : (p.cwiseAbs().array() < h.array()).all();
      if (inside) return &o;
    }
  }
  return nullptr;
}

// The poses of the frames: the pose source's final trajectory where it has the frame
// (the tracker after its last bundle adjustment), else the estimate it gave.
std::vector<std::optional<slam::Isometry3>> frame_poses(const std::vector<slam::RgbdFrame>& frames,
                                                        const RecordingPoses& rec) {
  std::vector<std::optional<slam::Isometry3>> out(frames.size());
  const auto final_poses = rec.final_trajectory();
  for (size_t i = 0; i < frames.size(); ++i) {
    auto it = rec.poses().find(frames[i].index);
    if (it == rec.poses().end() || !it->second) continue;
    out[i] = it->second;
    if (final_poses) {
      const auto f =
          std::lower_bound(final_poses->begin(), final_poses->end(), frames[i].timestamp - 1e-6,
                           [](const slam::eval::StampedPose& p, double t) { return p.t < t; });
      if (f != final_poses->end() && std::abs(f->t - frames[i].timestamp) < 1e-6) out[i] = f->T;
    }
  }
  return out;
}

}  // namespace

int run_ar_recorded(ArRecordedInput& in, const ArCommandOptions& o) {
  const auto t0 = Clock::now();
  // --- options ------------------------------------------------------------------------------
  if (!in.frames || !in.poses) return failure("no frame or pose source");
  if (o.out.empty()) return bad_input("give --out FILE.mp4");
  if (!(o.fps > 0.0) || o.fps > 240.0) return bad_input("--fps must be in (0, 240]");
  if (!(o.size_m > 0.0) || o.size_m > 2.0) return bad_input("--size must be in (0, 2] m");
  if (!(o.density > 0.0) || !std::isfinite(o.density)) return bad_input("--density must be > 0");
  render::ArOcclusion occlusion = render::ArOcclusion::sensor_depth;
  if (o.occlusion == "map")
    occlusion = render::ArOcclusion::map_solids;
  else if (o.occlusion == "none")
    occlusion = render::ArOcclusion::none;
  else if (!o.occlusion.empty() && o.occlusion != "depth")
    return bad_input("--occlusion must be depth, map or none");
  std::vector<Placement> placements;
  if (const std::string e = parse_placements(o, &placements); !e.empty()) return bad_input(e);
  if (!in.map && !in.detections) return failure("no map and no detections to build one");
  if (o.window) {
    std::string why;
    if (!render::window_display_available(&why)) return bad_input("--window: " + why);
  }
  std::optional<ArModel> model;
  try {
    model = make_ar_model(render::load_gltf(o.model), o.size_m);
  } catch (const std::exception& e) {
    return bad_input(std::string("--model: ") + e.what());
  }

  // --- the frames, their poses and the map --------------------------------------------------
  std::vector<slam::RgbdFrame> frames;
  int bad_frames = 0;
  for (;;) {
    hw::FrameRead r = in.frames->next();
    if (r.kind == hw::FrameRead::Kind::kEnd) break;
    if (r.kind == hw::FrameRead::Kind::kBad || !hw::check_frame(r.frame).ok()) {
      spdlog::warn("frame {}: {}", r.index,
                   r.kind == hw::FrameRead::Kind::kBad ? r.why : hw::check_frame(r.frame).why());
      ++bad_frames;
      continue;
    }
    if (frames.size() == kMaxArRecordedFrames)
      return bad_input(in.frames->name() + ": more than " + std::to_string(kMaxArRecordedFrames) +
                       " frames; use --max-frames or --stride");
    frames.push_back(std::move(r.frame));
  }
  if (frames.empty()) return bad_input(in.frames->name() + ": no usable frame");
  const slam::PinholeCamera K = frames.front().K;
  for (const auto& f : frames)
    if (f.bgr.cols != K.width || f.bgr.rows != K.height)
      return bad_input(in.frames->name() + ": the frames change size; AR needs one image size");

  const auto t_map = Clock::now();
  RecordingPoses rec(*in.poses);
  MemoryFrameSource memory(frames, in.frames->name(), K);
  slam::ObjectMap map;
  pipeline::MappingOptions mopt;
  mopt.map.mapper.seed = o.seed.value_or(1);
  int mapped_frames = 0;
  if (in.map) {
    map = *in.map;
    for (const auto& f : frames) (void)rec.estimate(f);
  } else {
    auto shapes = pipeline::default_shape_table();
    if (!shapes) return failure(shapes.why());
    pipeline::MappingSession session(memory, rec, *in.detections, std::move(*shapes), mopt);
    const pipeline::MappingResult result = session.run();
    mapped_frames = result.mapped_frames;
    if (result.mapped_frames == 0)
      return failure("no frame could be mapped (no table plane found or no usable pose)");
    map = result.map;
    // The frames the session skipped unread (a pose source that need not see every frame).
    for (const auto& f : frames)
      if (!rec.poses().count(f.index)) (void)rec.estimate(f);
  }
  const std::vector<std::optional<slam::Isometry3>> poses = frame_poses(frames, rec);
  const double map_s = seconds(t_map, Clock::now());
  const int posed = static_cast<int>(
      std::count_if(poses.begin(), poses.end(), [](const auto& p) { return p.has_value(); }));
  if (posed == 0) return failure("no frame has a usable " + in.poses->name() + " pose");

  // The table: its normal is up (towards the cameras).
  slam::TablePlane table = map.table;
  const double nn = table.normal.norm();
  if (!table.normal.allFinite() || !std::isfinite(table.d) || !(nn > 1e-9))
    return bad_input("the map has no usable table plane");
  table.normal /= nn;
  table.d /= nn;
  const size_t first_posed = static_cast<size_t>(
      std::find_if(poses.begin(), poses.end(), [](const auto& p) { return p.has_value(); }) -
      poses.begin());
  if (table.height_at(poses[first_posed]->translation()) < 0.0) {
    table.normal = -table.normal;
    table.d = -table.d;
  }
  map.table = table;
  const Eigen::Vector3d up = table.normal;

  // --- placements on the table ------------------------------------------------------------
  for (Placement& p : placements) {
    if (p.pixel) {
      if (!poses.front())
        return bad_input(p.option + ": the first frame has no " + in.poses->name() + " pose");
      const auto q =
          table_point_at_pixel(frames.front(), *poses.front(), table, p.pixel->x(), p.pixel->y());
      if (!q) return bad_input(p.option + ": " + q.why());
      p.position = *q + (p.kind == Release::place ? 0.0005 : p.pixel->z()) * up;
    } else if (p.on_plane) {
      if (p.two_numbers) {
        if (std::abs(up.z()) < 0.3)
          return bad_input(p.option +
                           ": the table is not horizontal in this world; give \"x y z\"");
        p.position.z() = -(up.x() * p.position.x() + up.y() * p.position.y() + table.d) / up.z();
      }
      p.position += (0.0005 - table.height_at(p.position)) * up;
    }
  }

  // --- physics: gravity along -up, the table a plane of normal up ---------------------------
  physics::WorldConfig wc;
  wc.up_world = up;
  physics::World world(wc);
  std::vector<physics::BodyId> bodies;
  BodyContacts contacts;  // what each body touched, ever and in the last frame
  Eigen::Isometry3d R_model =
      Eigen::Isometry3d::Identity();  // upright along the table normal, then --yaw
  R_model.linear() =
      Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), up).toRotationMatrix() *
      Eigen::AngleAxisd(o.yaw_deg * kDeg, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  try {
    world.sync_map(map);
    physics::VirtualBodyShape shape;
    shape.points_m = model->hull_points_m;
    for (const Placement& p : placements) {
      Eigen::Isometry3d T = R_model;
      T.translation() = p.position;
      if (const slam::MapObject* m = overlapped_object(map, model->hull_points_m, T))
        std::printf("%s starts inside map object %d (%s): the physics pushes it out\n",
                    p.option.c_str(), m->id, m->class_name.c_str());
      bodies.push_back(world.add_virtual_body(shape, o.density, T, p.kind == Release::fixed));
    }
  } catch (const std::invalid_argument& e) {
    return bad_input(std::string("physics: ") + e.what());
  }
  contacts.attach(world);

  // --- rendering --------------------------------------------------------------------------
  const double span_s = frames.back().timestamp - frames.front().timestamp;
  const double video_fps = frames.size() > 1 && span_s > 0.0
                               ? std::clamp((frames.size() - 1) / span_s, 1.0, 240.0)
                               : o.fps;
  std::unique_ptr<render::ArCompositor> compositor;
  std::unique_ptr<render::VideoWriter> video;
  std::unique_ptr<render::WindowViewer> viewer;
  int model_index = -1;
  try {
    compositor = std::make_unique<render::ArCompositor>();
    model_index = compositor->add_model(model->gltf);
    compositor->set_solids(solids_of(map));
    compositor->set_desk_plane(up, table.d);
    // A key light from above and behind the first camera, a fill light from the side.
    const Eigen::Vector3d forward = poses[first_posed]->linear().col(2);
    const Eigen::Vector3d side = poses[first_posed]->linear().col(0);
    compositor->set_lights(
        {{(-up + 0.4 * forward).normalized().cast<float>(), Eigen::Vector3f(1, 1, 1), 0.6f},
         {(-up + 0.8 * side).normalized().cast<float>(), Eigen::Vector3f(1, 1, 1), 0.25f}},
        0.4f);
    video = std::make_unique<render::VideoWriter>(o.out, cv::Size(K.width, K.height), video_fps);
    if (o.window)
      viewer = std::make_unique<render::WindowViewer>(K.width, K.height, "activemap ar");
  } catch (const std::exception& e) {
    return failure(e.what());
  }
  spdlog::info(
      "ar: {} frames of {} ({} with a {} pose, {} bad), {} bodies, {} map objects, table normal "
      "({:.3f}, "
      "{:.3f}, {:.3f}), video {} ({}, {:.1f} fps)",
      frames.size(), in.frames->name(), posed, in.poses->name(), bad_frames, bodies.size(),
      map.objects.size(), up.x(), up.y(), up.z(), shown_path(video->path()).string(), video->codec(),
      video_fps);

  render::ArOptions aopt;
  aopt.occlusion = occlusion;
  aopt.wireframe = o.wireframe;
  const int n = static_cast<int>(frames.size());
  std::vector<int> sheet_at;
  for (int k = 0; k < 8; ++k) sheet_at.push_back(n == 1 ? 0 : k * (n - 1) / 7);
  std::vector<cv::Mat> sheet_frames;
  std::ostringstream csv;  // <stem>_frames.csv
  csv << "frame,timestamp_s,pose,physics_dt_s,physics_ms,composite_ms,ar_ms,visible_px";
  for (size_t k = 0; k < bodies.size(); ++k)
    csv << ",body" << k + 1 << "_x_m,body" << k + 1 << "_y_m,body" << k + 1 << "_z_m,body" << k + 1
        << "_height_m";
  csv << "\n";
  std::vector<double> ar_ms;
  double physics_s = 0.0, composite_s = 0.0;
  bool window_closed = false;
  try {
    for (int i = 0; i < n; ++i) {
      const slam::RgbdFrame& f = frames[static_cast<size_t>(i)];
      const auto a = Clock::now();
      double dt = 0.0;
      if (i > 0) {
        dt = f.timestamp - frames[static_cast<size_t>(i) - 1].timestamp;
        if (!(dt > 0.0) || dt > 1.0) dt = 1.0 / o.fps;
        contacts.new_frame();
        world.step(dt);
      }
      const auto b = Clock::now();
      render::ArFrame out;
      const auto& pose = poses[static_cast<size_t>(i)];
      if (pose) {
        std::vector<render::ArInstance> instances;
        for (physics::BodyId id : bodies) {
          if (!world.has_body(id)) continue;  // fell off the table
          instances.push_back(
              {model_index, world.T_world_body(id).matrix().cast<float>() * model->T_body_gltf});
        }
        const render::RenderCamera rc{K, *pose, 0.05, 10.0};
        cv::Mat occluders;  // the recorded depth pushed back a little: the table under a model does
                            // not cut it
        if (occlusion == render::ArOcclusion::sensor_depth) {
          occluders = f.depth.clone();  // 0 (no measurement) stays 0
          cv::add(f.depth, kDepthSlackM, occluders, f.depth > 0.0f);
        }
        out = compositor->compose(rc, f.bgr, instances, aopt, occluders);
      } else {
        out.bgr = f.bgr.clone();  // no pose: the recorded image as it is
        out.virtual_mask = cv::Mat::zeros(f.bgr.size(), CV_8UC1);
      }
      const auto c = Clock::now();
      physics_s += seconds(a, b);
      composite_s += seconds(b, c);
      ar_ms.push_back(1e3 * seconds(a, c));
      video->write(out.bgr);
      for (int s : sheet_at)
        if (s == i) sheet_frames.push_back(out.bgr.clone());
      if (viewer && !window_closed && !viewer->show(out.bgr)) window_closed = true;
      char row[160];
      std::snprintf(row, sizeof row, "%d,%.6f,%s,%.5f,%.3f,%.3f,%.3f,%d", i, f.timestamp,
                    pose ? "yes" : "no", dt, 1e3 * seconds(a, b), 1e3 * seconds(b, c), ar_ms.back(),
                    cv::countNonZero(out.virtual_mask));
      csv << row;
      for (physics::BodyId id : bodies) {
        if (!world.has_body(id)) {
          csv << ",,,,";
          continue;
        }
        const Eigen::Vector3d p = world.T_world_body(id).translation();
        std::snprintf(row, sizeof row, ",%.5f,%.5f,%.5f,%.5f", p.x(), p.y(), p.z(),
                      table.height_at(p));
        csv << row;
      }
      csv << "\n";
      if ((i + 1) % 10 == 0 || i + 1 == n)
        spdlog::info("frame {}/{}: AR {:.1f} ms (physics {:.2f}, composite {:.1f})", i + 1, n,
                     ar_ms.back(), 1e3 * seconds(a, b), 1e3 * seconds(b, c));
    }
    video->close();
  } catch (const std::exception& e) {
    return failure(e.what());
  }
  viewer.reset();
  const std::filesystem::path dir =
      video->path().has_parent_path() ? video->path().parent_path() : ".";
  const std::string stem = video->path().stem().string();
  const std::filesystem::path sheet_file = dir / (stem + "_sheet.png");
  const std::filesystem::path csv_file = dir / (stem + "_frames.csv");
  const std::filesystem::path map_file = dir / (stem + "_map.json");  // the map built here
  try {
    write_png_atomic(sheet_file, render::make_contact_sheet(sheet_frames, 4, 320));
    slam::io::write_file_atomic(csv_file, csv.str());
    if (!in.map) slam::io::write_file_atomic(map_file, slam::object_map_to_json(map));
  } catch (const std::exception& e) {
    return failure(e.what());
  }

  // --- report -------------------------------------------------------------------------------
  RunInfo info;
  info.command = "ar";
  info.seed = std::to_string(o.seed.value_or(1));
  info.config = in.config;
  info.config["poses"] = in.poses->name();
  info.config["occlusion"] = occlusion == render::ArOcclusion::sensor_depth ? "depth"
                             : occlusion == render::ArOcclusion::map_solids ? "map"
                                                                            : "none";
  if (!in.map) info.config["mapping"] = pipeline::to_json(mopt);
  info.config["table"] = {{"normal", {up.x(), up.y(), up.z()}}, {"d", table.d}};
  for (size_t k = 0; k < bodies.size(); ++k) {
    const physics::BodyId id = bodies[k];
    const std::string name =
        "body" + std::to_string(k + 1) + "_" + release_name(placements[k].kind);
    const Eigen::Vector3d& p0 = placements[k].position;
    info.results.push_back({name + "_start_x_m", p0.x()});
    info.results.push_back({name + "_start_y_m", p0.y()});
    info.results.push_back({name + "_start_z_m", p0.z()});
    if (!world.has_body(id)) {
      std::printf("%s (%s): fell off the table\n", name.c_str(), placements[k].option.c_str());
      info.results.push_back({name + "_fell_off", 1.0});
      continue;
    }
    const bool hit_map = contacts.ever_hit_map(id);
    const bool on_desk = contacts.ever_touched(id, physics::kDeskId);
    const Eigen::Isometry3d T = world.T_world_body(id);
    const Eigen::Vector3d p = T.translation();
    double lowest = std::numeric_limits<double>::infinity();  // of the hull, above the table
    for (const Eigen::Vector3d& q : model->hull_points_m)
      lowest = std::min(lowest, table.height_at(T * q));
    const double tilt_deg = std::acos(std::clamp(T.linear().col(2).dot(up), -1.0, 1.0)) / kDeg;
    const double speed = world.linear_velocity(id).norm();
    std::printf(
        "%s (%s): %s a map object, %s the table; ends at (%.3f, %.3f, %.3f) m, lowest point %.4f m "
        "above "
        "the table, tilted %.1f deg from the table's normal, %.3f m/s\n",
        name.c_str(), placements[k].option.c_str(), hit_map ? "hit" : "did not hit",
        on_desk ? "touched" : "did not touch", p.x(), p.y(), p.z(), lowest, tilt_deg, speed);
    info.results.push_back({name + "_hit_map_object", hit_map ? 1.0 : 0.0});
    info.results.push_back({name + "_touched_desk", on_desk ? 1.0 : 0.0});
    info.results.push_back({name + "_final_x_m", p.x()});
    info.results.push_back({name + "_final_y_m", p.y()});
    info.results.push_back({name + "_final_z_m", p.z()});
    info.results.push_back({name + "_final_lowest_point_m", lowest});
    info.results.push_back({name + "_final_tilt_deg", tilt_deg});
    info.results.push_back({name + "_final_speed_mps", speed});
  }
  std::vector<double> sorted = ar_ms;
  std::sort(sorted.begin(), sorted.end());
  const double mean_ms = (physics_s + composite_s) * 1e3 / n;
  const double median_ms = sorted[sorted.size() / 2];
  info.results.push_back({"frames", static_cast<double>(n)});
  info.results.push_back({"frames_with_pose", static_cast<double>(posed)});
  info.results.push_back({"bad_frames", static_cast<double>(bad_frames)});
  if (!in.map) info.results.push_back({"mapped_frames", static_cast<double>(mapped_frames)});
  info.results.push_back({"map_objects", static_cast<double>(map.objects.size())});
  info.results.push_back({"ar_ms_per_frame_mean", mean_ms});
  info.results.push_back({"ar_ms_per_frame_median", median_ms});
  info.results.push_back({"ar_ms_per_frame_max", sorted.back()});
  // The first frame pays for the GL pipeline's warm-up (shader compilation, uploads).
  const double after_first_ms =
      n > 1 ? (1e3 * (physics_s + composite_s) - ar_ms.front()) / (n - 1) : ar_ms.front();
  info.results.push_back({"ar_ms_first_frame", ar_ms.front()});
  info.results.push_back({"ar_ms_per_frame_mean_after_first", after_first_ms});
  info.wall_s = seconds(t0, Clock::now());
  info.timings_s = {{in.map ? "poses" : "poses_and_mapping", map_s},
                    {"mean_frame_ar", mean_ms * 1e-3},
                    {"mean_frame_physics", physics_s / n},
                    {"mean_frame_composite", composite_s / n}};
  // run.json beside the video, unless that folder is another command's run folder.
  bool other_run = false;
  if (std::ifstream f(shown_path(dir) / "run.json"); f) {
    try {
      other_run = nlohmann::json::parse(f).value("command", "") != "ar";
    } catch (const std::exception&) {
      other_run = true;
    }
  }
  if (!other_run) write_run_info(dir, info);
  std::printf("wrote %s (%s, %d frames %dx%d at %.1f fps), %s, %s%s%s\n", shown_path(video->path()).c_str(),
              video->codec().c_str(), video->frames_written(), K.width, K.height, video_fps,
              shown_path(sheet_file).c_str(), shown_path(csv_file).c_str(),
              in.map ? "" : (", " + map_file.string()).c_str(),
              other_run ? "" : (", " + shown_path(dir / "run.json").string()).c_str());
  std::printf(
      "AR per frame: mean %.1f ms (%.1f ms after the first, which took %.1f ms), median %.1f ms, "
      "max %.1f ms (physics %.2f ms, composite %.1f ms mean); %s %.1f s\n",
      mean_ms, after_first_ms, ar_ms.front(), median_ms, sorted.back(), 1e3 * physics_s / n,
      1e3 * composite_s / n, in.map ? "poses" : "poses and map", map_s);
  return kExitOk;
}

}  // namespace activemap::app
