#pragma once
// A command's --poses: tracked | groundtruth (alias truth) | arm, with the command's default
// when empty. Prints "activemap COMMAND: ..." and returns nullopt for an unknown name, or
// for arm poses on a source without an arm (a TUM folder).
#include <optional>
#include <string>

namespace activemap::app {

std::optional<std::string> choose_poses(const std::string& command, const std::string& given,
                                        const std::string& fallback, bool source_has_arm);

}  // namespace activemap::app
