#pragma once
// Labelled point clouds in PCL's PCD format (v0.7, docs/formats.md "Labelled PCD clouds"),
// e.g. the mOSD tabletop clouds in ../shared/data/pointclouds/mOSD: organised 640x480
// Kinect clouds with fields `label x y z rgba`, camera frame (OpenCV axes, metres),
// invalid pixels as NaN. DATA ascii, binary and binary_compressed (LZF, field-major) are
// read by this file's own parser (no PCL io, so no VTK). Required fields: x, y, z (float,
// 4 or 8 bytes) and label (unsigned or signed integer, 1, 2 or 4 bytes); rgb/rgba is kept
// when present. Bad input never throws: nullopt and *error with the file and the reason.
#include <Eigen/Core>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace activemap::hw::replay {

struct LabelledCloud {
  std::filesystem::path file;
  int width = 0, height = 0;             // height 1: unorganised
  std::vector<Eigen::Vector3f> points;   // width * height, row-major; NaN for invalid pixels
  std::vector<uint32_t> labels;          // per point
  std::vector<uint32_t> rgba;            // per point (packed 0xAARRGGBB), empty without an rgb(a) field
  std::string data_type;                 // "ascii" | "binary" | "binary_compressed"

  size_t size() const { return points.size(); }
  bool organised() const { return height > 1; }
  size_t finite_count() const;
  // The distinct labels with their point counts (finite points only), ascending.
  std::vector<std::pair<uint32_t, size_t>> label_counts() const;
};

// Reads a PCD file. Errors: missing or unreadable file, bad header, no x/y/z or label
// field, WIDTH * HEIGHT != POINTS, truncated or corrupt data, no finite point at all.
std::optional<LabelledCloud> read_labelled_pcd(const std::filesystem::path& file, std::string* error);
// The same on the bytes of a file; `name` stands for the file in errors.
std::optional<LabelledCloud> parse_labelled_pcd(const std::string& bytes, const std::string& name,
                                                std::string* error);

// LZF decompression (liblzf's format, as PCL writes it). false when the input is corrupt
// or does not expand to exactly out_size bytes.
bool lzf_decompress(const uint8_t* in, size_t in_size, uint8_t* out, size_t out_size);

}  // namespace activemap::hw::replay
