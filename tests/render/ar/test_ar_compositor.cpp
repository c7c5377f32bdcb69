// The AR compositor against analytic projections: a virtual cube behind a mapped box is
// hidden exactly where the box covers it, in front of it fully visible; the same with
// the sensor-depth occlusion; the contact shadow and the wireframe; bad input.
#include <gtest/gtest.h>

#include <cstdio>
#include <opencv2/imgproc.hpp>
#include <vector>

#include "activemap/render/ar_compositor.hpp"
#include "activemap/render/render_error.hpp"

namespace ar = activemap::render;
namespace slam = activemap::slam;

namespace {

slam::PinholeCamera kinect() {
  slam::PinholeCamera K;
  K.width = 640;
  K.height = 480;
  K.fx = 525.0;
  K.fy = 525.0;
  K.cx = 319.5;
  K.cy = 239.5;
  return K;
}

ar::GltfModel cube_model(double half) {
  ar::GltfModel m;
  ar::GltfPrimitive p;
  p.mesh = ar::make_cuboid(Eigen::Vector3d::Constant(half), 0.0);
  p.base_colour = {0.9f, 0.2f, 0.1f, 1.0f};
  for (const auto& v : p.mesh.positions) m.bounds.extend(v);
  m.primitives.push_back(p);
  return m;
}

// Area (px^2) of the convex hull of the projected corners of an axis-aligned box (camera
// at the origin looking along +z, so world = camera frame), as a polygon.
std::vector<cv::Point2f> projected_hull(const slam::PinholeCamera& K, const Eigen::Vector3d& c, double half) {
  std::vector<cv::Point2f> pts, hull;
  for (int i = 0; i < 8; ++i) {
    const Eigen::Vector3d p = c + half * Eigen::Vector3d(i & 1 ? 1 : -1, i & 2 ? 1 : -1, i & 4 ? 1 : -1);
    pts.emplace_back(static_cast<float>(K.fx * p.x() / p.z() + K.cx), static_cast<float>(K.fy * p.y() / p.z() + K.cy));
  }
  cv::convexHull(pts, hull);
  return hull;
}

double intersection_area(const std::vector<cv::Point2f>& a, const std::vector<cv::Point2f>& b) {
  std::vector<cv::Point2f> out;
  return cv::intersectConvexConvex(a, b, out, true);
}

struct Fixture {
  ar::ArCompositor compositor;
  int cube = compositor.add_model(cube_model(1.0));  // unit half extent, scaled per instance
  ar::RenderCamera cam;
  cv::Mat background = cv::Mat(480, 640, CV_8UC3, cv::Scalar(40, 90, 140));
  Fixture() { cam.K = kinect(); }
  ar::ArInstance cube_at(const Eigen::Vector3d& c, double half) const {
    ar::ArInstance in;
    in.model = cube;
    in.T_world_model = Eigen::Matrix4f::Identity();
    in.T_world_model.topLeftCorner<3, 3>() *= static_cast<float>(half);
    in.T_world_model.block<3, 1>(0, 3) = c.cast<float>();
    return in;
  }
};

// Large in the image (about 140 px and more), so that the pixel grid's error along the
// outlines stays well under 1 % of the areas.
const Eigen::Vector3d kBoxCentre(0.0, 0.0, 1.0);
constexpr double kBoxHalf = 0.12;

}  // namespace

TEST(ArCompositor, MappedBoxHidesTheCubeBehindItExactlyWhereItCoversIt) {
  Fixture f;
  ar::ArSolid box;
  box.T_world_solid.translation() = kBoxCentre;
  box.half_extents = Eigen::Vector3d::Constant(kBoxHalf);
  f.compositor.set_solids({box});
  const Eigen::Vector3d cube_c(0.2, 0.1, 1.7);
  const double cube_half = 0.2;
  ar::ArOptions opt;
  opt.contact_shadow = false;
  const ar::ArFrame fr = f.compositor.compose(f.cam, f.background, {f.cube_at(cube_c, cube_half)}, opt);
  ASSERT_EQ(fr.bgr.size(), cv::Size(640, 480));
  ASSERT_EQ(fr.virtual_mask.size(), cv::Size(640, 480));

  const auto cube_hull = projected_hull(f.cam.K, cube_c, cube_half);
  const auto box_hull = projected_hull(f.cam.K, kBoxCentre, kBoxHalf);
  const double full = cv::contourArea(cube_hull);
  const double covered = intersection_area(cube_hull, box_hull);
  ASSERT_GT(covered, 0.2 * full);  // the case really is a partial occlusion
  ASSERT_LT(covered, 0.8 * full);
  const double expected = full - covered;
  const double visible = cv::countNonZero(fr.virtual_mask);
  EXPECT_NEAR(visible, expected, 0.01 * expected) << "full " << full << " covered " << covered;
  std::printf("behind the box: %.0f px visible, analytic %.1f px (%+.2f %%); box covers %.1f of %.1f px\n", visible,
              expected, 100.0 * (visible - expected) / expected, covered, full);

  // Without occlusion the whole cube shows.
  opt.occlusion = ar::ArOcclusion::none;
  const ar::ArFrame all = f.compositor.compose(f.cam, f.background, {f.cube_at(cube_c, cube_half)}, opt);
  EXPECT_NEAR(cv::countNonZero(all.virtual_mask), full, 0.01 * full);
  // The background is the camera image where no model is.
  EXPECT_EQ(fr.bgr.at<cv::Vec3b>(5, 5), cv::Vec3b(40, 90, 140));
}

TEST(ArCompositor, CubeInFrontOfTheBoxIsFullyVisible) {
  Fixture f;
  ar::ArSolid box;
  box.T_world_solid.translation() = kBoxCentre;
  box.half_extents = Eigen::Vector3d::Constant(kBoxHalf);
  f.compositor.set_solids({box});
  const Eigen::Vector3d cube_c(0.05, 0.03, 0.6);
  const double cube_half = 0.1;
  ar::ArOptions opt;
  opt.contact_shadow = false;
  const ar::ArFrame fr = f.compositor.compose(f.cam, f.background, {f.cube_at(cube_c, cube_half)}, opt);
  const double full = cv::contourArea(projected_hull(f.cam.K, cube_c, cube_half));
  const double visible = cv::countNonZero(fr.virtual_mask);
  EXPECT_NEAR(visible, full, 0.01 * full);
  std::printf("in front: %.0f px visible, analytic %.1f px (%+.2f %%)\n", visible, full, 100.0 * (visible - full) / full);
}

TEST(ArCompositor, SensorDepthHidesTheCubeWhereTheDepthIsNearer) {
  Fixture f;
  // A fronto-parallel wall at 0.9 m over the rectangle u in [250, 350), v in [180, 300);
  // no measurement (0) elsewhere.
  cv::Mat depth(480, 640, CV_32FC1, cv::Scalar(0.0f));
  depth(cv::Rect(250, 180, 100, 120)).setTo(0.9f);
  const Eigen::Vector3d cube_c(0.1, 0.0, 1.2);
  const double cube_half = 0.15;
  ar::ArOptions opt;
  opt.contact_shadow = false;
  opt.occlusion = ar::ArOcclusion::sensor_depth;
  const ar::ArFrame fr = f.compositor.compose(f.cam, f.background, {f.cube_at(cube_c, cube_half)}, opt, depth);
  const auto hull = projected_hull(f.cam.K, cube_c, cube_half);
  // Pixel (u, v) covers [u - 0.5, u + 0.5): the rectangle's area in continuous coordinates.
  const std::vector<cv::Point2f> rect = {{249.5f, 179.5f}, {349.5f, 179.5f}, {349.5f, 299.5f}, {249.5f, 299.5f}};
  const double full = cv::contourArea(hull), covered = intersection_area(hull, rect);
  ASSERT_GT(covered, 0.2 * full);
  const double expected = full - covered;
  const double visible = cv::countNonZero(fr.virtual_mask);
  EXPECT_NEAR(visible, expected, 0.01 * expected);
  std::printf("sensor depth: %.0f px visible, analytic %.1f px (%+.2f %%)\n", visible, expected,
              100.0 * (visible - expected) / expected);
  // A wall behind the cube hides nothing.
  depth.setTo(0.0f);
  depth(cv::Rect(250, 180, 100, 120)).setTo(2.0f);
  const ar::ArFrame behind = f.compositor.compose(f.cam, f.background, {f.cube_at(cube_c, cube_half)}, opt, depth);
  EXPECT_NEAR(cv::countNonZero(behind.virtual_mask), full, 0.01 * full);
}

TEST(ArCompositor, ContactShadowDarkensTheDeskUnderARestingModelOnly) {
  Fixture f;
  // Camera 0.6 m above a desk at z = 0, looking straight down (OpenCV: z forward = -world z).
  f.cam.T_world_camera.linear() << 1, 0, 0, 0, -1, 0, 0, 0, -1;
  f.cam.T_world_camera.translation() = Eigen::Vector3d(0, 0, 0.6);
  f.compositor.set_desk_height(0.0);
  cv::Mat grey(480, 640, CV_8UC3, cv::Scalar(200, 200, 200));
  ar::ArOptions opt;
  const ar::ArFrame on_desk = f.compositor.compose(f.cam, grey, {f.cube_at({0, 0, 0.03}, 0.03)}, opt);
  // Just outside the cube's image (half 0.03 m at 0.57-0.6 m: about 28 px), inside the shadow.
  const cv::Vec3b near = on_desk.bgr.at<cv::Vec3b>(240, 320 + 32);
  EXPECT_EQ(on_desk.virtual_mask.at<uint8_t>(240, 320 + 32), 0);
  EXPECT_LT(near[0], 190);
  EXPECT_EQ(on_desk.bgr.at<cv::Vec3b>(20, 20), cv::Vec3b(200, 200, 200));  // far away: untouched
  // 0.32 m up (and out of the image): its shadow would be around u = 320 + 175.
  const ar::ArFrame high = f.compositor.compose(f.cam, grey, {f.cube_at({0.2, 0.0, 0.35}, 0.03)}, opt);
  EXPECT_EQ(high.bgr.at<cv::Vec3b>(240, 320 + 175 + 32), cv::Vec3b(200, 200, 200));
  const ar::ArFrame low = f.compositor.compose(f.cam, grey, {f.cube_at({0.2, 0.0, 0.03}, 0.03)}, opt);
  EXPECT_LT(low.bgr.at<cv::Vec3b>(240, 320 + 175 + 32)[0], 190);  // the same place resting: shadow
  opt.contact_shadow = false;
  const ar::ArFrame off = f.compositor.compose(f.cam, grey, {f.cube_at({0, 0, 0.03}, 0.03)}, opt);
  EXPECT_EQ(off.bgr.at<cv::Vec3b>(240, 320 + 32), cv::Vec3b(200, 200, 200));
}

TEST(ArCompositor, WireframeDrawsTheMapSolidsOnlyWhenAsked) {
  Fixture f;
  ar::ArSolid cyl;
  cyl.kind = ar::ArSolid::Kind::cylinder;
  cyl.T_world_solid.translation() = kBoxCentre;
  cyl.half_extents = {0.05, 0.05, 0.08};
  f.compositor.set_solids({cyl});
  cv::Mat black(480, 640, CV_8UC3, cv::Scalar(0, 0, 0));
  ar::ArOptions opt;
  opt.contact_shadow = false;
  const ar::ArFrame plain = f.compositor.compose(f.cam, black, {}, opt);
  EXPECT_EQ(cv::countNonZero(plain.bgr.reshape(1)), 0);
  opt.wireframe = true;
  const ar::ArFrame wire = f.compositor.compose(f.cam, black, {}, opt);
  std::vector<cv::Mat> ch;
  cv::split(wire.bgr, ch);
  EXPECT_GT(cv::countNonZero(ch[1]), 200);  // green lines
  EXPECT_EQ(cv::countNonZero(wire.virtual_mask), 0);
}

TEST(ArCompositor, BadInputIsAnError) {
  Fixture f;
  EXPECT_THROW(f.compositor.compose(f.cam, cv::Mat(240, 320, CV_8UC3), {}), ar::RenderError);
  EXPECT_THROW(f.compositor.compose(f.cam, f.background, {ar::ArInstance{7, Eigen::Matrix4f::Identity()}}),
               ar::RenderError);
  ar::ArOptions opt;
  opt.occlusion = ar::ArOcclusion::sensor_depth;
  EXPECT_THROW(f.compositor.compose(f.cam, f.background, {}, opt), ar::RenderError);  // no depth image
  ar::ArSolid bad;
  bad.half_extents = {0.1, -0.1, 0.1};
  EXPECT_THROW(f.compositor.set_solids({bad}), ar::RenderError);
  EXPECT_THROW(f.compositor.add_model(ar::GltfModel{}), ar::RenderError);
}

TEST(ArCompositor, ShadowOnATiltedDeskPlaneIsTheSameSceneTurned) {
  // The resting-cube scene of the test above, and the same scene turned and moved (camera,
  // cube, desk plane and light): a world whose up is not z (a recording's world). The
  // frames must match: the shadow lies on the desk plane given, not on z = const.
  // 57 deg about a horizontal axis (the shadow's blob is aligned with the desk frame that
  // set_desk_plane makes, the shortest turn from z to the normal: this very R).
  const Eigen::Matrix3d R =
      Eigen::AngleAxisd(1.0, Eigen::Vector3d(std::cos(0.4), std::sin(0.4), 0.0)).toRotationMatrix();
  const Eigen::Vector3d shift(0.3, -0.2, 0.9);
  cv::Mat grey(480, 640, CV_8UC3, cv::Scalar(200, 200, 200));
  ar::ArOptions opt;
  auto render = [&](const Eigen::Matrix3d& Rw, const Eigen::Vector3d& tw, bool plane) {
    Fixture f;
    slam::Isometry3 T_new_old = slam::Isometry3::Identity();
    T_new_old.linear() = Rw;
    T_new_old.translation() = tw;
    slam::Isometry3 cam = slam::Isometry3::Identity();
    cam.linear() << 1, 0, 0, 0, -1, 0, 0, 0, -1;
    cam.translation() = Eigen::Vector3d(0, 0, 0.6);
    f.cam.T_world_camera = T_new_old * cam;
    const Eigen::Vector3d up = Rw * Eigen::Vector3d::UnitZ();
    if (plane)
      f.compositor.set_desk_plane(2.0 * up, -2.0 * up.dot(tw));  // any length of normal
    else
      f.compositor.set_desk_height(0.0);
    f.compositor.set_lights({{(Rw * Eigen::Vector3d(0.3, 0.2, -1.0)).cast<float>(), Eigen::Vector3f(1, 1, 1), 0.6f}},
                            0.4f);
    ar::ArInstance in = f.cube_at({0, 0, 0.03}, 0.03);
    in.T_world_model = T_new_old.matrix().cast<float>() * in.T_world_model;
    return f.compositor.compose(f.cam, grey, {in}, opt);
  };
  const ar::ArFrame flat = render(Eigen::Matrix3d::Identity(), Eigen::Vector3d::Zero(), false);
  const ar::ArFrame turned = render(R, shift, true);
  EXPECT_LT(flat.bgr.at<cv::Vec3b>(240, 320 + 32)[0], 190);  // there is a shadow
  cv::Mat diff, grey_diff;
  cv::absdiff(flat.bgr, turned.bgr, diff);
  cv::cvtColor(diff, grey_diff, cv::COLOR_BGR2GRAY);
  EXPECT_LT(cv::countNonZero(grey_diff > 8), 40);  // a few edge pixels of float rounding at most
  EXPECT_EQ(turned.bgr.at<cv::Vec3b>(240, 320 + 32), flat.bgr.at<cv::Vec3b>(240, 320 + 32));
  Fixture g;
  EXPECT_THROW(g.compositor.set_desk_plane(Eigen::Vector3d::Zero(), 0.0), ar::RenderError);
}
