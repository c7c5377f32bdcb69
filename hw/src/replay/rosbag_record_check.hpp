#pragma once
// A walk over the records of a ROS 1 bag (format 2.0) before rosbag_storage opens it:
// rosbag allocates whatever a record's header claims (the fuzzer made it ask for 2.3 GB),
// so every record's header and data length must fit in the file, the bag header's
// index_pos and every chunk info's chunk_pos must name a record, and a chunk's uncompressed
// size must be at most 1 GiB (and equal its data for an uncompressed chunk).
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

namespace activemap::hw::replay {

// nullopt when the file passes (or is no bag 2.0: rosbag then says what it is); otherwise
// the reason ("record at byte 4242 claims a 2315255808-byte header, 1200 bytes are left").
// Reads the record headers only, not the data between them.
std::optional<std::string> rosbag_record_problem(const std::filesystem::path& file);

}  // namespace activemap::hw::replay
