#pragma once
// run.json of a run folder: the command line, seed, git revision, the config and timings.
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace activemap::app {

struct RunInfo {
  std::string command;  // e.g. "render"
  std::vector<std::string> argv;
  std::string seed;
  double wall_s = 0.0;
  std::vector<std::pair<std::string, double>> timings_s;
  std::vector<std::pair<std::string, double>> results;  // headline figures of the run ("results")
  // The options the run was made with (the sessions' options among them): what
  // `--config RUN/run.json` reads back to repeat it. Null: not written.
  nlohmann::json config;
};

void set_command_line(int argc, char** argv);
void set_command_line(std::vector<std::string> argv);
const std::vector<std::string>& command_line();
// The subcommand of the command line ("render", "scene check"), for messages; "" when none.
std::string command_name();
void write_run_info(const std::filesystem::path& dir, const RunInfo& info);
// The scene a run folder's run.json names (its config's scene, else its --scene argument),
// "" when none or when run.json does not parse.
std::filesystem::path scene_of_run(const std::filesystem::path& run);

}  // namespace activemap::app
