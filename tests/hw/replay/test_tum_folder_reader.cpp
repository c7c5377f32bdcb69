// TUM folders: association, intrinsics, and every kind of bad input gives a clear message
// or a logged skip, never a crash.
#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>

#include "activemap/hw/replay/tum_folder_reader.hpp"
#include "activemap/hw/replay/tum_frame_source.hpp"
#include "common/temp_dir.hpp"

using namespace activemap;
using namespace activemap::hw::replay;

namespace {
// A folder with n frames: rgb at t = 10 + i/30, depth 10 ms later.
void make_folder(const activemap::testing::TempDir& d, int n, bool with_rgb_txt = true) {
  std::filesystem::create_directories(d.path() / "rgb");
  std::filesystem::create_directories(d.path() / "depth");
  std::string rgb = "# color images\n", depth = "# depth maps\n";
  for (int i = 0; i < n; ++i) {
    char tr[32], td[32];
    std::snprintf(tr, sizeof tr, "%.6f", 10.0 + i / 30.0);
    std::snprintf(td, sizeof td, "%.6f", 10.0 + i / 30.0 + 0.01);
    cv::imwrite((d.path() / "rgb" / (std::string(tr) + ".png")).string(), cv::Mat(48, 64, CV_8UC3, cv::Scalar(i, 2, 3)));
    cv::imwrite((d.path() / "depth" / (std::string(td) + ".png")).string(), cv::Mat(48, 64, CV_16U, cv::Scalar(5000)));
    rgb += std::string(tr) + " rgb/" + tr + ".png\n";
    depth += std::string(td) + " depth/" + td + ".png\n";
  }
  if (with_rgb_txt) d.write("rgb.txt", rgb);
  d.write("depth.txt", depth);
  d.write("intrinsics.yaml", "fx: 50\nfy: 50\ncx: 31.5\ncy: 23.5\nwidth: 64\nheight: 48\n");
}
}  // namespace

TEST(TumFolderReader, AssociatesByTimestampAndReadsMetricDepth) {
  activemap::testing::TempDir d;
  make_folder(d, 4);
  std::string err;
  auto r = TumFolderReader::open(d.path(), {}, &err);
  ASSERT_TRUE(r) << err;
  EXPECT_EQ(r->size(), 4u);
  EXPECT_EQ(r->intrinsics().K.fx, 50.0);
  auto f = r->read(2, &err);
  ASSERT_TRUE(f) << err;
  EXPECT_NEAR(f->timestamp, 10.0 + 2 / 30.0, 1e-6);
  EXPECT_NEAR(f->depth_time_offset, 0.01, 1e-6);
  EXPECT_FLOAT_EQ(f->depth.at<float>(10, 10), 1.0f);
  EXPECT_EQ(f->bgr.at<cv::Vec3b>(0, 0)[0], 2);
  // Stride.
  TumReaderOptions o;
  o.stride = 3;
  EXPECT_EQ(TumFolderReader::open(d.path(), o, &err)->size(), 2u);
}

TEST(TumFolderReader, FramesCarryTheKinectRollingShutter) {
  activemap::testing::TempDir d;
  make_folder(d, 2);
  std::string err;
  auto r = TumFolderReader::open(d.path(), {}, &err);
  ASSERT_TRUE(r) << err;
  EXPECT_EQ(r->read(0, &err)->rolling_shutter_s, TumReaderOptions{}.rolling_shutter_s);
  EXPECT_GT(TumReaderOptions{}.rolling_shutter_s, 0.0);
  TumReaderOptions o;
  o.rolling_shutter_s = 0.0;
  EXPECT_EQ(TumFolderReader::open(d.path(), o, &err)->read(1, &err)->rolling_shutter_s, 0.0);
}

TEST(TumFolderReader, AssociationKeepsEveryFrameWhenDepthRunsHalfAFrameOff) {
  // fr1-like: depth 12-17 ms before colour. The closest-pair-first rule would give colour
  // frame 1 the depth after it (15.5 ms) and so drop frame 2; the in-order association
  // pairs all three with the depth before each, and ignores a stale associations.txt.
  activemap::testing::TempDir d;
  std::filesystem::create_directories(d.path() / "rgb");
  std::filesystem::create_directories(d.path() / "depth");
  const double tr[3] = {10.175, 10.2112, 10.2433}, td[4] = {10.1604, 10.1943, 10.2267, 10.2629};
  std::string rgb, depth;
  for (double t : tr) {
    char s[32];
    std::snprintf(s, sizeof s, "%.6f", t);
    cv::imwrite((d.path() / "rgb" / (std::string(s) + ".png")).string(), cv::Mat(48, 64, CV_8UC3, cv::Scalar(1, 2, 3)));
    rgb += std::string(s) + " rgb/" + s + ".png\n";
  }
  for (double t : td) {
    char s[32];
    std::snprintf(s, sizeof s, "%.6f", t);
    cv::imwrite((d.path() / "depth" / (std::string(s) + ".png")).string(), cv::Mat(48, 64, CV_16U, cv::Scalar(5000)));
    depth += std::string(s) + " depth/" + s + ".png\n";
  }
  d.write("rgb.txt", rgb);
  d.write("depth.txt", depth);
  d.write("associations.txt", "10.175000 rgb/10.175000.png 10.160400 depth/10.160400.png\n");
  d.write("intrinsics.yaml", "fx: 50\nfy: 50\ncx: 31.5\ncy: 23.5\nwidth: 64\nheight: 48\n");
  std::string err;
  auto r = TumFolderReader::open(d.path(), {}, &err);
  ASSERT_TRUE(r) << err;
  ASSERT_EQ(r->size(), 3u);
  for (size_t i = 0; i < 3; ++i) {
    EXPECT_NEAR(r->entries()[i].t_rgb, tr[i], 1e-9);
    EXPECT_NEAR(r->entries()[i].t_depth, td[i], 1e-9) << i;
  }
}

TEST(TumFolderReader, FolderWithoutRgbTxtIsAClearError) {
  activemap::testing::TempDir d;
  make_folder(d, 2, false);
  std::string err;
  EXPECT_FALSE(TumFolderReader::open(d.path(), {}, &err));
  EXPECT_NE(err.find("rgb.txt"), std::string::npos) << err;
  EXPECT_FALSE(TumFolderReader::open(d.path() / "nope", {}, &err));
  EXPECT_NE(err.find("not a folder"), std::string::npos) << err;
}

TEST(TumFolderReader, MissingOrCorruptImagesAreReportedPerFrame) {
  activemap::testing::TempDir d;
  make_folder(d, 3);
  std::string err;
  auto r = TumFolderReader::open(d.path(), {}, &err);
  ASSERT_TRUE(r);
  std::filesystem::remove(r->entries()[0].rgb);
  d.write(r->entries()[1].depth.lexically_relative(d.path()).string(), "not a png");
  EXPECT_FALSE(r->read(0, &err));
  EXPECT_NE(err.find("colour image"), std::string::npos) << err;
  EXPECT_FALSE(r->read(1, &err));
  EXPECT_NE(err.find("depth"), std::string::npos) << err;
  EXPECT_TRUE(r->read(2, &err));
  EXPECT_FALSE(r->read(99, &err));
}

TEST(TumFolderReader, TimestampOutOfOrderIsSkippedWithAWarning) {
  activemap::testing::TempDir d;
  make_folder(d, 3);
  // associations.txt with frame 1 before frame 0.
  auto r = TumFolderReader::open(d.path(), {}, nullptr);
  ASSERT_TRUE(r);
  std::string a;
  for (int i : {0, 2, 1}) {
    const auto& e = r->entries()[static_cast<size_t>(i)];
    char line[256];
    std::snprintf(line, sizeof line, "%.6f rgb/%s %.6f depth/%s\n", e.t_rgb, e.rgb.filename().c_str(), e.t_depth,
                  e.depth.filename().c_str());
    a += line;
  }
  d.write("associations.txt", a + "garbage line\n");
  std::filesystem::remove(d.path() / "depth.txt");  // associations.txt is read only without the lists
  std::string err;
  auto r2 = TumFolderReader::open(d.path(), {}, &err);
  ASSERT_TRUE(r2) << err;
  EXPECT_EQ(r2->size(), 2u);
  bool warned = false;
  for (const auto& w : r2->warnings()) warned = warned || w.find("out of order") != std::string::npos;
  EXPECT_TRUE(warned);
}

TEST(TumFolderReader, ZeroDepthFrameReadsAsAllInvalid) {
  activemap::testing::TempDir d;
  make_folder(d, 1);
  auto r = TumFolderReader::open(d.path(), {}, nullptr);
  ASSERT_TRUE(r);
  cv::imwrite(r->entries()[0].depth.string(), cv::Mat(48, 64, CV_16U, cv::Scalar(0)));
  std::string err;
  auto f = r->read(0, &err);
  ASSERT_TRUE(f) << err;
  EXPECT_EQ(cv::countNonZero(f->depth), 0);
}

TEST(TumIntrinsics, PresetsListsAndYamlErrors) {
  std::string err;
  EXPECT_NEAR(intrinsics_from_option("fr1", &err)->K.fx, 517.3, 1e-9);
  EXPECT_NEAR(intrinsics_from_option("fr3", &err)->K.cy, 247.6, 1e-9);
  const auto c = intrinsics_from_option("500,501,320,240", &err);
  ASSERT_TRUE(c);
  EXPECT_EQ(c->K.fy, 501.0);
  EXPECT_FALSE(intrinsics_from_option("fr9", &err));
  EXPECT_FALSE(intrinsics_from_option("1,2,3", &err));
  EXPECT_FALSE(intrinsics_from_option("-1,2,3,4", &err));
  activemap::testing::TempDir d;
  EXPECT_FALSE(load_intrinsics_yaml(d.write("a.yaml", "fx: 1\nfy: 1\ncx: 1\n"), &err));
  EXPECT_NE(err.find("cy"), std::string::npos);
  EXPECT_FALSE(load_intrinsics_yaml(d.write("b.yaml", "fx: 1\nfy: 1\ncx: 1\ncy: 1\nfocal: 3\n"), &err));
  EXPECT_NE(err.find("b.yaml:5"), std::string::npos) << err;
  EXPECT_FALSE(load_intrinsics_yaml(d.write("c.yaml", "fx: [1\n"), &err));
  const auto y = load_intrinsics_yaml(d.write("d.yaml", "fx: 1\nfy: 2\ncx: 3\ncy: 4\ndistortion: [0.1, 0.2]\n"), &err);
  ASSERT_TRUE(y) << err;
  EXPECT_EQ(y->distortion[1], 0.2);
}

TEST(TumTrajectory, RoundTrip) {
  std::vector<slam::eval::StampedPose> p(2);
  p[1].t = 1.5;
  p[1].T = slam::pose_from_xyz_rpy({1, 2, 3}, {0.1, 0.2, 0.3});
  activemap::testing::TempDir d;
  const auto f = d.write("t.tum", tum_trajectory_text(p) + "bad line\n");
  int bad = 0;
  const auto q = read_tum_trajectory(f, &bad);
  ASSERT_EQ(q.size(), 2u);
  EXPECT_EQ(bad, 1);
  EXPECT_TRUE(q[1].T.isApprox(p[1].T, 1e-6));
}

TEST(TumFrameSource, GivesTheFramesInOrderABadOneAsBadAndThenTheEnd) {
  activemap::testing::TempDir d;
  make_folder(d, 4);
  // Frame 1's colour image is not a PNG.
  char t1[32];
  std::snprintf(t1, sizeof t1, "%.6f", 10.0 + 1 / 30.0);
  d.write("rgb/" + std::string(t1) + ".png", "not a png");
  auto source = TumFrameSource::open(d.path(), {});
  ASSERT_TRUE(source) << source.why();
  EXPECT_EQ(source->size(), std::optional<size_t>(4));
  EXPECT_EQ(source->intrinsics().fx, 50.0);
  EXPECT_EQ(source->name(), "tum:" + d.path().string());
  const hw::FrameRead f0 = source->next();
  ASSERT_TRUE(f0.ok()) << f0.why;
  EXPECT_EQ(f0.frame.index, 0u);
  const hw::FrameRead f1 = source->next();
  EXPECT_EQ(f1.kind, hw::FrameRead::Kind::kBad);
  EXPECT_EQ(f1.index, 1u);
  EXPECT_FALSE(f1.why.empty());
  EXPECT_TRUE(source->skip());  // frame 2, not decoded
  const hw::FrameRead f3 = source->next();
  ASSERT_TRUE(f3.ok()) << f3.why;
  EXPECT_EQ(f3.frame.index, 3u);
  EXPECT_FALSE(source->skip());
  const hw::FrameRead end = source->next();
  EXPECT_EQ(end.kind, hw::FrameRead::Kind::kEnd);
  EXPECT_NE(end.why.find("end of"), std::string::npos);
}

TEST(TumFrameSource, AFolderThatCannotBeUsedIsBadInput) {
  activemap::testing::TempDir d;
  auto source = TumFrameSource::open(d.path() / "nothing_here", {});
  ASSERT_FALSE(source);
  EXPECT_EQ(source.status().kind(), ErrorKind::kBadInput);
  EXPECT_FALSE(source.why().empty());
}
