// `bench --shard K/N`'s manifest and `bench-merge` (bench_shard.hpp): the shards' manifests
// checked against each other (one config, each shard once, every run in exactly one shard
// and finished), then the tables by write_bench_tables, as the one-machine bench writes them.
#include "bench_shard.hpp"

#include <algorithm>
#include <charconv>
#include <cstdio>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>

#include "activemap/slam/io/atomic_file.hpp"
#include "run_info.hpp"
#include "output_folder.hpp"

namespace activemap::app {

namespace {
namespace fs = std::filesystem;
constexpr const char* kManifestFormat = "activemap bench shard 1";

bool parse_positive(const std::string& s, int* v) {
  if (s.empty() || s.size() > 9 || !std::all_of(s.begin(), s.end(), [](char c) { return c >= '0' && c <= '9'; }))
    return false;
  return std::from_chars(s.data(), s.data() + s.size(), *v).ec == std::errc{};
}

// The first difference between two configs ("seeds: 2 vs 3", "exploration.steps: 1 vs 2"),
// "" when none; `jobs` (workers at once on one machine) may differ between shards.
std::string config_difference(const nlohmann::json& a, const nlohmann::json& b, const std::string& prefix) {
  if (a.is_object() && b.is_object()) {
    std::vector<std::string> keys;
    for (const auto& [k, v] : a.items()) keys.push_back(k);
    for (const auto& [k, v] : b.items())
      if (!a.contains(k)) keys.push_back(k);
    for (const auto& k : keys) {
      if (prefix.empty() && k == "jobs") continue;
      const std::string name = prefix.empty() ? k : prefix + "." + k;
      if (!a.contains(k)) return name + ": missing vs " + b.at(k).dump();
      if (!b.contains(k)) return name + ": " + a.at(k).dump() + " vs missing";
      const std::string d = config_difference(a.at(k), b.at(k), name);
      if (!d.empty()) return d;
    }
    return "";
  }
  if (a == b) return "";
  return (prefix.empty() ? std::string("config") : prefix) + ": " + a.dump() + " vs " + b.dump();
}

struct Manifest {
  fs::path file;
  fs::path dir;  // the runs' dirs are relative to it
  BenchShard shard;
  nlohmann::json json;
};

int bad(const std::string& what) {
  std::fprintf(stderr, "activemap bench-merge: %s\n", what.c_str());
  return kExitBadInput;
}

// The manifests a SHARD argument names: the file itself, or a folder's shard-*-of-*.json.
std::vector<fs::path> manifest_files(const fs::path& p) {
  std::vector<fs::path> files;
  std::error_code ec;
  if (fs::is_regular_file(p, ec)) {
    files.push_back(p);
  } else if (fs::is_directory(p, ec)) {
    for (const auto& e : fs::directory_iterator(p, ec)) {
      const std::string name = e.path().filename().string();
      if (name.rfind("shard-", 0) == 0 && name.find("-of-") != std::string::npos && e.path().extension() == ".json")
        files.push_back(e.path());
    }
    std::sort(files.begin(), files.end());
  }
  return files;
}
}  // namespace

bool parse_bench_shard(const std::string& text, BenchShard* shard, std::string* why) {
  const auto slash = text.find('/');
  int k = 0, n = 0;
  if (slash == std::string::npos || !parse_positive(text.substr(0, slash), &k) ||
      !parse_positive(text.substr(slash + 1), &n)) {
    *why = "--shard '" + text + "': give K/N, shard K of N (e.g. --shard 1/4)";
    return false;
  }
  if (n < 1) {
    *why = "--shard '" + text + "': N (the number of shards) must be at least 1";
    return false;
  }
  if (k < 1 || k > n) {
    *why = "--shard '" + text + "': K must be between 1 and N (" + std::to_string(n) + ")";
    return false;
  }
  shard->k = k;
  shard->n = n;
  return true;
}

std::string shard_manifest_name(const BenchShard& s) {
  return "shard-" + std::to_string(s.k) + "-of-" + std::to_string(s.n) + ".json";
}

void write_shard_manifest(const fs::path& out, const BenchShard& shard, const BenchOptions& o,
                          const std::vector<fs::path>& scene_files, const std::vector<std::string>& strategies,
                          size_t total_runs, const std::vector<BenchRun>& owned) {
  nlohmann::json j;
  j["format"] = kManifestFormat;
  j["shard"] = std::to_string(shard.k) + "/" + std::to_string(shard.n);
  j["command"] = "bench";  // with argv: a run.json to `bench --config` (load_config_file)
  j["argv"] = command_line();
  j["config"] = bench_config_json(o);
  j["scene_files"] = nlohmann::json::array();
  for (const auto& f : scene_files) j["scene_files"].push_back(f.string());
  j["strategies"] = strategies;
  j["total_runs"] = total_runs;
  j["runs"] = nlohmann::json::array();
  size_t finished = 0;
  for (const auto& r : owned) {
    finished += r.finished;
    j["runs"].push_back({{"index", r.index},
                         {"name", bench_run_name(r)},
                         {"dir", r.dir.lexically_relative(out).string()},
                         {"finished", r.finished},
                         {"status", r.status},
                         {"wall_s", r.child_s},
                         {"cpu_s", r.cpu_s}});
  }
  j["finished"] = finished;
  slam::io::write_file_atomic(out / shard_manifest_name(shard), j.dump(2) + "\n");
}

int run_bench_merge(const BenchMergeOptions& o) {
  const auto t0 = Clock::now();
  if (o.shards.empty()) return bad("give the shards' folders (bench --shard K/N --out DIR)");
  std::vector<Manifest> ms;
  for (const auto& p : o.shards) {
    std::error_code ec;
    if (!fs::exists(p, ec)) return bad(p.string() + ": no such folder or file");
    const auto files = manifest_files(p);
    if (files.empty())
      return bad(p.string() + ": no shard manifest (shard-K-of-N.json, written by bench --shard K/N)");
    for (const auto& f : files) {
      Manifest m;
      m.file = f;
      m.dir = f.parent_path();
      try {
        std::ifstream in(f);
        m.json = nlohmann::json::parse(in);
        if (m.json.value("format", "") != kManifestFormat) return bad(f.string() + ": not a bench shard manifest");
        std::string why;
        if (!parse_bench_shard(m.json.at("shard").get<std::string>(), &m.shard, &why))
          return bad(f.string() + ": " + why);
        (void)m.json.at("config").at("seeds").get<int>();
        (void)m.json.at("scene_files").get<std::vector<std::string>>();
        (void)m.json.at("strategies").get<std::vector<std::string>>();
        (void)m.json.at("total_runs").get<size_t>();
        for (const auto& r : m.json.at("runs")) {
          (void)r.at("index").get<size_t>(), (void)r.at("name").get<std::string>(),
              (void)r.at("dir").get<std::string>(), (void)r.at("finished").get<bool>(),
              (void)r.at("status").get<int>(), (void)r.at("cpu_s").get<double>(), (void)r.at("wall_s").get<double>();
        }
      } catch (const std::exception& e) {
        return bad(f.string() + ": unreadable shard manifest: " + e.what());
      }
      ms.push_back(std::move(m));
    }
  }

  // One config: the same shard count, options, scene files and strategies.
  const Manifest& ref = ms.front();
  for (const auto& m : ms) {
    if (m.shard.n != ref.shard.n)
      return bad(m.file.string() + " is shard " + m.json["shard"].get<std::string>() + " but " + ref.file.string() +
                 " is shard " + ref.json["shard"].get<std::string>() + ": shards of different splits");
    const std::string d = config_difference(ref.json["config"], m.json["config"], "");
    if (!d.empty())
      return bad(m.file.string() + " and " + ref.file.string() + " are of different configs (" + d + ")");
    for (const char* key : {"scene_files", "strategies", "total_runs"})
      if (m.json[key] != ref.json[key])
        return bad(m.file.string() + " and " + ref.file.string() + " are of different configs (" + key + ": " +
                   m.json[key].dump() + " vs " + ref.json[key].dump() + ")");
  }
  std::map<int, const Manifest*> by_k;
  for (const auto& m : ms) {
    const auto [it, fresh] = by_k.emplace(m.shard.k, &m);
    if (!fresh)
      return bad("shard " + m.json["shard"].get<std::string>() + " is given twice: " + it->second->file.string() +
                 " and " + m.file.string());
  }

  BenchOptions bo;
  if (const Status s = read_bench_config(ref.file, &bo); !s.ok()) return bad(ref.file.string() + ": " + s.why());
  std::vector<fs::path> scene_files;
  for (const auto& f : ref.json["scene_files"]) scene_files.emplace_back(f.get<std::string>());
  const auto strategies = ref.json["strategies"].get<std::vector<std::string>>();
  std::vector<BenchRun> runs = bench_run_list(scene_files, strategies, bo.seeds);
  if (runs.size() != ref.json["total_runs"].get<size_t>())
    return bad(ref.file.string() + ": total_runs " + ref.json["total_runs"].dump() + " is not the config's " +
               std::to_string(runs.size()) + " runs");

  // Every run in exactly one shard, its own by the assignment, finished, with its folder.
  std::vector<const Manifest*> owner(runs.size(), nullptr);
  for (const auto& m : ms)
    for (const auto& r : m.json["runs"]) {
      const auto index = r["index"].get<size_t>();
      const auto name = r["name"].get<std::string>();
      if (index >= runs.size() || name != bench_run_name(runs[index]))
        return bad(m.file.string() + ": run " + name + " is not run " + std::to_string(index) + " of the config");
      if (owner[index])
        return bad("run " + name + " is in two shards: " + owner[index]->file.string() + " and " + m.file.string());
      if (!shard_owns(m.shard, index))
        return bad(m.file.string() + ": run " + name + " belongs to shard " +
                   std::to_string(index % static_cast<size_t>(m.shard.n) + 1) + "/" + std::to_string(m.shard.n));
      if (!r["finished"].get<bool>())
        return bad(m.file.string() + ": run " + name +
                   " did not finish (the shard was stopped or is still running): run the shard again");
      BenchRun& run = runs[index];
      run.dir = m.dir / r["dir"].get<std::string>();
      run.status = r["status"].get<int>();
      run.child_s = r["wall_s"].get<double>();
      run.cpu_s = r["cpu_s"].get<double>();
      run.finished = true;
      std::error_code ec;
      if (run.status == 0 && !fs::is_regular_file(run.dir / "run.json", ec))
        return bad(m.file.string() + ": run " + name + " has no " + (run.dir / "run.json").string() +
                   " (the shard's runs/ folder belongs beside its manifest)");
      owner[index] = &m;
    }
  std::vector<std::string> missing_shards;
  for (int k = 1; k <= ref.shard.n; ++k)
    if (!by_k.count(k)) missing_shards.push_back(std::to_string(k) + "/" + std::to_string(ref.shard.n));
  size_t missing = 0;
  std::string first_missing;
  for (size_t i = 0; i < runs.size(); ++i)
    if (!owner[i]) {
      if (missing++ == 0) first_missing = bench_run_name(runs[i]);
    }
  if (missing > 0 || !missing_shards.empty()) {
    std::string shards;
    for (const auto& s : missing_shards) shards += (shards.empty() ? "" : ", ") + s;
    return bad(std::to_string(missing) + " of " + std::to_string(runs.size()) + " runs are in no shard given" +
               (missing ? " (first: " + first_missing + ")" : std::string()) +
               (shards.empty() ? std::string() : "; missing shards: " + shards));
  }

  std::error_code ec;
  fs::create_directories(o.out, ec);
  if (ec) return bad(shown_path(o.out).string() + ": cannot create the folder: " + ec.message());
  double cpu_total = 0.0;
  int failed = 0;
  for (const auto& r : runs) cpu_total += r.cpu_s, failed += r.status != 0;
  const std::string footer = "\nMerged from " + std::to_string(ms.size()) + " shards; the runs took " +
                             std::to_string(static_cast<int>(cpu_total)) + " s of CPU in all.\n";
  const std::string md = write_bench_tables(o.out, runs, scene_files.size(), strategies, bo, footer);
  RunInfo info;
  info.command = "bench-merge";
  info.seed = "1.." + std::to_string(bo.seeds);
  info.config = ref.json["config"];
  info.wall_s = seconds_since(t0);
  info.results = {{"runs", static_cast<double>(runs.size())},
                  {"failed", static_cast<double>(failed)},
                  {"shards", static_cast<double>(ms.size())},
                  {"children_cpu_s", cpu_total}};
  write_run_info(o.out, info);
  std::printf("%s", md.c_str());
  std::printf("wrote %s/{table.csv, table.md, table1.md, history_*.png, run.json} from %zu shards; %zu runs, %d failed\n",
              shown_path(o.out).c_str(), ms.size(), runs.size(), failed);
  return failed ? kExitFailure : kExitOk;
}

}  // namespace activemap::app
