#include "run_info.hpp"

#include <chrono>
#include <ctime>
#include <fstream>
#include <nlohmann/json.hpp>

#include "activemap/slam/io/atomic_file.hpp"

namespace activemap::app {

namespace {
std::vector<std::string>& args() {
  static std::vector<std::string> a;
  return a;
}
}  // namespace

void set_command_line(int argc, char** argv) {
  args().assign(argv, argv + argc);
}
void set_command_line(std::vector<std::string> argv) { args() = std::move(argv); }
const std::vector<std::string>& command_line() { return args(); }
std::string command_name() {
  const auto& a = args();
  for (size_t i = 1; i < a.size(); ++i) {
    if (a[i].empty() || a[i][0] == '-') continue;
    return a[i] == "scene" && i + 1 < a.size() ? "scene " + a[i + 1] : a[i];
  }
  return "";
}

void write_run_info(const std::filesystem::path& dir, const RunInfo& info) {
  nlohmann::json j;
  j["command"] = info.command;
  j["argv"] = command_line();
  j["seed"] = info.seed;
  j["git_revision"] = ACTIVEMAP_GIT_REVISION;
  j["version"] = "0.1.0";
  const std::time_t now = std::time(nullptr);
  char buf[64];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&now));
  j["finished_utc"] = buf;
  if (!info.config.is_null()) j["config"] = info.config;
  j["wall_s"] = info.wall_s;
  nlohmann::json t = nlohmann::json::object();
  for (const auto& [k, v] : info.timings_s) t[k] = v;
  j["timings_s"] = t;
  if (!info.results.empty()) {
    nlohmann::json r = nlohmann::json::object();
    for (const auto& [k, v] : info.results) r[k] = v;
    j["results"] = r;
  }
  std::filesystem::create_directories(dir);
  slam::io::write_file_atomic(dir / "run.json", j.dump(2) + "\n");
}

std::filesystem::path scene_of_run(const std::filesystem::path& run) {
  std::ifstream in(run / "run.json");
  if (!in) return {};
  try {
    const nlohmann::json j = nlohmann::json::parse(in);
    if (j.contains("config") && j["config"].is_object() && j["config"].contains("scene") &&
        j["config"]["scene"].is_string())
      return j["config"]["scene"].get<std::string>();
    const auto& argv = j.at("argv");
    for (size_t i = 0; i + 1 < argv.size(); ++i)
      if (argv[i].get<std::string>() == "--scene") return argv[i + 1].get<std::string>();
  } catch (const std::exception&) {
  }
  return {};
}

}  // namespace activemap::app
