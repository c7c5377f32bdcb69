#pragma once
// For the fuzz targets whose parser reads a path (scene YAML resolves meshes beside the
// file, TUM folders, URDF, bags): one private folder per process under $TMPDIR, and the
// input written to a file in it.
#include <unistd.h>

#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

namespace activemap::fuzz {

// Created on first use, removed when the process exits normally.
inline const std::filesystem::path& temp_folder() {
  struct Folder {
    std::filesystem::path path;
    Folder() {
      const char* base = std::getenv("TMPDIR");
      std::string tmpl = std::string(base && *base ? base : "/tmp") + "/activemap-fuzz-XXXXXX";
      if (!::mkdtemp(tmpl.data())) std::abort();
      path = tmpl;
    }
    ~Folder() {
      std::error_code ec;
      std::filesystem::remove_all(path, ec);
    }
  };
  static const Folder folder;
  return folder.path;
}

inline std::filesystem::path write_temp(const std::string& name, const uint8_t* data, size_t size) {
  const auto path = temp_folder() / name;
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  return path;
}

inline std::filesystem::path write_temp(const std::string& name, const std::string& text) {
  return write_temp(name, reinterpret_cast<const uint8_t*>(text.data()), text.size());
}

}  // namespace activemap::fuzz
