#pragma once
// Where the project's files are found at run time.
#include <filesystem>

namespace activemap::hw {

// The assets folder: $ACTIVEMAP_ASSETS when set, else the source tree's assets/ compiled in.
std::filesystem::path asset_root();
// The shared data folder (../shared/data beside the checkout): $ACTIVEMAP_SHARED_DATA or
// the compiled-in default.
std::filesystem::path shared_data_root();

// Resolves a relative path named in a file that lives in `base_dir`: tried against
// base_dir, then the asset root, then the current directory. Absolute paths are kept.
// Returns an empty path when no candidate exists.
std::filesystem::path resolve_asset(const std::filesystem::path& p,
                                    const std::filesystem::path& base_dir);

}  // namespace activemap::hw
