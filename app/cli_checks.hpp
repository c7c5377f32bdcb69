#pragma once
// The command line's checks of option values (docs/reliability.md, "Output folders and exit
// codes"), free of CLI11: each returns "" when the text is acceptable, else one line
// "expected ..., found ..." that cli.cpp prints after the option's name. cli_validators.hpp
// wraps them as CLI11 validators.
#include <cstdint>
#include <string>
#include <vector>

namespace activemap::app {

// An integer in [lo, hi], digits with an optional sign, nothing else.
std::string check_int(const std::string& text, long long lo, long long hi);
// An unsigned 64-bit integer (a seed): digits only, no sign; at most 2^64 - 1.
std::string check_unsigned(const std::string& text);
// A finite number in [lo, hi] (or (lo, hi] with lo_open), unit (e.g. "m") named in the message.
std::string check_real(const std::string& text, double lo, double hi, bool lo_open,
                       const std::string& unit);
// An existing regular file (not a folder, FIFO, device or socket: those would hang or fail late).
std::string check_regular_file(const std::string& path);
// An existing folder.
std::string check_folder(const std::string& path);
// An existing regular file or folder.
std::string check_file_or_folder(const std::string& path);
// What a path is, for messages: "no such file or folder", "a FIFO", "a folder", ...
std::string path_kind(const std::string& path);

// "unknown command 'x' (known: a, b, ...)" / "give a command (known: ...)".
std::string unknown_command_message(const std::string& given,
                                    const std::vector<std::string>& known);

}  // namespace activemap::app
