// Labelled PCD clouds: the real mOSD files (skipped without ../shared/data), every DATA
// type on small written clouds, LZF back references, and bad input.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "activemap/hw/replay/labelled_pcd_reader.hpp"
#include "common/labelled_pcd_writer.hpp"
#include "common/temp_dir.hpp"

namespace {
using activemap::hw::replay::lzf_decompress;
using activemap::hw::replay::parse_labelled_pcd;
using activemap::hw::replay::read_labelled_pcd;
using activemap::testing::labelled_pcd_bytes;
using activemap::testing::TempDir;

const std::filesystem::path kMosd = std::filesystem::path(ACTIVEMAP_SHARED_DATA_DIR) / "pointclouds/mOSD";

size_t count_of(const activemap::hw::replay::LabelledCloud& c, uint32_t label) {
  for (const auto& [l, n] : c.label_counts())
    if (l == label) return n;
  return 0;
}

TEST(LabelledPcd, ReadsARealMosdCloud) {
  if (!std::filesystem::exists(kMosd / "test0.pcd")) GTEST_SKIP() << "no " << kMosd;
  std::string error;
  const auto c = read_labelled_pcd(kMosd / "test0.pcd", &error);
  ASSERT_TRUE(c) << error;
  EXPECT_EQ(c->data_type, "binary_compressed");
  EXPECT_EQ(c->width, 640);
  EXPECT_EQ(c->height, 480);
  EXPECT_TRUE(c->organised());
  ASSERT_EQ(c->size(), 307200u);
  EXPECT_EQ(c->rgba.size(), 307200u);
  // Counts of the file (label 0 = the 118002 NaN pixels, 1 = table, 20 and 30 = objects).
  EXPECT_EQ(c->finite_count(), 307200u - 118002u);
  EXPECT_EQ(count_of(*c, 0), 0u);  // label 0 has no finite point
  EXPECT_EQ(count_of(*c, 1), 162732u);
  EXPECT_EQ(count_of(*c, 20), 16630u);
  EXPECT_EQ(count_of(*c, 30), 9836u);
  // Kinect camera frame: points in front of the camera, within a few metres.
  for (size_t i = 0; i < c->size(); i += 97)
    if (c->points[i].allFinite()) {
      EXPECT_GT(c->points[i].z(), 0.2f);
      EXPECT_LT(c->points[i].z(), 5.0f);
    }
}

TEST(LabelledPcd, ReadsEveryMosdCloudWithObjectLabels) {
  if (!std::filesystem::exists(kMosd)) GTEST_SKIP() << "no " << kMosd;
  int files = 0;
  for (const auto& e : std::filesystem::directory_iterator(kMosd)) {
    if (e.path().extension() != ".pcd") continue;
    ++files;
    std::string error;
    const auto c = read_labelled_pcd(e.path(), &error);
    ASSERT_TRUE(c) << error;
    int objects = 0;
    for (const auto& [l, n] : c->label_counts()) objects += l >= 20 ? 1 : 0;
    EXPECT_GE(objects, 2) << e.path();
  }
  EXPECT_GE(files, 1);
}

class AllDataTypes : public ::testing::TestWithParam<const char*> {};

TEST_P(AllDataTypes, RoundTripsAnOrganisedCloud) {
  const int w = 7, h = 5;
  std::vector<Eigen::Vector3f> pts;
  std::vector<uint32_t> labels;
  const float nan = std::numeric_limits<float>::quiet_NaN();
  for (int i = 0; i < w * h; ++i) {
    pts.emplace_back(0.01f * i, -0.02f * i, 1.0f + 0.001f * i);
    labels.push_back(i % 3 == 0 ? 1u : 20u + static_cast<uint32_t>(i % 2));
  }
  pts[4] = Eigen::Vector3f(nan, nan, nan);
  pts[9] = Eigen::Vector3f(0.1f, nan, 1.0f);  // one NaN coordinate: the point is invalid
  std::string error;
  const auto c = parse_labelled_pcd(labelled_pcd_bytes(w, h, pts, labels, GetParam()), "mem.pcd", &error);
  ASSERT_TRUE(c) << error;
  EXPECT_EQ(c->data_type, GetParam());
  EXPECT_EQ(c->width, w);
  EXPECT_EQ(c->height, h);
  EXPECT_EQ(c->finite_count(), static_cast<size_t>(w * h - 2));
  EXPECT_FALSE(c->points[9].allFinite());
  EXPECT_TRUE(std::isnan(c->points[9].x()));
  for (int i = 0; i < w * h; ++i) {
    EXPECT_EQ(c->labels[static_cast<size_t>(i)], labels[static_cast<size_t>(i)]);
    EXPECT_EQ(c->rgba[static_cast<size_t>(i)], 0xFF808080u);
    if (i != 4 && i != 9) {
      EXPECT_NEAR((c->points[static_cast<size_t>(i)] - pts[static_cast<size_t>(i)]).norm(), 0.0f, 1e-6f);
    }
  }
}
INSTANTIATE_TEST_SUITE_P(Pcd, AllDataTypes, ::testing::Values("ascii", "binary", "binary_compressed"));

TEST(LabelledPcd, LzfBackReferences) {
  // "abc" as a literal, then a back reference of 6 bytes at distance 3.
  const uint8_t in[] = {2, 'a', 'b', 'c', (6 - 2) << 5, 3 - 1};
  uint8_t out[9];
  ASSERT_TRUE(lzf_decompress(in, sizeof in, out, sizeof out));
  EXPECT_EQ(std::string(reinterpret_cast<char*>(out), 9), "abcabcabc");
  // A long back reference (len field 7 + extra byte): 'x' then 20 more copies.
  const uint8_t in2[] = {0, 'x', 7 << 5, 20 - 2 - 7, 0};
  uint8_t out2[21];
  ASSERT_TRUE(lzf_decompress(in2, sizeof in2, out2, sizeof out2));
  EXPECT_EQ(std::string(reinterpret_cast<char*>(out2), 21), std::string(21, 'x'));
  // Corrupt: a reference before the start, a literal past the input, the wrong size.
  const uint8_t bad1[] = {1 << 5, 5};
  EXPECT_FALSE(lzf_decompress(bad1, sizeof bad1, out, sizeof out));
  const uint8_t bad2[] = {10, 'a'};
  EXPECT_FALSE(lzf_decompress(bad2, sizeof bad2, out, sizeof out));
  EXPECT_FALSE(lzf_decompress(in, sizeof in, out, 8));
}

TEST(LabelledPcd, BadInputIsAClearError) {
  TempDir dir;
  std::string error;
  EXPECT_FALSE(read_labelled_pcd(dir.path() / "missing.pcd", &error));
  EXPECT_NE(error.find("no such file"), std::string::npos) << error;
  EXPECT_FALSE(read_labelled_pcd(dir.path(), &error));  // a folder
  EXPECT_NE(error.find("not a regular file"), std::string::npos) << error;

  std::vector<Eigen::Vector3f> pts(12, Eigen::Vector3f(0.1f, 0.2f, 1.0f));
  std::vector<uint32_t> labels(12, 20);
  for (const char* type : {"binary", "binary_compressed", "ascii"}) {
    const std::string good = labelled_pcd_bytes(4, 3, pts, labels, type);
    ASSERT_TRUE(parse_labelled_pcd(good, "good", &error)) << error;
    const std::string cut = good.substr(0, good.size() - 25);
    EXPECT_FALSE(parse_labelled_pcd(cut, "cut.pcd", &error)) << type;
    EXPECT_NE(error.find("cut.pcd: "), std::string::npos) << error;
    EXPECT_NE(error.find("truncated"), std::string::npos) << type << ": " << error;
  }
  // Header only, nothing after DATA.
  const std::string header = activemap::testing::pcd_header(4, 3, "binary");
  EXPECT_FALSE(parse_labelled_pcd(header, "h", &error));
  EXPECT_NE(error.find("truncated"), std::string::npos) << error;
  // No label field.
  const std::string nolabel =
      "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 1\nHEIGHT 1\nPOINTS 1\nDATA ascii\n1 2 3\n";
  EXPECT_FALSE(parse_labelled_pcd(nolabel, "nolabel.pcd", &error));
  EXPECT_NE(error.find("no label field"), std::string::npos) << error;
  // Every point NaN.
  std::vector<Eigen::Vector3f> nans(12, Eigen::Vector3f::Constant(std::numeric_limits<float>::quiet_NaN()));
  EXPECT_FALSE(parse_labelled_pcd(labelled_pcd_bytes(4, 3, nans, labels, "binary"), "nan.pcd", &error));
  EXPECT_NE(error.find("no finite point"), std::string::npos) << error;
  // WIDTH * HEIGHT != POINTS.
  std::string mismatch = labelled_pcd_bytes(4, 3, pts, labels, "binary");
  mismatch.replace(mismatch.find("POINTS 12"), 9, "POINTS 13");
  EXPECT_FALSE(parse_labelled_pcd(mismatch, "m", &error));
  EXPECT_NE(error.find("POINTS"), std::string::npos) << error;
  // A header claiming 12 million points over a few bytes: refused before allocating.
  for (const char* type : {"binary", "binary_compressed", "ascii"}) {
    std::string huge = labelled_pcd_bytes(4, 3, pts, labels, type);
    huge.replace(huge.find("WIDTH 4"), 7, "WIDTH 4000000");
    huge.replace(huge.find("POINTS 12"), 9, "POINTS 12000000");
    EXPECT_FALSE(parse_labelled_pcd(huge, "huge", &error)) << type;
  }
  // Random damage never crashes (the sanitizer builds check the memory side).
  const std::string good = labelled_pcd_bytes(4, 3, pts, labels, "binary_compressed");
  for (unsigned k = 0; k < 200; ++k) {
    std::string b = good;
    if (k % 2) b.resize((k * 7919u) % b.size());
    else b[(k * 104729u) % b.size()] = static_cast<char>(k * 31u);
    (void)parse_labelled_pcd(b, "damaged", &error);
  }
  // Not a PCD file at all; an unknown DATA type; corrupt LZF.
  EXPECT_FALSE(parse_labelled_pcd("hello world\n\x01\x02", "junk", &error));
  EXPECT_FALSE(parse_labelled_pcd("", "empty", &error));
  std::string lz = labelled_pcd_bytes(4, 3, pts, labels, "binary");
  lz.replace(lz.find("DATA binary"), 11, "DATA lzma  ");
  EXPECT_FALSE(parse_labelled_pcd(lz, "x", &error));
  std::string corrupt = labelled_pcd_bytes(4, 3, pts, labels, "binary_compressed");
  corrupt[corrupt.find("DATA binary_compressed\n") + 23 + 8] = static_cast<char>(0xE0);  // a back reference at 0
  EXPECT_FALSE(parse_labelled_pcd(corrupt, "x", &error));
  EXPECT_NE(error.find("corrupt"), std::string::npos) << error;
  // ASCII: a line with the wrong number of values, and a non-number.
  std::string ascii = labelled_pcd_bytes(4, 3, pts, labels, "ascii");
  EXPECT_TRUE(parse_labelled_pcd(ascii, "a", &error)) << error;
  std::string bad_ascii = ascii;
  bad_ascii.replace(bad_ascii.rfind("20 "), 3, "20 x ");
  EXPECT_FALSE(parse_labelled_pcd(bad_ascii, "a", &error));
}
}  // namespace
