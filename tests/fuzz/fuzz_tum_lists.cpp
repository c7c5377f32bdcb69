// TUM folders (hw::replay::TumFolderReader::open): the input is split at lines "----" into
// rgb.txt, depth.txt, groundtruth.txt and intrinsics.yaml of a fresh folder. Never throws.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "activemap/hw/replay/tum_folder_reader.hpp"
#include "fuzz_temp_path.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  namespace fs = std::filesystem;
  const std::string text(reinterpret_cast<const char*>(data), size);
  std::vector<std::string> parts;
  size_t at = 0;
  while (parts.size() < 3) {
    const size_t cut = text.find("\n----\n", at);
    if (cut == std::string::npos) break;
    parts.push_back(text.substr(at, cut - at));
    at = cut + 6;
  }
  parts.push_back(text.substr(std::min(at, text.size())));
  const fs::path dir = activemap::fuzz::temp_folder() / "tum";
  std::error_code ec;
  fs::remove_all(dir, ec);
  fs::create_directories(dir, ec);
  const char* names[] = {"rgb.txt", "depth.txt", "groundtruth.txt", "intrinsics.yaml"};
  for (size_t i = 0; i < parts.size(); ++i)
    activemap::fuzz::write_temp(std::string("tum/") + names[i], parts[i]);
  std::string error;
  activemap::hw::replay::TumReaderOptions options;
  if (parts.size() < 4) options.intrinsics = activemap::hw::replay::intrinsics_from_option("fr1", nullptr);
  const auto reader = activemap::hw::replay::TumFolderReader::open(dir, options, &error);
  if (reader && reader->size() > 0) {
    std::string why;
    (void)reader->read(0, &why);  // the images do not exist: a reason, no crash
  }
  return 0;
}
