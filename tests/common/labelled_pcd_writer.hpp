#pragma once
// Writes labelled PCD clouds (fields label x y z rgba) for the tests: ascii, binary, or
// binary_compressed (field-major, LZF with literal runs only: valid, if not small).
#include <Eigen/Core>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace activemap::testing {

inline std::string pcd_header(int width, int height, const std::string& data,
                              const std::string& fields = "label x y z rgba") {
  std::ostringstream h;
  h << "# .PCD v0.7 - Point Cloud Data file format\nVERSION 0.7\nFIELDS " << fields << "\nSIZE 4 4 4 4 4\n"
    << "TYPE U F F F U\nCOUNT 1 1 1 1 1\nWIDTH " << width << "\nHEIGHT " << height
    << "\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS " << width * height << "\nDATA " << data << "\n";
  return h.str();
}

inline std::string lzf_literals(const std::vector<uint8_t>& raw) {
  std::string out;
  for (size_t i = 0; i < raw.size(); i += 32) {
    const size_t n = std::min<size_t>(32, raw.size() - i);
    out.push_back(static_cast<char>(n - 1));
    out.append(reinterpret_cast<const char*>(raw.data() + i), n);
  }
  return out;
}

// The file's bytes.
inline std::string labelled_pcd_bytes(int width, int height, const std::vector<Eigen::Vector3f>& pts,
                                      const std::vector<uint32_t>& labels, const std::string& data) {
  std::string s = pcd_header(width, height, data);
  const size_t n = pts.size();
  const uint32_t rgba = 0xFF808080u;
  if (data == "ascii") {
    std::ostringstream b;
    b.precision(9);
    for (size_t i = 0; i < n; ++i) {
      b << labels[i];
      for (int k = 0; k < 3; ++k) {
        if (std::isfinite(pts[i][k]))
          b << ' ' << pts[i][k];
        else
          b << " nan";
      }
      b << ' ' << rgba << '\n';
    }
    return s + b.str();
  }
  std::vector<uint8_t> raw(n * 20);
  auto put = [&](size_t off, const void* v) { std::memcpy(raw.data() + off, v, 4); };
  for (size_t i = 0; i < n; ++i) {
    if (data == "binary") {
      put(i * 20, &labels[i]);
      for (int k = 0; k < 3; ++k) put(i * 20 + 4 + 4 * static_cast<size_t>(k), &pts[i][k]);
      put(i * 20 + 16, &rgba);
    } else {  // field-major
      put(i * 4, &labels[i]);
      for (int k = 0; k < 3; ++k) put(n * 4 * static_cast<size_t>(k + 1) + i * 4, &pts[i][k]);
      put(n * 16 + i * 4, &rgba);
    }
  }
  if (data == "binary") return s + std::string(raw.begin(), raw.end());
  const std::string c = lzf_literals(raw);
  const uint32_t cs = static_cast<uint32_t>(c.size()), us = static_cast<uint32_t>(raw.size());
  s.append(reinterpret_cast<const char*>(&cs), 4);
  s.append(reinterpret_cast<const char*>(&us), 4);
  return s + c;
}

inline void write_bytes(const std::filesystem::path& p, const std::string& bytes) {
  std::ofstream f(p, std::ios::binary);
  f.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

}  // namespace activemap::testing
