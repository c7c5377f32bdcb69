#pragma once
// The pixel size a PNG or JPEG file claims in its header, read without decoding, so that a
// reader can refuse an image whose header asks for gigabytes before the decoder allocates.
#include <optional>
#include <string>
#include <string_view>

namespace activemap::slam::io {

struct ImageHeaderSize {
  int width = 0, height = 0;  // px
};

// True when the bytes start with the PNG or the JPEG signature: the only formats the
// readers hand to a decoder (OpenCV would otherwise try every codec it has, DICOM included,
// on any bytes: the fuzzer made its DICOM reader ask for 2.4 GB).
bool is_png_or_jpeg(std::string_view bytes);

// PNG (IHDR) or JPEG (the first SOFn marker); nullopt for other formats or a header too
// short or corrupt to tell.
std::optional<ImageHeaderSize> image_header_size(std::string_view bytes);

// nullopt when the bytes are not PNG/JPEG or claim at most max_side px per side; otherwise
// "<name>: the image header claims W x H px, more than the limit of N px per side".
std::optional<std::string> image_size_problem(std::string_view bytes, const std::string& name, int max_side);

}  // namespace activemap::slam::io
