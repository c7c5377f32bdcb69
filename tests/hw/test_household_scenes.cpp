// The household scenes (assets/scenes/household, issue 17): every file loads, has 5-10
// objects standing on and inside the desk within the arm's workspace, no two objects
// overlap (neither their true solids' footprints nor the outlines of their meshes), and
// every object covers at least 200 pixels in one of the four init views (noise off).
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "activemap/hw/sim/ground_truth.hpp"
#include "activemap/hw/sim/scene_loader.hpp"
#include "activemap/hw/sim/sim_camera.hpp"
#include "activemap/render/mesh_data.hpp"
#include "activemap/slam/eval/iou_footprint.hpp"
#include "activemap/slam/geometry/footprint.hpp"
#include "activemap/slam/nbv/init_views.hpp"
#include "common/temp_dir.hpp"

using namespace activemap;
namespace sim = activemap::hw::sim;
namespace eval = activemap::slam::eval;

namespace {

constexpr double kMaxTrueOverlapM2 = 1e-4;   // 1 cm^2 of the true footprints
constexpr double kMaxMeshOverlapM2 = 1e-6;   // 1 mm^2 of the meshes' top-view outlines
constexpr int kMinVisiblePixels = 200;

std::vector<std::filesystem::path> household_scenes() {
  std::vector<std::filesystem::path> files;
  const auto dir = activemap::testing::source_dir() / "assets/scenes/household";
  for (const auto& e : std::filesystem::directory_iterator(dir))
    if (e.is_regular_file() && e.path().extension() == ".yaml") files.push_back(e.path());
  std::sort(files.begin(), files.end());
  return files;
}

std::string name_of(const std::filesystem::path& f) { return f.filename().string(); }

// Top view of the true solid: the cuboid's rectangle, or the polygon circumscribing the
// cylinder's disc (so it covers the disc).
slam::Polygon2 true_footprint(const eval::ObjectSolid& s) {
  if (s.is_cylinder()) return slam::disc_polygon(s.centre.head<2>(), s.radius(), 64);
  return eval::cuboid_footprint(s);
}

// Top view of what is drawn: the convex hull of the mesh's vertices in the world (a mesh
// object), else the true footprint.
slam::Polygon2 drawn_footprint(const sim::Scene& scene, size_t i, const eval::ObjectSolid& s) {
  const sim::SceneObject& o = scene.objects[i];
  if (!o.is_mesh()) return true_footprint(s);
  const Eigen::Affine3d T_world_mesh = Eigen::Affine3d(scene.T_world_object(i).matrix()) * o.T_object_mesh;
  std::vector<Eigen::Vector2d> xy;
  xy.reserve(o.mesh_data->positions.size());
  for (const auto& p : o.mesh_data->positions) xy.push_back((T_world_mesh * p.cast<double>()).head<2>());
  return slam::convex_hull(std::move(xy));
}

double overlap_area(const slam::Polygon2& a, const slam::Polygon2& b) {
  return eval::polygon_area(eval::convex_polygon_intersection(a, b));
}

}  // namespace

TEST(HouseholdScenes, AtLeastSevenSceneFilesAreShipped) {
  EXPECT_GE(household_scenes().size(), 7u);
}

TEST(HouseholdScenes, EachLoadsWithFiveToTenObjectsOnTheDeskInsideTheArmsWorkspace) {
  for (const auto& f : household_scenes()) {
    const sim::SceneLoadResult r = sim::load_scene(f);
    ASSERT_TRUE(r.scene.has_value()) << name_of(f) << ": " << (r.errors.empty() ? "" : r.errors[0].str());
    const sim::Scene& scene = *r.scene;
    EXPECT_GE(scene.objects.size(), 5u) << name_of(f);
    EXPECT_LE(scene.objects.size(), 10u) << name_of(f);
    const auto solids = sim::truth_solids(scene);
    ASSERT_EQ(solids.size(), scene.objects.size());
    for (const auto& s : solids) {
      ASSERT_TRUE(s.valid()) << name_of(f) << " " << s.name;
      // stands on the desk: the solid's bottom is the desk surface
      EXPECT_NEAR(s.centre.z() - s.half_extents.z(), scene.desk.height, 1e-9) << name_of(f) << " " << s.name;
      EXPECT_TRUE(slam::polygon_inside_box(true_footprint(s), scene.desk.min_corner(), scene.desk.max_corner()))
          << name_of(f) << " " << s.name << " leaves the desk";
      // where the arm works on the paper scenes: 0.2-0.65 m out, at most 0.35 m to the side
      EXPECT_GE(s.centre.x(), 0.18) << name_of(f) << " " << s.name;
      EXPECT_LE(s.centre.x(), 0.66) << name_of(f) << " " << s.name;
      EXPECT_LE(std::abs(s.centre.y()), 0.35) << name_of(f) << " " << s.name;
    }
  }
}

TEST(HouseholdScenes, NoTwoObjectsOverlapNeitherTheirSolidsNorTheirMeshes) {
  for (const auto& f : household_scenes()) {
    const sim::Scene scene = sim::load_scene_or_throw(f);
    const auto solids = sim::truth_solids(scene);
    std::vector<slam::Polygon2> truth, drawn;
    for (size_t i = 0; i < solids.size(); ++i) {
      truth.push_back(true_footprint(solids[i]));
      drawn.push_back(drawn_footprint(scene, i, solids[i]));
      ASSERT_GE(drawn.back().size(), 3u) << name_of(f) << " " << solids[i].name;
    }
    for (size_t i = 0; i < solids.size(); ++i) {
      for (size_t j = i + 1; j < solids.size(); ++j) {
        EXPECT_LT(overlap_area(truth[i], truth[j]), kMaxTrueOverlapM2)
            << name_of(f) << ": true solids of " << solids[i].name << " and " << solids[j].name;
        EXPECT_LT(overlap_area(drawn[i], drawn[j]), kMaxMeshOverlapM2)
            << name_of(f) << ": meshes of " << solids[i].name << " and " << solids[j].name;
      }
    }
  }
}

TEST(HouseholdScenes, EveryObjectIsSeenByAtLeastOneInitView) {
  sim::SimCameraOptions no_noise;
  no_noise.sensor_noise = false;
  no_noise.detector_noise = false;
  for (const auto& f : household_scenes()) {
    const sim::Scene scene = sim::load_scene_or_throw(f);
    sim::SimCamera camera(scene, no_noise);
    const auto views = slam::nbv::init_views(scene.desk.min_corner(), scene.desk.max_corner(), scene.desk.height,
                                             scene.arm.T_world_base.translation().head<2>());
    ASSERT_EQ(views.size(), 4u);
    std::vector<int> best(scene.objects.size(), 0);  // most pixels of object i in one view
    for (size_t k = 0; k < views.size(); ++k) {
      const sim::SimFrame frame = camera.capture(views[k], k);
      std::map<uint16_t, int> pixels;
      for (int v = 0; v < frame.ids.rows; ++v)
        for (int u = 0; u < frame.ids.cols; ++u) ++pixels[frame.ids.at<uint16_t>(v, u)];
      for (size_t i = 0; i < scene.objects.size(); ++i)
        best[i] = std::max(best[i], pixels[static_cast<uint16_t>(i + 1)]);
    }
    for (size_t i = 0; i < scene.objects.size(); ++i)
      EXPECT_GE(best[i], kMinVisiblePixels) << name_of(f) << ": " << scene.objects[i].name;
  }
}
