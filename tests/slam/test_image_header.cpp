// slam::io::image_header_size: the size a PNG or JPEG header claims, read without decoding
// (a 100-byte PNG may claim 100000 x 100000 px: 30 GB for the decoder).
#include <gtest/gtest.h>

#include <string>

#include "activemap/slam/io/image_header.hpp"

namespace activemap::slam::io {
namespace {

std::string png_header(uint32_t w, uint32_t h) {
  std::string b("\x89PNG\r\n\x1a\n", 8);
  b += std::string("\0\0\0\x0d", 4) + "IHDR";
  for (uint32_t v : {w, h})
    for (int s = 24; s >= 0; s -= 8) b += static_cast<char>((v >> s) & 0xff);
  b += std::string("\x08\x02\0\0\0", 5);
  return b;
}

std::string jpeg_header(uint16_t w, uint16_t h) {
  std::string b("\xff\xd8", 2);
  b += std::string("\xff\xe0\x00\x04\x00\x00", 6);  // an APP0 segment to skip
  b += std::string("\xff\xc0\x00\x11\x08", 5);
  b += static_cast<char>(h >> 8);
  b += static_cast<char>(h & 0xff);
  b += static_cast<char>(w >> 8);
  b += static_cast<char>(w & 0xff);
  b += std::string("\x03\x01\x22\x00", 4);
  return b;
}

TEST(ImageHeader, ReadsPngAndJpegSizes) {
  const auto png = image_header_size(png_header(640, 480));
  ASSERT_TRUE(png);
  EXPECT_EQ(png->width, 640);
  EXPECT_EQ(png->height, 480);
  const auto jpeg = image_header_size(jpeg_header(320, 200));
  ASSERT_TRUE(jpeg);
  EXPECT_EQ(jpeg->width, 320);
  EXPECT_EQ(jpeg->height, 200);
  EXPECT_FALSE(image_header_size("P6\n3 2\n255\n"));  // another format: not this function's
  EXPECT_FALSE(image_header_size(std::string("\xff\xd8\xff", 3)));  // too short to tell
}

TEST(ImageHeader, AHugeClaimIsAProblemNamingTheFile) {
  const auto p = image_size_problem(png_header(100000, 100000), "frame.png", 16384);
  ASSERT_TRUE(p);
  EXPECT_NE(p->find("frame.png: the image header claims 100000 x 100000 px, more than the limit of 16384"),
            std::string::npos)
      << *p;
  EXPECT_TRUE(image_size_problem(jpeg_header(65000, 10), "a.jpg", 16384));
  EXPECT_FALSE(image_size_problem(png_header(640, 480), "ok.png", 16384));
}

}  // namespace
}  // namespace activemap::slam::io
