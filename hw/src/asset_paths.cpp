#include "activemap/hw/asset_paths.hpp"

#include <cstdlib>

namespace activemap::hw {

std::filesystem::path asset_root() {
  if (const char* env = std::getenv("ACTIVEMAP_ASSETS"); env && *env) return env;
  return ACTIVEMAP_ASSET_DIR;
}

std::filesystem::path shared_data_root() {
  if (const char* env = std::getenv("ACTIVEMAP_SHARED_DATA"); env && *env) return env;
  return ACTIVEMAP_SHARED_DATA_DIR;
}

std::filesystem::path resolve_asset(const std::filesystem::path& p,
                                    const std::filesystem::path& base_dir) {
  std::error_code ec;
  if (p.empty()) return {};
  if (p.is_absolute()) return std::filesystem::exists(p, ec) ? p : std::filesystem::path{};
  for (const auto& root : {base_dir, asset_root(), std::filesystem::current_path(ec)}) {
    if (root.empty()) continue;
    const auto candidate = root / p;
    if (std::filesystem::exists(candidate, ec))
      return std::filesystem::weakly_canonical(candidate, ec);
  }
  return {};
}

}  // namespace activemap::hw
