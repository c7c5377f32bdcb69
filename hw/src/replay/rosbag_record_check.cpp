#include "rosbag_record_check.hpp"

#include <algorithm>
#include <cstring>
#include <fstream>
#include <map>
#include <set>
#include <string_view>
#include <vector>

namespace activemap::hw::replay {

namespace {

constexpr uint64_t kMaxChunkBytes = 1024ull * 1024ull * 1024ull;  // uncompressed
constexpr uint32_t kMaxHeaderBytes = 16u * 1024u * 1024u;
constexpr uint8_t kOpBagHeader = 0x03, kOpChunk = 0x05, kOpChunkInfo = 0x06;

uint32_t u32(std::string_view b, size_t at) {
  uint32_t v = 0;
  std::memcpy(&v, b.data() + at, 4);
  return v;
}

// "name=value" fields of a record header; false when the fields do not fit.
bool header_fields(std::string_view h, std::map<std::string, std::string_view>* out) {
  size_t at = 0;
  while (at < h.size()) {
    if (h.size() - at < 4) return false;
    const uint32_t len = u32(h, at);
    at += 4;
    if (len > h.size() - at) return false;
    const std::string_view field = h.substr(at, len);
    at += len;
    const size_t eq = field.find('=');
    if (eq == std::string_view::npos) return false;
    (*out)[std::string(field.substr(0, eq))] = field.substr(eq + 1);
  }
  return true;
}

std::optional<uint64_t> field_u64(const std::map<std::string, std::string_view>& f, const char* name) {
  const auto it = f.find(name);
  if (it == f.end() || it->second.size() != 8) return std::nullopt;
  uint64_t v = 0;
  std::memcpy(&v, it->second.data(), 8);
  return v;
}

// The records inside an uncompressed chunk: each header and data within the chunk, each
// header's fields within the header (rosbag parses them from the chunk without checking).
std::optional<std::string> chunk_records_problem(std::string_view c, uint64_t chunk_at) {
  size_t at = 0;
  while (at < c.size()) {
    const std::string where = "chunk at byte " + std::to_string(chunk_at) + ", record at offset " + std::to_string(at);
    if (c.size() - at < 4) return where + ": truncated header length";
    const uint32_t header_len = u32(c, at);
    if (header_len > c.size() - at - 4) return where + " claims a " + std::to_string(header_len) + "-byte header";
    std::map<std::string, std::string_view> fields;
    if (!header_fields(c.substr(at + 4, header_len), &fields)) return where + ": a header field does not fit";
    const size_t data_at = at + 4 + header_len;
    if (c.size() - data_at < 4) return where + ": truncated data length";
    const uint32_t data_len = u32(c, data_at);
    if (data_len > c.size() - data_at - 4) return where + " claims " + std::to_string(data_len) + " bytes of data";
    at = data_at + 4 + data_len;
  }
  return std::nullopt;
}

}  // namespace

std::optional<std::string> rosbag_record_problem(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) return file.string() + ": cannot open";
  std::error_code ec;
  const uint64_t file_size = std::filesystem::file_size(file, ec);
  if (ec) return file.string() + ": cannot read its size";
  // Reads n bytes at `at` (n within the file: checked by the callers).
  auto read_at = [&](uint64_t at, size_t n) {
    std::string out(n, '\0');
    in.seekg(static_cast<std::streamoff>(at));
    in.read(out.data(), static_cast<std::streamsize>(n));
    if (!in) out.clear();
    return out;
  };
  static constexpr std::string_view kMagic = "#ROSBAG V2.0\n";
  // rosbag reads any first line "#ROS<anything> V<major>.<minor>" as a bag (the fuzzer's
  // "#ROSAG V2.0" went on to a heap overflow in ros::Header::parse): only 2.0 is read.
  const std::string head = read_at(0, static_cast<size_t>(std::min<uint64_t>(file_size, 64)));
  if (head.rfind("#ROS", 0) != 0) return std::nullopt;  // no bag at all: rosbag says so
  if (head.rfind(kMagic, 0) != 0) {
    std::string line = head.substr(0, head.find('\n'));
    for (char& c : line)
      if (static_cast<unsigned char>(c) < 32 || static_cast<unsigned char>(c) > 126) c = '?';
    return "the first line is '" + line + "', expected '#ROSBAG V2.0' (the only bag format read)";
  }
  std::set<uint64_t> starts;
  std::optional<uint64_t> index_pos;
  std::vector<uint64_t> chunk_positions;
  uint64_t at = kMagic.size();
  while (at < file_size) {
    const std::string where = "record at byte " + std::to_string(at);
    const uint64_t left = file_size - at;
    if (left < 4) return where + ": truncated header length";
    const uint32_t header_len = u32(read_at(at, 4), 0);
    if (header_len > left - 4)
      return where + " claims a " + std::to_string(header_len) + "-byte header, " + std::to_string(left - 4) +
             " bytes are left";
    if (header_len > kMaxHeaderBytes)
      return where + " claims a " + std::to_string(header_len) + "-byte header, more than the limit of " +
             std::to_string(kMaxHeaderBytes);
    const std::string header_bytes = read_at(at + 4, header_len);
    const std::string_view header(header_bytes);
    const uint64_t data_at = at + 4 + header_len;
    if (file_size - data_at < 4) return where + ": truncated data length";
    const uint32_t data_len = u32(read_at(data_at, 4), 0);
    if (data_len > file_size - data_at - 4)
      return where + " claims " + std::to_string(data_len) + " bytes of data, " +
             std::to_string(file_size - data_at - 4) + " bytes are left";
    std::map<std::string, std::string_view> fields;
    if (!header_fields(header, &fields)) return where + ": a header field does not fit its header";
    const auto op = fields.find("op");
    if (op == fields.end() || op->second.size() != 1) return where + ": no op field";
    const auto kind = static_cast<uint8_t>(op->second[0]);
    if (kind == kOpBagHeader) {
      index_pos = field_u64(fields, "index_pos");
      if (!index_pos) return where + ": the bag header has no index_pos";
    } else if (kind == kOpChunk) {
      const auto size = fields.find("size");
      const auto compression = fields.find("compression");
      if (size == fields.end() || size->second.size() != 4 || compression == fields.end())
        return where + ": a chunk without size or compression";
      const uint32_t usize = u32(size->second, 0);
      if (usize > kMaxChunkBytes)
        return where + ": a chunk of " + std::to_string(usize) + " bytes, more than the limit of " +
               std::to_string(kMaxChunkBytes);
      if (compression->second == "none" && usize != data_len)
        return where + ": an uncompressed chunk of " + std::to_string(data_len) + " bytes claims " +
               std::to_string(usize);
      if (compression->second == "none")
        if (auto problem = chunk_records_problem(read_at(data_at + 4, data_len), at)) return problem;
    } else if (kind == kOpChunkInfo) {
      const auto pos = field_u64(fields, "chunk_pos");
      if (!pos) return where + ": a chunk info without chunk_pos";
      chunk_positions.push_back(*pos);
    }
    starts.insert(at);
    at = data_at + 4 + data_len;
  }
  if (index_pos && *index_pos != file_size && !starts.count(*index_pos))
    return "the bag header's index_pos " + std::to_string(*index_pos) + " is not the start of a record";
  for (uint64_t p : chunk_positions)
    if (!starts.count(p)) return "a chunk info's chunk_pos " + std::to_string(p) + " is not the start of a record";
  return std::nullopt;
}

}  // namespace activemap::hw::replay
