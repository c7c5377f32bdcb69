// The scene file's observer (issue 16: the external camera of the AR videos): parsing
// (given, partial, default, bad values with their lines), the default derived from the
// desk and arm so that both are in view (also for the shipped scenes and other desks),
// and T_world_camera's axes (the target at the principal point, world up = image up).
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <stdexcept>

#include "activemap/hw/sim/scene_loader.hpp"
#include "common/temp_dir.hpp"

using namespace activemap::hw::sim;
using activemap::testing::TempDir;
namespace slam = activemap::slam;

namespace {

// A valid scene after an observer section (so that its lines are 1, 2, ...).
const char* kObjects = R"(objects:
  - name: cup
    class: cup
    shape: cylinder
    position: [0.3, 0.1]
    size: [0.08, 0.08, 0.1]
)";

SceneLoadResult load_text(const std::string& text) {
  TempDir dir;
  return load_scene(dir.write("scene.yaml", text));
}

Scene load_ok(const std::string& text) {
  const SceneLoadResult r = load_text(text);
  std::string all;
  for (const auto& e : r.errors) all += e.str() + "\n";
  EXPECT_TRUE(r.scene) << all;
  return r.scene ? *r.scene : Scene{};
}

void expect_error(const std::string& text, const std::string& needle, int line) {
  const SceneLoadResult r = load_text(text);
  EXPECT_FALSE(r.scene.has_value());
  bool found = false;
  std::string all;
  for (const auto& e : r.errors) {
    all += e.str() + "\n";
    if (e.message.find(needle) != std::string::npos) {
      found = true;
      EXPECT_EQ(e.line, line) << e.str();
    }
  }
  EXPECT_TRUE(found) << "no error mentioning '" << needle << "' in:\n" << all;
}

Eigen::Vector2d pixel(const ObserverSpec& o, const Eigen::Vector3d& p_world) {
  const Eigen::Vector3d q = o.T_world_camera().inverse() * p_world;
  EXPECT_GT(q.z(), 0.0);
  return {o.intrinsics.fx * q.x() / q.z() + o.intrinsics.cx, o.intrinsics.fy * q.y() / q.z() + o.intrinsics.cy};
}

// Whether p projects inside the image with the fraction `border` of its width (height)
// to spare at the left and right (top and bottom).
bool in_view(const ObserverSpec& o, const Eigen::Vector3d& p, double border) {
  const Eigen::Vector2d uv = pixel(o, p);
  const double bu = border * o.intrinsics.width, bv = border * o.intrinsics.height;
  return uv.x() >= bu && uv.y() >= bv && uv.x() <= o.intrinsics.width - bu && uv.y() <= o.intrinsics.height - bv;
}

// The desk top's corners, the arm's region (0.1 m around the base, 0.7 m up) and every
// object's bounding box corners are in view (at least 4 % of the image size from the
// borders: default_observer keeps 5 %).
void expect_everything_in_view(const Scene& s) {
  const ObserverSpec& o = s.observer;
  const double border = 0.04;
  const Eigen::Vector2d lo = s.desk.min_corner(), hi = s.desk.max_corner();
  for (int i = 0; i < 4; ++i)
    EXPECT_TRUE(in_view(o, {i & 1 ? hi.x() : lo.x(), i & 2 ? hi.y() : lo.y(), s.desk.height}, border))
        << s.file << " desk corner " << i;
  const Eigen::Vector3d base = s.arm.T_world_base.translation();
  for (int i = 0; i < 8; ++i)
    EXPECT_TRUE(in_view(o, base + Eigen::Vector3d(i & 1 ? 0.1 : -0.1, i & 2 ? 0.1 : -0.1, i & 4 ? 0.7 : 0.0), border))
        << s.file << " arm corner " << i;
  for (size_t k = 0; k < s.objects.size(); ++k) {
    const slam::Isometry3 T = s.T_world_object(k);
    const Eigen::Vector3d h = s.objects[k].half_extents();
    for (int i = 0; i < 8; ++i)
      EXPECT_TRUE(in_view(o, T * Eigen::Vector3d(i & 1 ? h.x() : -h.x(), i & 2 ? h.y() : -h.y(), i & 4 ? h.z() : -h.z()),
                          border))
          << s.file << " " << s.objects[k].name << " corner " << i;
  }
}

}  // namespace

TEST(SceneObserver, DefaultWhenTheFileHasNone) {
  const Scene s = load_ok(kObjects);
  EXPECT_FALSE(s.observer.given);
  const ObserverSpec d = default_observer(s.desk, Eigen::Vector3d::Zero());
  EXPECT_NEAR((s.observer.eye - d.eye).norm(), 0.0, 1e-12);
  EXPECT_NEAR((s.observer.target - d.target).norm(), 0.0, 1e-12);
  EXPECT_EQ(s.observer.intrinsics.width, 640);
  EXPECT_EQ(s.observer.intrinsics.height, 480);
  EXPECT_EQ(s.observer.intrinsics.fx, 525.0);
  EXPECT_EQ(s.observer.intrinsics.cy, 239.5);
  // Looking at a point between the arm base (the origin) and the desk centre (0.4, 0),
  // above the desk, from the desk's -y side and above.
  EXPECT_GT(d.target.x(), 0.1);
  EXPECT_LT(d.target.x(), 0.4);
  EXPECT_LT(std::abs(d.target.y()), 0.1);
  EXPECT_GT(d.target.z(), 0.1);
  EXPECT_LT(d.eye.y(), -s.desk.size.y() / 2 - 0.3);
  EXPECT_GT(d.eye.z(), 0.5);
  // The struct's own defaults are this default (rounded to the mm).
  const ObserverSpec plain;
  EXPECT_NEAR((plain.eye - d.eye).norm(), 0.0, 1e-3);
  EXPECT_NEAR((plain.target - d.target).norm(), 0.0, 1e-3);
  expect_everything_in_view(s);
}

TEST(SceneObserver, DefaultShowsDeskArmAndObjectsOfEveryShippedScene) {
  std::vector<std::filesystem::path> files = {activemap::testing::source_dir() / "assets/scenes/default.yaml"};
  for (int i = 1; i <= 7; ++i)
    files.push_back(activemap::testing::source_dir() / ("assets/scenes/paper/scene" + std::to_string(i) + ".yaml"));
  for (const auto& f : files) {
    const SceneLoadResult r = load_scene(f);
    ASSERT_TRUE(r.scene) << f;
    Scene s = *r.scene;  // the default observer, also for a scene that gives its own (default.yaml)
    if (s.observer.given)
      s.observer = default_observer(s.desk, s.arm.T_world_base.translation(), s.observer.intrinsics);
    expect_everything_in_view(s);
  }
}

TEST(SceneObserver, DefaultFollowsTheDeskAndTheArmBase) {
  // A larger, higher desk off to the side, the arm moved, a wide image: still in view.
  const Scene s = load_ok(std::string("desk: {size: [1.0, 1.2], centre: [0.6, 0.3], height: 0.2}\n"
                                      "arm: {base_pose: [0.0, 0.2, 0.2, 0, 0, 0]}\n"
                                      "observer: {width: 1280, height: 480, fx: 700, fy: 700}\n") +
                          kObjects);
  EXPECT_TRUE(s.observer.given);
  EXPECT_GT(s.observer.target.x(), 0.0);  // between the base and the desk centre
  EXPECT_LT(s.observer.target.x(), 0.6);
  EXPECT_GT(s.observer.target.z(), 0.2);  // above the desk
  EXPECT_EQ(s.observer.intrinsics.cx, 639.5);  // the image centre when width is given
  EXPECT_EQ(s.observer.intrinsics.cy, 239.5);
  expect_everything_in_view(s);
  // As close as that allows: 10 % nearer, something leaves the 5 % border.
  ObserverSpec nearer = s.observer;
  nearer.eye = s.observer.target + 0.9 * (s.observer.eye - s.observer.target);
  const double border = 0.05;
  bool all_in = true;
  const Eigen::Vector2d lo = s.desk.min_corner(), hi = s.desk.max_corner();
  for (int i = 0; i < 4; ++i) all_in = all_in && in_view(nearer, {i & 1 ? hi.x() : lo.x(), i & 2 ? hi.y() : lo.y(), 0.2}, border);
  for (int i = 0; i < 8; ++i)
    all_in = all_in && in_view(nearer, Eigen::Vector3d(0, 0.2, 0.2) + Eigen::Vector3d(i & 1 ? 0.1 : -0.1, i & 2 ? 0.1 : -0.1,
                                                                                     i & 4 ? 0.75 : 0.0),
                               border);
  EXPECT_FALSE(all_in);
}

TEST(SceneObserver, GivenValuesAndPartialSections) {
  const Scene s = load_ok(std::string("observer:\n"
                                      "  eye: [1.2, -0.9, 0.8]\n"
                                      "  target: [0.3, 0.0, 0.1]\n"
                                      "  width: 800\n"
                                      "  height: 600\n"
                                      "  fx: 600\n"
                                      "  fy: 610\n"
                                      "  cx: 401\n"
                                      "  cy: 298\n") +
                          kObjects);
  const ObserverSpec& o = s.observer;
  EXPECT_TRUE(o.given);
  EXPECT_EQ(o.eye, Eigen::Vector3d(1.2, -0.9, 0.8));
  EXPECT_EQ(o.target, Eigen::Vector3d(0.3, 0.0, 0.1));
  EXPECT_EQ(o.intrinsics.width, 800);
  EXPECT_EQ(o.intrinsics.height, 600);
  EXPECT_EQ(o.intrinsics.fx, 600.0);
  EXPECT_EQ(o.intrinsics.fy, 610.0);
  EXPECT_EQ(o.intrinsics.cx, 401.0);
  EXPECT_EQ(o.intrinsics.cy, 298.0);
  // Only the eye: the default target; only the target: the default eye (derived from
  // the desk and the arm, not from the given target).
  const Scene e = load_ok(std::string("observer: {eye: [0.2, -1.5, 1.0]}\n") + kObjects);
  const ObserverSpec d = default_observer(e.desk, Eigen::Vector3d::Zero());
  EXPECT_EQ(e.observer.eye, Eigen::Vector3d(0.2, -1.5, 1.0));
  EXPECT_NEAR((e.observer.target - d.target).norm(), 0.0, 1e-12);
  const Scene t = load_ok(std::string("observer: {target: [0.4, 0.0, 0.0]}\n") + kObjects);
  EXPECT_NEAR((t.observer.eye - d.eye).norm(), 0.0, 1e-12);
  EXPECT_EQ(t.observer.target, Eigen::Vector3d(0.4, 0.0, 0.0));
  // An empty section: given, all defaults.
  const Scene empty = load_ok(std::string("observer: {}\n") + kObjects);
  EXPECT_TRUE(empty.observer.given);
  EXPECT_NEAR((empty.observer.eye - d.eye).norm(), 0.0, 1e-12);
}

TEST(SceneObserver, BadValuesNameTheirLine) {
  const std::string objects = kObjects;
  expect_error("observer:\n  eye: [1, 2, 3]\n  fov: 60\n" + objects, "unknown key 'fov'", 3);
  expect_error("observer:\n  eye: [1, 2]\n" + objects, "expected a list of 3 numbers", 2);
  expect_error("observer:\n  target: [0, 0, 0]\n  eye: [1, .nan, 3]\n" + objects, "expected a finite number", 3);
  expect_error("observer:\n  eye: [0, 0, .inf]\n" + objects, "expected a finite number", 2);
  expect_error("observer:\n  width: 4\n" + objects, "observer.width", 2);
  expect_error("observer:\n  height: 480\n  fx: 0\n" + objects, "observer.fx", 3);
  expect_error("observer:\n  fy: ten\n" + objects, "expected a finite number, got 'ten'", 2);
  expect_error("observer:\n  target: [0.3, 0.1, 0.2]\n  eye: [0.3, 0.1, 0.2]\n" + objects, "less than 1 mm apart", 3);
  expect_error("observer:\n  target: [0.3, 0.1, 0.2]\n  eye: [0.3, 0.1, 0.2005]\n" + objects, "less than 1 mm apart", 3);
  expect_error("observer: [1, 2, 3]\n" + objects, "observer", 1);
}

TEST(SceneObserver, CameraAxes) {
  ObserverSpec o;
  o.eye = Eigen::Vector3d(0.9, -1.2, 1.0);
  o.target = Eigen::Vector3d(0.2, 0.1, 0.15);
  const slam::Isometry3 T = o.T_world_camera();
  EXPECT_NEAR((T.linear().transpose() * T.linear() - Eigen::Matrix3d::Identity()).norm(), 0.0, 1e-12);
  EXPECT_NEAR(T.linear().determinant(), 1.0, 1e-12);
  EXPECT_NEAR((T.translation() - o.eye).norm(), 0.0, 1e-12);
  // The target projects to the principal point, in front.
  const Eigen::Vector2d c = pixel(o, o.target);
  EXPECT_NEAR(c.x(), o.intrinsics.cx, 1e-9);
  EXPECT_NEAR(c.y(), o.intrinsics.cy, 1e-9);
  EXPECT_GT((T.inverse() * o.target).z(), 0.0);
  // World up is image up: a point above the target is higher in the image (smaller v),
  // at the same u (the image is not rolled).
  const Eigen::Vector2d up = pixel(o, o.target + Eigen::Vector3d(0, 0, 0.1));
  EXPECT_LT(up.y(), c.y() - 10.0);
  EXPECT_NEAR(up.x(), c.x(), 1e-9);
  // Looking along +y (from -y), world +x is to the right.
  ObserverSpec side;
  side.eye = Eigen::Vector3d(0, -1, 0.3);
  side.target = Eigen::Vector3d(0, 0, 0.3);
  EXPECT_GT(pixel(side, Eigen::Vector3d(0.1, 0, 0.3)).x(), side.intrinsics.cx + 10.0);
  // Straight down: world +x is image up; straight up: also.
  ObserverSpec down;
  down.eye = Eigen::Vector3d(0.3, 0.0, 1.0);
  down.target = Eigen::Vector3d(0.3, 0.0, 0.0);
  const Eigen::Vector2d dc = pixel(down, down.target), dx = pixel(down, down.target + Eigen::Vector3d(0.1, 0, 0));
  EXPECT_NEAR(dc.x(), down.intrinsics.cx, 1e-9);
  EXPECT_LT(dx.y(), dc.y() - 10.0);
  EXPECT_NEAR(dx.x(), dc.x(), 1e-9);
  ObserverSpec upward;
  upward.eye = Eigen::Vector3d(0.3, 0.0, 0.0);
  upward.target = Eigen::Vector3d(0.3, 0.0, 1.0);
  const Eigen::Vector2d uc = pixel(upward, upward.target), ux = pixel(upward, upward.target + Eigen::Vector3d(0.1, 0, 0));
  EXPECT_LT(ux.y(), uc.y() - 10.0);
  EXPECT_NEAR(upward.T_world_camera().linear().determinant(), 1.0, 1e-12);
  // No direction: an error.
  ObserverSpec none;
  none.eye = none.target = Eigen::Vector3d(0.1, 0.2, 0.3);
  EXPECT_THROW(none.T_world_camera(), std::invalid_argument);
}
