#pragma once
// One image file of a user's (a TUM frame, a scene texture): a regular PNG or JPEG file of
// at most 64 MiB whose header claims at most 16384 px per side, decoded by OpenCV. Never
// throws.
#include <filesystem>
#include <opencv2/core.hpp>
#include <string>

namespace activemap::hw::replay {

// The decoded image (cv::imread flags), or an empty Mat and *why: "<file>: expected a
// regular file, found a FIFO (named pipe)", "<file>: the image header claims ...",
// "<file>: not an image OpenCV can decode".
cv::Mat read_image_file(const std::filesystem::path& file, int imread_flags, std::string* why);

// The same on the file's bytes; `name` stands for the file in *why.
cv::Mat decode_image_bytes(const std::string& bytes, const std::string& name, int imread_flags, std::string* why);

}  // namespace activemap::hw::replay
