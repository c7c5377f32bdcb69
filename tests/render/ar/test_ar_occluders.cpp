// The AR compositor's occluders (issue 16: the arm's own links hide virtual models): a
// virtual cube seen frontally, a box occluder between it and the camera covering part of
// it. Known answers from the pinhole projection of the two front faces (axis-aligned
// rectangles: both boxes straddle the optical axis, so each one's front face is its whole
// silhouette): visible = cube face - overlap, within 2 %.
#include <gtest/gtest.h>

#include <cstdio>
#include <limits>
#include <opencv2/core.hpp>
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

// The image rectangle (continuous pixel coordinates: pixel (u, v) covers [u - 0.5, u + 0.5))
// of the camera-frame rectangle x in [x0, x1], y in [y0, y1] at depth z (camera at the
// world origin looking along +z: world = camera frame).
cv::Rect2d projected_rect(const slam::PinholeCamera& K, double x0, double x1, double y0, double y1, double z) {
  const double u0 = K.fx * x0 / z + K.cx + 0.5, u1 = K.fx * x1 / z + K.cx + 0.5;
  const double v0 = K.fy * y0 / z + K.cy + 0.5, v1 = K.fy * y1 / z + K.cy + 0.5;
  return {u0, v0, u1 - u0, v1 - v0};
}

// The virtual cube: half 0.2 m around (0, 0, 1.5): its front face z = 1.3.
constexpr double kCubeHalf = 0.2, kCubeZ = 1.5;
// The occluder: a box x in [-0.05, 0.25], y in [-0.05, 0.30], z in [0.75, 0.85] m.
const Eigen::Vector3d kOccluderHalf(0.15, 0.175, 0.05);
const Eigen::Vector3d kOccluderCentre(0.10, 0.125, 0.80);

struct Fixture {
  ar::ArCompositor compositor;
  int cube_model = -1;
  int box_mesh = -1;
  ar::RenderCamera cam;
  cv::Mat background = cv::Mat(480, 640, CV_8UC3, cv::Scalar(40, 90, 140));
  Fixture() {
    cam.K = kinect();
    ar::GltfModel m;
    ar::GltfPrimitive p;
    p.mesh = ar::make_cuboid(Eigen::Vector3d::Constant(kCubeHalf), 0.0);
    for (const auto& v : p.mesh.positions) m.bounds.extend(v);
    m.primitives.push_back(p);
    cube_model = compositor.add_model(m);
    box_mesh = compositor.add_occluder_mesh(ar::make_cuboid(kOccluderHalf, 0.0));
  }
  std::vector<ar::ArInstance> cube() const {
    ar::ArInstance in;
    in.model = cube_model;
    in.T_world_model(2, 3) = static_cast<float>(kCubeZ);
    return {in};
  }
  ar::ArOccluder occluder_at(const Eigen::Vector3d& c) const {
    ar::ArOccluder o;
    o.mesh = box_mesh;
    o.T_world_mesh.block<3, 1>(0, 3) = c.cast<float>();
    return o;
  }
  double visible_px(const ar::ArOptions& opt, const cv::Mat& depth = cv::Mat()) {
    return cv::countNonZero(compositor.compose(cam, background, cube(), opt, depth).virtual_mask);
  }
};

ar::ArOptions options(ar::ArOcclusion occlusion) {
  ar::ArOptions o;
  o.occlusion = occlusion;
  o.contact_shadow = false;
  return o;
}

const double kCubeFrontZ = kCubeZ - kCubeHalf;
const double kOccluderFrontZ = kOccluderCentre.z() - kOccluderHalf.z();

cv::Rect2d cube_face(const slam::PinholeCamera& K) {
  return projected_rect(K, -kCubeHalf, kCubeHalf, -kCubeHalf, kCubeHalf, kCubeFrontZ);
}

cv::Rect2d occluder_face(const slam::PinholeCamera& K, const Eigen::Vector3d& c) {
  const Eigen::Vector3d lo = c - kOccluderHalf, hi = c + kOccluderHalf;
  return projected_rect(K, lo.x(), hi.x(), lo.y(), hi.y(), kOccluderFrontZ);
}

}  // namespace

TEST(ArOccluders, HideTheCubeExactlyWhereTheyCoverIt) {
  Fixture f;
  f.compositor.set_occluders({f.occluder_at(kOccluderCentre)});
  const double full = cube_face(f.cam.K).area();
  const double overlap = (cube_face(f.cam.K) & occluder_face(f.cam.K, kOccluderCentre)).area();
  ASSERT_GT(overlap, 0.2 * full);  // really a partial occlusion
  ASSERT_LT(overlap, 0.8 * full);
  const double expected = full - overlap;
  const double visible = f.visible_px(options(ar::ArOcclusion::map_solids));
  EXPECT_NEAR(visible, expected, 0.02 * expected) << "full " << full << " overlap " << overlap;
  std::printf("occluder in front: %.0f px visible, analytic %.1f px (%+.2f %%); it covers %.1f of %.1f px\n",
              visible, expected, 100.0 * (visible - expected) / expected, overlap, full);

  // Also in sensor-depth mode: with no depth measured at all (0 everywhere) the occluder
  // alone hides the same part; with a measured wall nearer than the cube over the rest
  // of the image, both hide.
  cv::Mat no_depth(480, 640, CV_32FC1, cv::Scalar(0.0f));
  const double with_sensor = f.visible_px(options(ar::ArOcclusion::sensor_depth), no_depth);
  EXPECT_NEAR(with_sensor, expected, 0.02 * expected);
  cv::Mat left_wall = no_depth.clone();
  left_wall(cv::Rect(0, 0, 320, 480)).setTo(1.0f);  // u < 320 (x < 0 on the image): at 1 m
  const cv::Rect2d left(0, 0, 320, 480);
  const cv::Rect2d face = cube_face(f.cam.K), occ = occluder_face(f.cam.K, kOccluderCentre);
  // Visible = face - (left half or occluder) = face - left - occluder + (left & occluder).
  const double both = face.area() - (face & left).area() - (face & occ).area() + (face & occ & left).area();
  EXPECT_NEAR(f.visible_px(options(ar::ArOcclusion::sensor_depth), left_wall), both, 0.02 * both);

  // ArOcclusion::none: the occluder has no effect.
  const double none = f.visible_px(options(ar::ArOcclusion::none));
  EXPECT_NEAR(none, full, 0.02 * full);
}

TEST(ArOccluders, MovedAsideHidesNothingAndIsNeverDrawnInColour) {
  Fixture f;
  const Eigen::Vector3d aside = kOccluderCentre + Eigen::Vector3d(-0.45, 0.0, 0.0);  // x in [-0.5, -0.2]
  ASSERT_EQ((cube_face(f.cam.K) & occluder_face(f.cam.K, aside)).area(), 0.0);
  ASSERT_GT(occluder_face(f.cam.K, aside).x + occluder_face(f.cam.K, aside).width, 0.0);  // still in the image
  f.compositor.set_occluders({f.occluder_at(aside)});
  const double full = cube_face(f.cam.K).area();
  const double visible = f.visible_px(options(ar::ArOcclusion::map_solids));
  EXPECT_NEAR(visible, full, 0.02 * full);
  std::printf("occluder aside: %.0f px visible, analytic %.1f px (%+.2f %%)\n", visible, full,
              100.0 * (visible - full) / full);

  // Depth only: without virtual models the frame is the camera image, in every mode,
  // also with the wireframe on (it draws the map's solids, not the occluders).
  f.compositor.set_occluders({f.occluder_at(kOccluderCentre)});
  cv::Mat no_depth(480, 640, CV_32FC1, cv::Scalar(0.0f));
  for (ar::ArOcclusion mode : {ar::ArOcclusion::map_solids, ar::ArOcclusion::sensor_depth, ar::ArOcclusion::none}) {
    ar::ArOptions opt = options(mode);
    opt.wireframe = true;
    const ar::ArFrame fr = f.compositor.compose(f.cam, f.background, {}, opt, no_depth);
    cv::Mat diff;
    cv::absdiff(fr.bgr, f.background, diff);
    EXPECT_EQ(cv::countNonZero(diff.reshape(1)), 0);
    EXPECT_EQ(cv::countNonZero(fr.virtual_mask), 0);
  }
  // An empty occluder list: nothing hidden.
  f.compositor.set_occluders({});
  EXPECT_NEAR(f.visible_px(options(ar::ArOcclusion::map_solids)), full, 0.02 * full);
}

TEST(ArOccluders, BadMeshesAndIndicesAreRenderErrors) {
  Fixture f;
  EXPECT_THROW(f.compositor.add_occluder_mesh(ar::MeshData{}), ar::RenderError);
  ar::MeshData bad = ar::make_cuboid(Eigen::Vector3d::Constant(0.1), 0.0);
  bad.indices.push_back(9999);
  bad.indices.push_back(0);
  bad.indices.push_back(1);
  EXPECT_THROW(f.compositor.add_occluder_mesh(bad), ar::RenderError);
  ar::MeshData nan = ar::make_cuboid(Eigen::Vector3d::Constant(0.1), 0.0);
  nan.positions[0].x() = std::numeric_limits<float>::quiet_NaN();
  EXPECT_THROW(f.compositor.add_occluder_mesh(nan), ar::RenderError);
  ar::ArOccluder unknown;
  unknown.mesh = f.box_mesh + 1;
  EXPECT_THROW(f.compositor.set_occluders({unknown}), ar::RenderError);
  unknown.mesh = -1;
  EXPECT_THROW(f.compositor.set_occluders({unknown}), ar::RenderError);
  ar::ArOccluder non_finite = f.occluder_at(kOccluderCentre);
  non_finite.T_world_mesh(0, 3) = std::numeric_limits<float>::infinity();
  EXPECT_THROW(f.compositor.set_occluders({f.occluder_at(kOccluderCentre), non_finite}), ar::RenderError);
  // The failed calls changed nothing: no occluder yet, the whole cube shows.
  const double full = cube_face(f.cam.K).area();
  EXPECT_NEAR(f.visible_px(options(ar::ArOcclusion::map_solids)), full, 0.02 * full);
  // A second mesh gets the next index.
  EXPECT_EQ(f.compositor.add_occluder_mesh(ar::make_cylinder(0.05, 0.1, 24, 0.0)), f.box_mesh + 1);
}
