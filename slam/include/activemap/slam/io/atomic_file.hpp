#pragma once
// Atomic output: data goes to a temporary file in the target's folder, is flushed to
// disk, then renamed over the target, so an interrupted run never leaves a half-written
// file behind. Throws std::runtime_error with the path and the reason on failure.
#include <cstdint>
#include <filesystem>
#include <string_view>
#include <vector>

namespace activemap::slam::io {

void write_file_atomic(const std::filesystem::path& path, std::string_view bytes);
void write_file_atomic(const std::filesystem::path& path, const std::vector<uint8_t>& bytes);

}  // namespace activemap::slam::io
