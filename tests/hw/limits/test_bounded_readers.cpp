// The hw readers of user files on hostile input: a FIFO, /dev/zero, a folder, a header
// that claims more than the file holds. Each gives one clear message naming the file.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <opencv2/imgcodecs.hpp>
#include <string>

#include "activemap/hw/arm/joint_types.hpp"
#include "activemap/hw/arm/stl_mesh.hpp"
#include "activemap/hw/arm/urdf_chain_builder.hpp"
#include "activemap/hw/replay/detection_file.hpp"
#include "activemap/hw/replay/image_file.hpp"
#include "activemap/hw/replay/labelled_pcd_reader.hpp"
#include "activemap/hw/replay/rosbag_frame_source.hpp"
#include "activemap/hw/replay/tum_folder_reader.hpp"
#include "common/temp_dir.hpp"

namespace activemap::hw {
namespace {

using testing::TempDir;

std::filesystem::path make_fifo(const TempDir& dir, const std::string& name) {
  const auto p = dir.path() / name;
  EXPECT_EQ(::mkfifo(p.c_str(), 0600), 0);
  return p;
}

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

TEST(BoundedReaders, DetectionFileFifoIsAWarningNotAHang) {
  TempDir dir;
  const auto fifo = make_fifo(dir, "1305031453.374112.txt");
  const auto r = replay::read_detection_file(fifo, 640, 480);
  EXPECT_FALSE(r.found);
  ASSERT_EQ(r.warnings.size(), 1u);
  EXPECT_TRUE(contains(r.warnings[0], fifo.string() + ": not a regular file")) << r.warnings[0];
  EXPECT_TRUE(contains(r.warnings[0], "FIFO")) << r.warnings[0];
}

TEST(BoundedReaders, DetectionFileKeepsAtMostTheLimit) {
  std::string text;
  for (int i = 0; i < 10050; ++i) text += "cup 0.9 10 10 20 20\n";
  for (int i = 0; i < 300; ++i) text += "bad line\n";
  const auto r = replay::parse_detection_text(text, "d.txt", 640, 480);
  EXPECT_EQ(r.detections.size(), 10000u);
  ASSERT_FALSE(r.warnings.empty());
  EXPECT_TRUE(contains(r.warnings[0], "d.txt:10001: more than 10000 detections")) << r.warnings[0];
  const auto bad = replay::parse_detection_text(std::string(300, '\n') + [] {
    std::string s;
    for (int i = 0; i < 300; ++i) s += "x\n";
    return s;
  }(), "e.txt");
  EXPECT_EQ(bad.warnings.size(), 101u);  // 100 kept, then one that counts the rest
  EXPECT_TRUE(contains(bad.warnings.back(), "e.txt: 200 more warnings not shown")) << bad.warnings.back();
}

TEST(BoundedReaders, TumListThatIsAFifoOrDeviceIsAnError) {
  TempDir dir;
  make_fifo(dir, "rgb.txt");
  dir.write("depth.txt", "1.0 depth/1.png\n");
  replay::TumReaderOptions o;
  o.intrinsics = replay::intrinsics_from_option("fr1", nullptr);
  std::string error;
  EXPECT_FALSE(replay::TumFolderReader::open(dir.path(), o, &error));
  EXPECT_TRUE(contains(error, (dir.path() / "rgb.txt").string() + ": not a regular file")) << error;
  EXPECT_TRUE(contains(error, "FIFO")) << error;
}

TEST(BoundedReaders, TumIntrinsicsMustBeFiniteAndSane) {
  TempDir dir;
  const auto f = dir.write("intrinsics.yaml", "fx: .inf\nfy: 500\ncx: 320\ncy: 240\n");
  std::string error;
  EXPECT_FALSE(replay::load_intrinsics_yaml(f, &error));
  EXPECT_TRUE(contains(error, "intrinsics.yaml:1: fx, fy, cx, cy, depth_factor and distortion must be finite"))
      << error;
  const auto g = dir.write("big.yaml", "fx: 500\nfy: 500\ncx: 320\ncy: 240\nwidth: 2000000000\n");
  EXPECT_FALSE(replay::load_intrinsics_yaml(g, &error));
  EXPECT_TRUE(contains(error, "width and height must be at most 16384 px")) << error;
}

TEST(BoundedReaders, ImageFilesAreCheckedBeforeDecoding) {
  TempDir dir;
  std::string why;
  EXPECT_TRUE(replay::read_image_file("/dev/zero", cv::IMREAD_COLOR, &why).empty());
  EXPECT_TRUE(contains(why, "/dev/zero: not a regular file")) << why;
  // A valid PNG whose header claims 100000 x 100000 px (30 GB decoded).
  cv::Mat small(4, 4, CV_8UC3, cv::Scalar(1, 2, 3));
  std::vector<uint8_t> png;
  ASSERT_TRUE(cv::imencode(".png", small, png));
  for (int k = 0; k < 2; ++k) {  // width and height at bytes 16 and 20, big-endian
    const uint32_t v = 100000;
    for (int b = 0; b < 4; ++b) png[static_cast<size_t>(16 + 4 * k + b)] = static_cast<uint8_t>(v >> (24 - 8 * b));
  }
  const auto f = dir.write("huge.png", std::string(png.begin(), png.end()));
  EXPECT_TRUE(replay::read_image_file(f, cv::IMREAD_COLOR, &why).empty());
  EXPECT_TRUE(contains(why, "huge.png: the image header claims 100000 x 100000 px")) << why;
  EXPECT_TRUE(replay::decode_image_bytes("not an image", "x.png", cv::IMREAD_COLOR, &why).empty());
  EXPECT_TRUE(contains(why, "x.png: not a PNG or JPEG image")) << why;
}

TEST(BoundedReaders, PcdHeaderThatClaimsTooMuchIsAnError) {
  std::string error;
  const std::string header =
      "VERSION 0.7\nFIELDS x y z label\nSIZE 4 4 4 4\nTYPE F F F U\nCOUNT 1 1 1 1\nWIDTH 4000000000000\n"
      "HEIGHT 4000000000000\nDATA binary\n";
  EXPECT_FALSE(replay::parse_labelled_pcd(header, "c.pcd", &error));
  EXPECT_TRUE(contains(error, "c.pcd: too many points")) << error;
  TempDir dir;
  EXPECT_FALSE(replay::read_labelled_pcd(make_fifo(dir, "f.pcd"), &error));
  EXPECT_TRUE(contains(error, "f.pcd: not a regular file")) << error;
}

TEST(BoundedReaders, UrdfMeshAndBagDevicesAreRefused) {
  try {
    arm::build_arm_description("/dev/zero", "", "tip");
    ADD_FAILURE() << "read /dev/zero as a URDF";
  } catch (const arm::ArmError& e) {
    EXPECT_TRUE(contains(e.what(), "/dev/zero: not a regular file")) << e.what();
  }
  try {
    arm::load_stl("/dev/zero", Eigen::Vector3d::Ones());
    ADD_FAILURE() << "read /dev/zero as an STL mesh";
  } catch (const arm::ArmError& e) {
    EXPECT_TRUE(contains(e.what(), "/dev/zero: not a regular file")) << e.what();
  }
  const auto bag = replay::RosbagFrameSource::open("/dev/zero", {});
  ASSERT_FALSE(bag);
  EXPECT_TRUE(contains(bag.why(), "/dev/zero: not a regular file")) << bag.why();
}

TEST(BoundedReaders, ABagRecordClaimingGigabytesIsRefusedBeforeRosbagReadsIt) {
  // The fuzzer's finding: a connection record whose header length claims 2.3 GB.
  const auto r = replay::RosbagFrameSource::open("tests/fuzz/corpus/bag/connection_header_2gb.bag", {});
  ASSERT_FALSE(r);
  EXPECT_TRUE(contains(r.why(), "connection_header_2gb.bag: not a valid ROS 1 bag: ")) << r.why();
  EXPECT_TRUE(contains(r.why(), "-byte header")) << r.why();
  const auto magic = replay::RosbagFrameSource::open("tests/fuzz/corpus/bag/bad_magic_header_overflow.bag", {});
  ASSERT_FALSE(magic);
  EXPECT_TRUE(contains(magic.why(), "the first line is '#ROSAG V2.0', expected '#ROSBAG V2.0'")) << magic.why();
  // The seed it came from opens.
  EXPECT_TRUE(replay::RosbagFrameSource::open("tests/fuzz/corpus/bag/sensor_msgs.bag", {}));
}

}  // namespace
}  // namespace activemap::hw
