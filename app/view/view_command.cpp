// activemap view: the interactive AR viewer's loop. Per drawn frame: the window's clicks
// and keys and the script's due events; unless paused, the next frame (view_frames.hpp:
// tracked and mapped on the first pass, looped from memory after) and one physics step of
// the frame's time difference; the compositor over the frame; the window's frame (the
// composite letterboxed, the HUD in the bitmap font); a wait to the source's rate.
#include "view_command.hpp"

#include <spdlog/spdlog.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <deque>
#include <nlohmann/json.hpp>
#include <opencv2/imgproc.hpp>
#include <sstream>
#include <thread>

#include "../ar_map_solids.hpp"
#include "../ar_model.hpp"
#include "../map_outputs.hpp"
#include "activemap/physics/world.hpp"
#include "activemap/render/ar_compositor.hpp"
#include "activemap/render/interactive_window.hpp"
#include "activemap/render/render_error.hpp"
#include "activemap/render/window_viewer.hpp"
#include "activemap/slam/io/atomic_file.hpp"
#include "event_script.hpp"
#include "hud_draw.hpp"
#include "hud_layout.hpp"
#include "letterbox.hpp"
#include "surface_pick.hpp"
#include "view_frames.hpp"
#include "view_inputs.hpp"
#include "view_keys.hpp"

namespace activemap::app {

namespace {

using Clock = std::chrono::steady_clock;
using view::ViewAction;

double ms_between(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double, std::milli>(b - a).count();
}

int bad_input(const std::string& msg) {
  std::fprintf(stderr, "activemap view: %s\n", msg.c_str());
  return kExitBadInput;
}

const char* occlusion_name(render::ArOcclusion o) {
  return o == render::ArOcclusion::map_solids ? "map" : o == render::ArOcclusion::sensor_depth ? "depth" : "none";
}

struct DroppedBody {
  physics::BodyId id = 0;
  int model = 0;
  Eigen::Vector3d surface_world = Eigen::Vector3d::Zero();  // the clicked surface point
  std::string surface_source;
  Eigen::Vector2d pixel = Eigen::Vector2d::Zero();
  long drawn_frame = 0;
  size_t position = 0;  // the source frame clicked on
};

struct ModelSlot {
  std::string name;
  ArModel model;
  physics::VirtualBodyShape shape;
  int compositor_index = -1;
};

std::string fmt(const char* f, auto... args) {
  char buf[256];
  std::snprintf(buf, sizeof buf, f, args...);
  return buf;
}

}  // namespace

int run_view(const ViewCommandOptions& o) {
  // --- options -----------------------------------------------------------------------------
  if (o.models.empty()) return bad_input("give at least one --model FILE (.glb or .gltf)");
  if (!(o.size_m > 0.0) || o.size_m > 2.0) return bad_input("--size must be in (0, 2] m");
  if (!(o.density > 0.0) || !std::isfinite(o.density)) return bad_input("--density must be > 0");
  if (!(o.drop_height_m >= 0.0) || o.drop_height_m > 2.0) return bad_input("--drop-height must be in [0, 2] m");
  if (!(o.push_mps > 0.0) || o.push_mps > 10.0) return bad_input("--push must be in (0, 10] m/s");
  if (!(o.fps >= 0.0) || o.fps > 240.0) return bad_input("--fps must be in [0, 240] (0: the source's rate)");
  if (o.max_draws < 0) return bad_input("--max-draws must be >= 0");
  if (o.cache_frames < 1 || o.cache_frames > 20000) return bad_input("--cache-frames must be in [1, 20000]");
  std::optional<render::ArOcclusion> occlusion;
  if (o.occlusion == "map") occlusion = render::ArOcclusion::map_solids;
  else if (o.occlusion == "depth") occlusion = render::ArOcclusion::sensor_depth;
  else if (o.occlusion == "none") occlusion = render::ArOcclusion::none;
  else if (!o.occlusion.empty()) return bad_input("--occlusion must be map, depth or none");
  int win_w = 0, win_h = 0;
  if (!o.window_size.empty()) {
    char x = 0;
    std::istringstream in(o.window_size);
    if (!(in >> win_w >> x >> win_h) || x != 'x' || win_w < 64 || win_h < 48 || win_w > 8192 || win_h > 8192 ||
        !in.eof())
      return bad_input("--window-size \"" + o.window_size + "\": give WxH, e.g. 1280x720 (64x48 to 8192x8192)");
  }
  std::vector<view::ScriptEvent> script;
  if (!o.events.empty()) {
    auto s = view::read_event_script(o.events);
    if (!s) return bad_input("--events: " + s.why());
    script = std::move(*s);
  }
  {
    std::string why;
    if (!render::window_display_available(&why)) {
      if (const size_t k = why.find(", or drop --window"); k != std::string::npos) why.erase(k, 18);
      return bad_input(why + "; e.g. xvfb-run -a activemap view ... --events FILE");
    }
  }
  std::vector<ModelSlot> models;
  for (const auto& file : o.models) {
    try {
      ModelSlot m{file.stem().string(), make_ar_model(render::load_gltf(file), o.size_m), {}, -1};
      m.shape.points_m = m.model.hull_points_m;
      models.push_back(std::move(m));
    } catch (const std::exception& e) {
      return bad_input("--model " + file.string() + ": " + e.what());
    }
  }
  int rc = kExitOk;
  std::optional<view::ViewInputs> in = view::open_view_inputs(o, &rc);
  if (!in) return rc;
  if (!occlusion) occlusion = in->simulated ? render::ArOcclusion::map_solids : render::ArOcclusion::sensor_depth;
  std::error_code ec;
  std::filesystem::create_directories(o.out, ec);
  if (ec) return bad_input("--out " + o.out.string() + ": " + ec.message());

  view::ViewFrames frames(*in->frames, *in->poses, in->detections.get(), in->builder.get(), in->map,
                          o.cache_frames);
  double prepare_s = 0.0;
  if (o.prepare) {
    const std::optional<size_t> n = in->frames->size();
    if (!n || *n > o.cache_frames)
      return bad_input("--prepare needs a source of known length within --cache-frames (" +
                       std::to_string(o.cache_frames) + "); " + in->frames->name() + " has " +
                       (n ? std::to_string(*n) + " frames" : std::string("no known length (live)")));
    const auto t0 = Clock::now();
    double camera_ms = 0.0, track_ms = 0.0, map_ms = 0.0;
    size_t done = 0;
    const bool kept = frames.prepare([&](const view::ViewFrame& f) {
      ++done;
      camera_ms += f.camera_ms;
      track_ms += f.track_ms;
      map_ms += f.map_ms;
      if (done == 1 || done % 10 == 0 || done == *n)
        std::fprintf(stderr, "view: preparing frame %zu/%zu (%.1f s; a frame: camera %.1f ms, track %.1f, map %.1f)\n",
                     done, *n, ms_between(t0, Clock::now()) / 1e3, camera_ms / static_cast<double>(done),
                     track_ms / static_cast<double>(done), map_ms / static_cast<double>(done));
    });
    prepare_s = ms_between(t0, Clock::now()) / 1e3;
    if (!kept) {
      std::fprintf(stderr, "activemap view: --prepare: %s gave no frames to keep\n", in->frames->name().c_str());
      return kExitFailure;
    }
    std::fprintf(stderr, "view: prepared %zu frames in %.1f s; the window loops them from memory\n", done, prepare_s);
  }

  // --- the window and the compositor --------------------------------------------------------
  const slam::PinholeCamera K0 = in->frames->intrinsics();
  if (win_w == 0) {
    win_w = K0.width;
    win_h = K0.height;
  }
  const std::string title = "activemap view - " + in->source_name + (in->scene_name.empty() ? "" : " - " + in->scene_name);
  std::unique_ptr<render::ArCompositor> compositor;
  std::unique_ptr<render::InteractiveWindow> window;
  try {
    compositor = std::make_unique<render::ArCompositor>();
    for (ModelSlot& m : models) m.compositor_index = compositor->add_model(m.model.gltf);
    if (!in->lights.empty()) compositor->set_lights(in->lights, in->ambient);
    window = std::make_unique<render::InteractiveWindow>(win_w, win_h, title);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "activemap view: %s\n", e.what());
    return kExitFailure;
  }
  spdlog::info("view: {} ({} model{}), window {}x{}, occlusion {}, out {}", title, models.size(),
               models.size() == 1 ? "" : "s", win_w, win_h, occlusion_name(*occlusion), o.out.string());

  // --- state --------------------------------------------------------------------------------
  std::unique_ptr<physics::World> world;
  slam::ObjectMap map;  // the map as the world and the compositor have it (table normal up)
  int synced_revision = -1;
  bool have_table = false;
  std::vector<DroppedBody> dropped;
  view::ViewFrame current;
  bool have_frame = false, source_ended = false;
  bool paused = o.start_paused, wireframe = o.wireframe, labels = !o.no_labels, hud = !o.no_hud;
  int model_k = 0;
  std::string message;
  Clock::time_point message_until;
  view::EventQueue events(std::move(script));
  std::vector<nlohmann::json> shots;
  std::deque<Clock::time_point> recent;  // draw times of the last second
  std::string csv = "drawn_frame,elapsed_s,position,loop,paused,cached,fps,camera_ms,track_ms,map_ms,physics_ms,composite_ms,"
                    "hud_ms,frame_ms\n";
  double sum_frame_ms = 0.0, sum_composite = 0.0, sum_physics = 0.0, sum_hud = 0.0;
  double last_hud_ms = 0.0;
  long cached_draws = 0;
  double cached_frame_ms = 0.0;
  const auto t_open = Clock::now();
  Clock::time_point next_due = t_open;
  long drawn = 0;
  bool quit = false;
  int exit_code = kExitOk;

  auto say = [&](const std::string& m) {
    message = m;
    message_until = Clock::now() + std::chrono::seconds(4);
    spdlog::info("{}", m);
  };
  auto up = [&]() -> Eigen::Vector3d { return map.table.normal; };

  // The map changed (or first came): orient its table towards the camera, (re)make the
  // physics world's solids and the compositor's.
  auto sync_map = [&]() {
    if (frames.map_revision() == synced_revision) return;
    slam::ObjectMap m = frames.map();
    synced_revision = frames.map_revision();
    // A built map has a table once the builder has mapped a frame (revision > 0).
    if (!in->map_given && synced_revision == 0) return;
    if (!(m.table.normal.norm() > 1e-9)) return;
    const double nn = m.table.normal.norm();
    m.table.normal /= nn;
    m.table.d /= nn;
    if (in->up_world ? m.table.normal.dot(*in->up_world) < 0.0
                     : (current.T_world_camera && m.table.height_at(current.T_world_camera->translation()) < 0.0)) {
      m.table.normal = -m.table.normal;
      m.table.d = -m.table.d;
    }
    map = m;
    try {
      if (!world) {
        physics::WorldConfig wc;
        wc.up_world = in->up_world.value_or(map.table.normal);
        world = std::make_unique<physics::World>(wc);
      }
      world->sync_map(map);
      compositor->set_solids(ar_solids_of_map(map));
      compositor->set_desk_plane(map.table.normal, map.table.d);
      have_table = true;
    } catch (const std::exception& e) {
      spdlog::warn("map not taken: {}", e.what());
    }
  };

  auto drop_at = [&](const Eigen::Vector2d& uv) {
    if (!have_frame || !current.T_world_camera) return say("no pose for this frame: nothing to drop on");
    if (!have_table || !world) return say("no table plane yet: nothing to drop on");
    view::SurfacePickOptions po;
    const auto hit = view::surface_at_pixel(current.frame.K, *current.T_world_camera, current.frame.depth, map,
                                            uv.x(), uv.y(), po);
    if (!hit) return say(fmt("pixel (%.0f, %.0f): no surface under it", uv.x(), uv.y()));
    const ModelSlot& m = models[static_cast<size_t>(model_k)];
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.linear() = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), up()).toRotationMatrix();
    T.translation() = hit->point_world + o.drop_height_m * up();
    try {
      const physics::BodyId id = world->add_virtual_body(m.shape, o.density, T);
      dropped.push_back({id, model_k, hit->point_world, view::source_name(hit->source), uv, drawn, current.position});
      say(fmt("dropped %s at (%.3f, %.3f, %.3f) m (%s, pixel %.0f %.0f)", m.name.c_str(), hit->point_world.x(),
              hit->point_world.y(), hit->point_world.z(), view::source_name(hit->source), uv.x(), uv.y()));
    } catch (const std::exception& e) {
      say(std::string("cannot drop: ") + e.what());
    }
  };

  auto push_at = [&](const Eigen::Vector2d& uv) {
    if (!world || dropped.empty() || !current.T_world_camera) return say("nothing to push");
    const auto hit = view::surface_at_pixel(current.frame.K, *current.T_world_camera, current.frame.depth, map,
                                            uv.x(), uv.y());
    const Eigen::Vector3d ray =
        (current.T_world_camera->linear() * current.frame.K.backproject(uv.x(), uv.y(), 1.0)).normalized();
    const Eigen::Vector3d origin = current.T_world_camera->translation();
    // Nearest body: to the surface point, or (no surface) to the ray.
    const DroppedBody* best = nullptr;
    double best_d = 1e9;
    for (const DroppedBody& b : dropped) {
      if (!world->has_body(b.id)) continue;
      const Eigen::Vector3d p = world->T_world_body(b.id).translation();
      const double d = hit ? (p - hit->point_world).norm() : (p - origin - (p - origin).dot(ray) * ray).norm();
      if (d < best_d) {
        best_d = d;
        best = &b;
      }
    }
    if (!best) return say("nothing to push");
    Eigen::Vector3d along = ray - ray.dot(up()) * up();
    if (along.norm() < 1e-6) along = current.T_world_camera->linear().col(1);
    world->push(best->id, o.push_mps * along.normalized());
    say(fmt("pushed body %d at %.2f m/s (%.3f m from the click)", best->id, o.push_mps, best_d));
  };

  auto screenshot_name = [&]() { return o.out / fmt("view_%05ld.png", drawn); };
  bool shot_wanted = false;

  auto act = [&](ViewAction a) {
    switch (a) {
      case ViewAction::toggle_pause: paused = !paused; say(paused ? "paused" : "running"); break;
      case ViewAction::step: break;  // the loop's step_once
      case ViewAction::reset:
        for (const DroppedBody& b : dropped)
          if (world && world->has_body(b.id)) world->remove_body(b.id);
        dropped.clear();
        say("reset: the dropped models are gone");
        break;
      case ViewAction::next_model:
        model_k = (model_k + 1) % static_cast<int>(models.size());
        say("model " + models[static_cast<size_t>(model_k)].name);
        break;
      case ViewAction::cycle_occlusion:
        occlusion = *occlusion == render::ArOcclusion::map_solids     ? render::ArOcclusion::sensor_depth
                    : *occlusion == render::ArOcclusion::sensor_depth ? render::ArOcclusion::none
                                                                       : render::ArOcclusion::map_solids;
        say(std::string("occlusion ") + occlusion_name(*occlusion));
        break;
      case ViewAction::toggle_wireframe: wireframe = !wireframe; break;
      case ViewAction::toggle_labels: labels = !labels; break;
      case ViewAction::toggle_hud: hud = !hud; break;
      case ViewAction::screenshot: shot_wanted = true; break;
      case ViewAction::quit: quit = true; break;
    }
  };

  // --- the loop -----------------------------------------------------------------------------
  try {
    while (!quit) {
      const auto t_tick = Clock::now();
      const double elapsed_s = std::chrono::duration<double>(t_tick - t_open).count();
      const cv::Size fb = window->framebuffer_size();
      const view::Letterbox box = view::fit_letterbox(K0.width, K0.height, std::max(fb.width, 1), std::max(fb.height, 1));
      bool step_once = false;
      for (const render::WindowInput& w : window->take_input()) {
        if (w.kind == render::WindowInput::Kind::key) {
          if (const auto a = view::action_for_key(w.key)) {
            if (*a == ViewAction::step) step_once = true;
            act(*a);
          }
          continue;
        }
        const auto uv = view::window_to_image(box, K0.width, K0.height, {w.x, w.y});
        if (!uv) continue;  // in the bars
        if (w.kind == render::WindowInput::Kind::left_click) drop_at(*uv);
        else push_at(*uv);
      }
      if (window->close_requested()) quit = true;
      // The script's events; a click acts on the frame now shown.
      for (const view::ScriptEvent& e : events.due(drawn, elapsed_s)) {
        if (e.kind == view::ScriptEvent::Kind::quit) quit = true;
        else if (e.kind == view::ScriptEvent::Kind::click) drop_at({e.u, e.v});
        else if (e.kind == view::ScriptEvent::Kind::right_click) push_at({e.u, e.v});
        else if (const auto a = view::action_for_key(e.key)) {
          if (*a == ViewAction::step) step_once = true;
          act(*a);
        }
      }
      if (quit) break;

      // The next frame and the physics step.
      double camera_ms = 0.0, track_ms = 0.0, map_ms = 0.0, physics_ms = 0.0;
      double frame_dt = o.fps > 0.0 ? 1.0 / o.fps : 1.0 / 30.0;
      const bool advance = !have_frame || !paused || step_once;
      if (advance && !source_ended) {
        view::ViewFrame next;
        if (frames.next(&next)) {
          if (have_frame && o.fps <= 0.0) {
            const double dt = next.frame.timestamp - current.frame.timestamp;
            if (dt > 0.0 && dt <= 1.0) frame_dt = dt;
          }
          current = std::move(next);
          have_frame = true;
          camera_ms = current.camera_ms;
          track_ms = current.track_ms;
          map_ms = current.map_ms;
        } else {
          source_ended = true;
          if (!have_frame) {
            std::fprintf(stderr, "activemap view: %s gave no usable frame\n", in->frames->name().c_str());
            exit_code = kExitFailure;
            break;
          }
        }
      }
      sync_map();
      if (world && (!paused || step_once)) {
        const auto t0 = Clock::now();
        world->step(frame_dt);
        physics_ms = ms_between(t0, Clock::now());
      }

      // The composite.
      const auto t_comp = Clock::now();
      cv::Mat image = current.frame.bgr;
      if (current.T_world_camera) {
        if (in->lights.empty()) {  // recorded: a key light above and behind the camera, a fill from the side
          const Eigen::Vector3d u = have_table ? up() : Eigen::Vector3d(-current.T_world_camera->linear().col(1));
          const Eigen::Vector3d fwd = current.T_world_camera->linear().col(2), side = current.T_world_camera->linear().col(0);
          in->lights = {{(-u + 0.4 * fwd).normalized().cast<float>(), Eigen::Vector3f(1, 1, 1), 0.6f},
                        {(-u + 0.8 * side).normalized().cast<float>(), Eigen::Vector3f(1, 1, 1), 0.25f}};
          compositor->set_lights(in->lights, 0.4f);
        }
        std::vector<render::ArInstance> instances;
        if (world)
          for (const DroppedBody& b : dropped) {
            if (!world->has_body(b.id)) continue;
            const ModelSlot& m = models[static_cast<size_t>(b.model)];
            instances.push_back({m.compositor_index,
                                 world->T_world_body(b.id).matrix().cast<float>() * m.model.T_body_gltf});
          }
        render::ArOptions ao;
        ao.occlusion = *occlusion;
        ao.wireframe = wireframe && have_table;
        const render::RenderCamera rc{current.frame.K, *current.T_world_camera, 0.05, 10.0};
        image = compositor->compose(rc, current.frame.bgr, instances, ao, current.frame.depth).bgr;
      }
      const double composite_ms = ms_between(t_comp, Clock::now());

      // The window's frame: letterbox + HUD.
      const auto t_hud = Clock::now();
      cv::Mat canvas(std::max(fb.height, 1), std::max(fb.width, 1), CV_8UC3, cv::Scalar(0, 0, 0));
      cv::Mat dst = canvas(cv::Rect(box.x, box.y, box.width, box.height));
      if (image.size() == dst.size()) image.copyTo(dst);
      else cv::resize(image, dst, dst.size(), 0, 0, cv::INTER_LINEAR);
      recent.push_back(t_tick);
      while (!recent.empty() && t_tick - recent.front() > std::chrono::seconds(1)) recent.pop_front();
      const double fps =
          recent.size() > 1 ? (recent.size() - 1) / std::max(1e-6, std::chrono::duration<double>(recent.back() - recent.front()).count()) : 0.0;
      std::vector<view::HudBox> boxes;
      if (hud || labels) {
        view::HudStats st;
        st.source = in->source_name;
        st.fps = fps;
        st.camera_ms = current.camera_ms;
        st.track_ms = current.track_ms;
        st.map_ms = current.map_ms;
        st.physics_ms = physics_ms;
        st.composite_ms = composite_ms;
        st.hud_ms = last_hud_ms;
        st.cached = current.cached;
        st.frame_index = static_cast<long>(current.position);
        st.frames = frames.size();
        st.loop = current.loop;
        st.paused = paused;
        st.pose_state = current.pose_state;
        st.occlusion = occlusion_name(*occlusion);
        st.model = models[static_cast<size_t>(model_k)].name;
        st.model_number = model_k + 1;
        st.models = static_cast<int>(models.size());
        st.bodies = world ? static_cast<int>(world->virtual_bodies().size()) : 0;
        st.map_objects = static_cast<int>(map.objects.size());
        if (Clock::now() < message_until) st.message = message;
        std::vector<view::LabelAnchor> anchors;
        if (labels && current.T_world_camera) anchors = view::label_anchors(map, current.frame.K, *current.T_world_camera, box);
        view::HudLayoutOptions lo;
        lo.panel = lo.help = hud;
        lo.labels = labels;
        boxes = view::layout_hud(view::hud_panel_lines(st), view::hud_help_line(), anchors, canvas.size(), lo);
        view::draw_hud(canvas, boxes);
      }
      const double hud_ms = ms_between(t_hud, Clock::now());
      last_hud_ms = hud_ms;
      cv::Mat drawn_pixels;
      window->show(canvas, shot_wanted ? &drawn_pixels : nullptr);
      if (shot_wanted) {
        const auto file = screenshot_name();
        write_png_atomic(file, drawn_pixels);
        nlohmann::json jb = nlohmann::json::array();
        for (const view::HudBox& b : boxes)
          jb.push_back({{"kind", b.kind == view::HudBox::Kind::panel  ? "panel"
                                 : b.kind == view::HudBox::Kind::help ? "help"
                                                                      : "label"},
                        {"x", b.rect.x}, {"y", b.rect.y}, {"width", b.rect.width}, {"height", b.rect.height},
                        {"object_id", b.object_id},
                        {"text", b.texts.empty() ? std::string() : b.texts.front().text}});
        shots.push_back({{"file", file.string()}, {"drawn_frame", drawn}, {"position", current.position},
                         {"width", drawn_pixels.cols}, {"height", drawn_pixels.rows}, {"hud", jb}});
        say("screenshot " + file.string());
        shot_wanted = false;
      }
      const double frame_ms = ms_between(t_tick, Clock::now());
      sum_frame_ms += frame_ms;
      sum_composite += composite_ms;
      sum_physics += physics_ms;
      sum_hud += hud_ms;
      if (current.cached) {
        ++cached_draws;
        cached_frame_ms += frame_ms;
      }
      csv += fmt("%ld,%.4f,%zu,%d,%d,%d,%.2f,%.3f,%.3f,%.3f,%.3f,%.3f,%.3f,%.3f\n", drawn, elapsed_s, current.position,
                 current.loop, paused ? 1 : 0, current.cached ? 1 : 0, fps, camera_ms, track_ms, map_ms, physics_ms,
                 composite_ms, hud_ms, frame_ms);
      ++drawn;
      if (o.max_draws > 0 && drawn >= o.max_draws) break;
      // The source's rate (paused: 30 Hz).
      if (!o.unpaced) {  // on a fixed schedule, restarted when a slow frame put it behind
        const double period = paused ? 1.0 / 30.0 : frame_dt;
        next_due += std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(period));
        if (next_due < Clock::now()) next_due = Clock::now();
        std::this_thread::sleep_until(next_due);
      }
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "activemap view: %s\n", e.what());
    exit_code = kExitFailure;
  }
  window.reset();

  // --- report -------------------------------------------------------------------------------
  const double wall_s = std::chrono::duration<double>(Clock::now() - t_open).count();
  nlohmann::json bodies = nlohmann::json::array();
  for (const DroppedBody& b : dropped) {
    nlohmann::json j = {{"id", b.id}, {"model", models[static_cast<size_t>(b.model)].name},
                        {"pixel", {b.pixel.x(), b.pixel.y()}}, {"drawn_frame", b.drawn_frame}, {"position", b.position},
                        {"surface", b.surface_source},
                        {"surface_m", {b.surface_world.x(), b.surface_world.y(), b.surface_world.z()}}};
    if (world && world->has_body(b.id)) {
      const Eigen::Isometry3d T = world->T_world_body_latest(b.id);
      const Eigen::Vector3d p = T.translation();
      j["final_m"] = {p.x(), p.y(), p.z()};
      j["final_distance_to_surface_m"] = (p - b.surface_world).norm();
      j["final_speed_mps"] = world->linear_velocity(b.id).norm();
      j["final_tilt_deg"] = std::acos(std::clamp(T.linear().col(2).dot(up()), -1.0, 1.0)) * 180.0 / M_PI;
      std::printf("body %d (%s): dropped on the %s at (%.3f, %.3f, %.3f) m, rests %.4f m from that point, %.3f m/s\n",
                  b.id, models[static_cast<size_t>(b.model)].name.c_str(), b.surface_source.c_str(),
                  b.surface_world.x(), b.surface_world.y(), b.surface_world.z(), (p - b.surface_world).norm(),
                  world->linear_velocity(b.id).norm());
    } else {
      j["fell_off"] = true;
    }
    bodies.push_back(j);
  }
  const double mean_ms = drawn > 0 ? sum_frame_ms / drawn : 0.0;
  nlohmann::json report = {
      {"command", "view"},
      {"source", in->source_name},
      {"scene", in->scene_name},
      {"drawn_frames", drawn},
      {"wall_s", wall_s},
      {"mean_fps", wall_s > 0 ? drawn / wall_s : 0.0},
      {"mean_frame_ms", mean_ms},
      {"mean_composite_ms", drawn > 0 ? sum_composite / drawn : 0.0},
      {"mean_physics_ms", drawn > 0 ? sum_physics / drawn : 0.0},
      {"mean_hud_ms", drawn > 0 ? sum_hud / drawn : 0.0},
      {"cached_frames_drawn", cached_draws},
      {"mean_cached_frame_ms", cached_draws > 0 ? cached_frame_ms / cached_draws : 0.0},
      {"map_objects", map.objects.size()},
      {"bodies", bodies},
      {"screenshots", shots},
      {"unpaced", o.unpaced},
      {"prepared", o.prepare},
      {"prepare_s", prepare_s}};
  try {
    slam::io::write_file_atomic(o.out / "view.json", report.dump(2) + "\n");
    slam::io::write_file_atomic(o.out / "view_frames.csv", csv);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "activemap view: %s\n", e.what());
    return kExitFailure;
  }
  std::printf("view: %ld frames drawn in %.1f s (%.1f fps; %.1f ms per frame, %.1f ms composite), %zu bodies, "
              "%zu screenshots; wrote %s\n",
              drawn, wall_s, wall_s > 0 ? drawn / wall_s : 0.0, mean_ms, drawn > 0 ? sum_composite / drawn : 0.0,
              dropped.size(), shots.size(), (o.out / "view.json").c_str());
  return exit_code;
}

}  // namespace activemap::app
