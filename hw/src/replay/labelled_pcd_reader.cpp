#include "activemap/hw/replay/labelled_pcd_reader.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>

#include "activemap/slam/io/input_limits.hpp"
#include "activemap/slam/io/regular_file.hpp"

namespace activemap::hw::replay {

namespace {

struct Field {
  std::string name;
  int size = 4;
  char type = 'F';  // F (float), U (unsigned), I (signed)
  int count = 1;
  size_t offset = 0;  // in a point record (binary)
};

bool fail(std::string* error, const std::string& name, const std::string& why) {
  if (error) *error = name + ": " + why;
  return false;
}

std::vector<std::string> split_words(const std::string& line) {
  std::istringstream in(line);
  std::vector<std::string> w;
  for (std::string s; in >> s;) w.push_back(s);
  return w;
}

bool parse_int(const std::string& s, long long* v) {
  if (s.empty()) return false;
  char* end = nullptr;
  errno = 0;
  const long long x = std::strtoll(s.c_str(), &end, 10);
  if (errno != 0 || end != s.c_str() + s.size()) return false;
  *v = x;
  return true;
}

// A field value from raw little-endian bytes as double (x, y, z).
double read_real(const uint8_t* p, const Field& f) {
  if (f.type == 'F') {
    if (f.size == 4) {
      float v;
      std::memcpy(&v, p, 4);
      return v;
    }
    double v;
    std::memcpy(&v, p, 8);
    return v;
  }
  // Integer coordinates (unusual, but legal).
  uint64_t u = 0;
  std::memcpy(&u, p, static_cast<size_t>(f.size));
  if (f.type == 'I') {
    const int shift = 64 - 8 * f.size;
    return static_cast<double>(static_cast<int64_t>(u << shift) >> shift);
  }
  return static_cast<double>(u);
}

// A field value from raw bytes as uint32 (label, rgba): integers by value, a 4-byte float
// by its bits (PCL packs rgb into a float).
uint32_t read_bits(const uint8_t* p, const Field& f) {
  if (f.type == 'F' && f.size == 4) {
    uint32_t u;
    std::memcpy(&u, p, 4);
    return u;
  }
  if (f.type == 'F') return static_cast<uint32_t>(read_real(p, f));
  uint64_t u = 0;
  std::memcpy(&u, p, static_cast<size_t>(std::min(f.size, 8)));
  if (f.type == 'I') {
    const int shift = 64 - 8 * f.size;
    return static_cast<uint32_t>(static_cast<int64_t>(u << shift) >> shift);
  }
  return static_cast<uint32_t>(u);
}

}  // namespace

size_t LabelledCloud::finite_count() const {
  return static_cast<size_t>(std::count_if(points.begin(), points.end(), [](const auto& p) { return p.allFinite(); }));
}

std::vector<std::pair<uint32_t, size_t>> LabelledCloud::label_counts() const {
  std::map<uint32_t, size_t> m;
  for (size_t i = 0; i < points.size(); ++i)
    if (points[i].allFinite()) ++m[labels[i]];
  return {m.begin(), m.end()};
}

bool lzf_decompress(const uint8_t* in, size_t in_size, uint8_t* out, size_t out_size) {
  size_t ip = 0, op = 0;
  while (ip < in_size) {
    const unsigned ctrl = in[ip++];
    if (ctrl < 32) {  // literal run of ctrl + 1 bytes
      const size_t len = ctrl + 1;
      if (ip + len > in_size || op + len > out_size) return false;
      std::memcpy(out + op, in + ip, len);
      ip += len;
      op += len;
    } else {  // back reference
      size_t len = ctrl >> 5;
      size_t back = (static_cast<size_t>(ctrl & 0x1f) << 8) + 1;
      if (len == 7) {
        if (ip >= in_size) return false;
        len += in[ip++];
      }
      if (ip >= in_size) return false;
      back += in[ip++];
      len += 2;
      if (back > op || op + len > out_size) return false;
      for (size_t k = 0; k < len; ++k, ++op) out[op] = out[op - back];  // may overlap
    }
  }
  return op == out_size;
}

std::optional<LabelledCloud> read_labelled_pcd(const std::filesystem::path& file, std::string* error) {
  const std::string name = file.string();
  std::string bytes;
  try {
    bytes = slam::io::read_regular_file(file, slam::io::kMaxPointCloudFileBytes, "a PCD cloud");
  } catch (const slam::io::FileInputError& e) {
    if (error) *error = e.what();
    return std::nullopt;
  }
  auto cloud = parse_labelled_pcd(bytes, name, error);
  if (cloud) cloud->file = file;
  return cloud;
}

std::optional<LabelledCloud> parse_labelled_pcd(const std::string& bytes, const std::string& name,
                                                std::string* error) {
  // ---- header: "KEY values" lines up to and including DATA.
  std::vector<Field> fields;
  std::vector<std::string> sizes, types, counts;
  long long width = -1, height = 1, points = -1;
  std::string data;
  size_t pos = 0;
  int line_no = 0;
  bool have_fields = false;
  while (pos < bytes.size() && data.empty()) {
    size_t eol = bytes.find('\n', pos);
    if (eol == std::string::npos) eol = bytes.size();
    std::string line = bytes.substr(pos, eol - pos);
    pos = eol + 1;
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    const auto w = split_words(line);
    if (w.empty() || w[0][0] == '#') continue;
    const std::string where = "header line " + std::to_string(line_no);
    const std::string& key = w[0];
    const std::vector<std::string> vals(w.begin() + 1, w.end());
    if (key == "VERSION" || key == "VIEWPOINT") continue;
    if (key == "FIELDS" || key == "COLUMNS") {
      for (const auto& v : vals) fields.push_back({v});
      have_fields = true;
    } else if (key == "SIZE") {
      sizes = vals;
    } else if (key == "TYPE") {
      types = vals;
    } else if (key == "COUNT") {
      counts = vals;
    } else if (key == "WIDTH" || key == "HEIGHT" || key == "POINTS") {
      long long v = 0;
      if (vals.size() != 1 || !parse_int(vals[0], &v) || v < 0) {
        fail(error, name, where + ": bad " + key);
        return std::nullopt;
      }
      (key == "WIDTH" ? width : key == "HEIGHT" ? height : points) = v;
    } else if (key == "DATA") {
      if (vals.size() != 1 || (vals[0] != "ascii" && vals[0] != "binary" && vals[0] != "binary_compressed")) {
        fail(error, name, where + ": DATA must be ascii, binary or binary_compressed");
        return std::nullopt;
      }
      data = vals[0];
    } else {
      fail(error, name, where + ": unknown header key '" + key + "' (not a PCD file?)");
      return std::nullopt;
    }
  }
  if (data.empty()) {
    fail(error, name, "no DATA line in the header (not a PCD file, or truncated header)");
    return std::nullopt;
  }
  if (!have_fields || fields.empty()) {
    fail(error, name, "header has no FIELDS");
    return std::nullopt;
  }
  if (sizes.size() != fields.size() || types.size() != fields.size() ||
      (!counts.empty() && counts.size() != fields.size())) {
    fail(error, name, "FIELDS, SIZE, TYPE and COUNT differ in length");
    return std::nullopt;
  }
  size_t record = 0;
  for (size_t i = 0; i < fields.size(); ++i) {
    Field& f = fields[i];
    long long s = 0, c = 1;
    if (!parse_int(sizes[i], &s) || (s != 1 && s != 2 && s != 4 && s != 8)) {
      fail(error, name, "field " + f.name + ": SIZE must be 1, 2, 4 or 8");
      return std::nullopt;
    }
    if (types[i].size() != 1 || std::string("FUI").find(types[i][0]) == std::string::npos ||
        (types[i][0] == 'F' && s != 4 && s != 8)) {
      fail(error, name, "field " + f.name + ": bad TYPE '" + types[i] + "'");
      return std::nullopt;
    }
    if (!counts.empty() && (!parse_int(counts[i], &c) || c < 1 || c > 4096)) {
      fail(error, name, "field " + f.name + ": bad COUNT");
      return std::nullopt;
    }
    f.size = static_cast<int>(s);
    f.type = types[i][0];
    f.count = static_cast<int>(c);
    f.offset = record;
    record += static_cast<size_t>(s * c);
  }
  auto find = [&](std::initializer_list<const char*> names) -> int {
    for (const char* n : names)
      for (size_t i = 0; i < fields.size(); ++i)
        if (fields[i].name == n) return static_cast<int>(i);
    return -1;
  };
  const int fx = find({"x"}), fy = find({"y"}), fz = find({"z"}), fl = find({"label"}), fc = find({"rgba", "rgb"});
  if (fx < 0 || fy < 0 || fz < 0) {
    fail(error, name, "no x, y, z fields");
    return std::nullopt;
  }
  if (fl < 0) {
    fail(error, name, "no label field (fields: label x y z [rgba] expected)");
    return std::nullopt;
  }
  for (int i : {fx, fy, fz})
    if (fields[static_cast<size_t>(i)].type != 'F') {
      fail(error, name, "field " + fields[static_cast<size_t>(i)].name + " must be a float");
      return std::nullopt;
    }
  if (fields[static_cast<size_t>(fl)].type == 'F') {
    fail(error, name, "the label field must be an integer (TYPE U or I)");
    return std::nullopt;
  }
  if (width < 0) {
    fail(error, name, "header has no WIDTH");
    return std::nullopt;
  }
  constexpr long long kMaxPoints = 50'000'000;
  if (width > kMaxPoints || height > kMaxPoints || points > kMaxPoints) {
    fail(error, name, "too many points (WIDTH " + std::to_string(width) + ", HEIGHT " + std::to_string(height) +
                          ", POINTS " + std::to_string(points) + "; the limit is " + std::to_string(kMaxPoints) + ")");
    return std::nullopt;
  }
  if (points < 0) points = width * height;
  if (width * height != points) {
    fail(error, name, "WIDTH * HEIGHT (" + std::to_string(width) + " x " + std::to_string(height) +
                          ") != POINTS (" + std::to_string(points) + ")");
    return std::nullopt;
  }
  if (points == 0) {
    fail(error, name, "no points");
    return std::nullopt;
  }
  if (points > kMaxPoints) {
    fail(error, name, "too many points (" + std::to_string(points) + ")");
    return std::nullopt;
  }
  const size_t n = static_cast<size_t>(points);
  // Sizes before any allocation: a corrupt header must not allocate gigabytes.
  {
    const size_t avail = pos < bytes.size() ? bytes.size() - pos : 0;
    size_t values = 0;
    for (const auto& f : fields) values += static_cast<size_t>(f.count);
    std::string why;
    if (data == "ascii" && avail + 1 < n * 2 * values) {
      why = "truncated: " + std::to_string(avail) + " data bytes cannot hold " + std::to_string(n) + " points";
    } else if (data == "binary" && avail < n * record) {
      why = "truncated: " + std::to_string(avail) + " data bytes, " + std::to_string(n * record) +
            " expected for " + std::to_string(n) + " points";
    } else if (data == "binary_compressed") {
      uint32_t csize = 0, usize = 0;
      if (avail >= 8) {
        std::memcpy(&csize, bytes.data() + pos, 4);
        std::memcpy(&usize, bytes.data() + pos + 4, 4);
      }
      if (avail < 8)
        why = "truncated: no compressed data sizes";
      else if (usize != n * record)
        why = "compressed data expands to " + std::to_string(usize) + " bytes, " + std::to_string(n * record) +
              " expected";
      else if (csize > avail - 8)
        why = "truncated: " + std::to_string(avail - 8) + " compressed bytes, " + std::to_string(csize) + " expected";
      else if (static_cast<uint64_t>(usize) > 88ull * csize + 64)  // LZF expands at most 88-fold
        why = "corrupt compressed data (sizes)";
    }
    if (!why.empty()) {
      fail(error, name, why);
      return std::nullopt;
    }
  }

  LabelledCloud cloud;
  cloud.width = static_cast<int>(width);
  cloud.height = static_cast<int>(height);
  cloud.data_type = data;
  cloud.points.resize(n);
  cloud.labels.resize(n);
  if (fc >= 0) cloud.rgba.resize(n);
  const float nan = std::numeric_limits<float>::quiet_NaN();

  auto store_xyz = [&](size_t i, double x, double y, double z) {
    Eigen::Vector3f p(static_cast<float>(x), static_cast<float>(y), static_cast<float>(z));
    cloud.points[i] = p.allFinite() ? p : Eigen::Vector3f(nan, nan, nan);
  };

  if (data == "ascii") {
    size_t i = 0;
    int line = line_no;
    while (i < n && pos < bytes.size()) {
      size_t eol = bytes.find('\n', pos);
      const bool last = eol == std::string::npos;
      if (last) eol = bytes.size();
      const auto w = split_words(bytes.substr(pos, eol - pos));
      pos = eol + 1;
      ++line;
      if (w.empty()) continue;
      size_t expected = 0;
      for (const auto& f : fields) expected += static_cast<size_t>(f.count);
      if (w.size() != expected) {
        fail(error, name, std::string(last && w.size() < expected ? "truncated: " : "") + "line " + std::to_string(line) + ": " + std::to_string(w.size()) + " values, " +
                              std::to_string(expected) + " expected");
        return std::nullopt;
      }
      std::vector<size_t> first(fields.size());
      for (size_t k = 0, t = 0; k < fields.size(); ++k) {
        first[k] = t;
        t += static_cast<size_t>(fields[k].count);
      }
      auto real = [&](int k, double* v) {
        const std::string& s = w[first[static_cast<size_t>(k)]];
        char* end = nullptr;
        *v = std::strtod(s.c_str(), &end);
        return end == s.c_str() + s.size();
      };
      double x, y, z, l;
      if (!real(fx, &x) || !real(fy, &y) || !real(fz, &z) || !real(fl, &l)) {
        fail(error, name, "line " + std::to_string(line) + ": not a number");
        return std::nullopt;
      }
      if (!(l >= 0.0 && l <= 4294967295.0) || l != std::floor(l)) {
        fail(error, name, "line " + std::to_string(line) + ": bad label");
        return std::nullopt;
      }
      store_xyz(i, x, y, z);
      cloud.labels[i] = static_cast<uint32_t>(l);
      if (fc >= 0) {
        const std::string& s = w[first[static_cast<size_t>(fc)]];
        const Field& f = fields[static_cast<size_t>(fc)];
        if (f.type == 'F' && s.find_first_of(".eEnN") != std::string::npos) {
          const float v = std::strtof(s.c_str(), nullptr);
          std::memcpy(&cloud.rgba[i], &v, 4);
        } else {
          cloud.rgba[i] = static_cast<uint32_t>(std::strtoull(s.c_str(), nullptr, 10));
        }
      }
      ++i;
    }
    if (i < n) {
      fail(error, name, "truncated: " + std::to_string(i) + " of " + std::to_string(n) + " points");
      return std::nullopt;
    }
  } else {
    const uint8_t* body = reinterpret_cast<const uint8_t*>(bytes.data()) + std::min(pos, bytes.size());
    const size_t need = n * record;
    std::vector<uint8_t> unpacked;
    std::vector<size_t> block(fields.size());  // field-major offsets (binary_compressed)
    const uint8_t* base = body;
    bool field_major = false;
    if (data == "binary_compressed") {  // sizes checked above
      uint32_t csize = 0;
      std::memcpy(&csize, body, 4);
      unpacked.resize(need);
      if (!lzf_decompress(body + 8, csize, unpacked.data(), need)) {
        fail(error, name, "corrupt compressed data (LZF)");
        return std::nullopt;
      }
      base = unpacked.data();
      field_major = true;
      for (size_t k = 0, off = 0; k < fields.size(); ++k) {
        block[k] = off;
        off += n * static_cast<size_t>(fields[k].size * fields[k].count);
      }
    }
    auto at = [&](size_t i, int k) -> const uint8_t* {
      const Field& f = fields[static_cast<size_t>(k)];
      if (field_major) return base + block[static_cast<size_t>(k)] + i * static_cast<size_t>(f.size * f.count);
      return base + i * record + f.offset;
    };
    const Field &Fx = fields[static_cast<size_t>(fx)], &Fy = fields[static_cast<size_t>(fy)],
                &Fz = fields[static_cast<size_t>(fz)], &Fl = fields[static_cast<size_t>(fl)];
    for (size_t i = 0; i < n; ++i) {
      store_xyz(i, read_real(at(i, fx), Fx), read_real(at(i, fy), Fy), read_real(at(i, fz), Fz));
      cloud.labels[i] = read_bits(at(i, fl), Fl);
      if (fc >= 0) cloud.rgba[i] = read_bits(at(i, fc), fields[static_cast<size_t>(fc)]);
    }
  }
  if (cloud.finite_count() == 0) {
    fail(error, name, "no finite point (every x, y, z is NaN or inf)");
    return std::nullopt;
  }
  return cloud;
}

}  // namespace activemap::hw::replay
