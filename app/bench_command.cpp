// activemap bench: an exploration per scene x strategy x seed, each through the pipeline in
// a forked worker (fork without exec: the same code in-process, with its own GL context and
// its own log.txt, and the runs in parallel), then table.csv, table.md (per scene and mean
// per strategy, the paper's Table 1) and the per-object IoU bar plot of scene 4
// (bench_table.hpp). With --shard K/N only that shard's runs and its manifest
// (bench_shard.hpp); bench-merge makes the tables.
#include <spdlog/spdlog.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>
#include <fcntl.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "activemap/pipeline/config_fields.hpp"
#include "activemap/pipeline/options_io.hpp"
#include "activemap/slam/io/atomic_file.hpp"
#include "activemap/slam/nbv/strategy.hpp"
#include "commands.hpp"
#include "bench_shard.hpp"
#include "bench_table.hpp"
#include "run_info.hpp"
#include "output_folder.hpp"

namespace activemap::app {

// bench's config (run.json "config", --config): found by ADL from pipeline::write_fields.
template <class V>
void visit_fields(BenchOptions& o, V& v) {
  v("scenes", o.scenes);
  v("strategies", o.strategies);
  v("seeds", o.seeds);
  v("jobs", o.jobs);
  v("noise", o.noise);
  v("detector_model", o.detector_model);
  v.nested("exploration", o.exploration);
}

namespace {
std::vector<std::string> split(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream ss(s);
  std::string item;
  while (std::getline(ss, item, ','))
    if (!item.empty()) out.push_back(item);
  return out;
}


// The exploration of one job: the bench's options with the job's strategy and seed
// (the seed also seeds the sensor noise, as `explore --seed` does).
ExploreOptions job_options(const BenchOptions& o, const BenchRun& j) {
  ExploreOptions e;
  e.scene = j.file;
  e.exploration = o.exploration;
  e.exploration.strategy = j.strategy;
  e.exploration.seed = static_cast<uint64_t>(j.seed);
  e.exploration.follow_leads = o.exploration.follow_leads && j.strategy == "object";
  e.exploration.class_uncertainty = o.exploration.class_uncertainty && j.strategy == "object";
  if (j.strategy != "object") e.exploration.survey_weight = 0.0;
  e.noise = o.noise;
  e.noise_seed = static_cast<uint64_t>(j.seed);
  e.detector_model = o.detector_model;
  e.out = j.dir;
  return e;
}

// Forks a worker that runs the job's exploration in-process (run_explore) with its output
// in the job's log.txt, as `activemap -q explore --config RUN/run.json` would.
pid_t spawn(const BenchOptions& o, const BenchRun& j) {
  std::filesystem::create_directories(j.dir);
  const ExploreOptions e = job_options(o, j);
  // The explore command that repeats the run: its run.json holds its whole config.
  const std::vector<std::string> argv{"activemap", "-q",  "explore", "--config", shown_path(j.dir / "run.json").string(),
                                      "--out",     shown_path(j.dir).string()};
  const std::string log = (j.dir / "log.txt").string();
  std::fflush(stdout);
  std::fflush(stderr);
  const pid_t pid = fork();
  if (pid == 0) {
    const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (fd >= 0) {
      dup2(fd, 1);
      dup2(fd, 2);
      close(fd);
    }
    spdlog::set_level(spdlog::level::warn);
    set_command_line(argv);
    int rc = kExitFailure;
    try {
      rc = run_explore(e);
    } catch (const std::exception& ex) {
      std::fprintf(stderr, "activemap explore: %s\n", ex.what());
    }
    std::fflush(stdout);
    std::fflush(stderr);
    _exit(rc);
  }
  return pid;
}

}  // namespace

nlohmann::json bench_config_json(const BenchOptions& o) { return pipeline::write_fields(o); }

Status read_bench_config(const std::filesystem::path& file, BenchOptions* o) { return pipeline::read_config_file(file.string(), o); }

int run_bench(const BenchOptions& o) {
  const auto t0 = Clock::now();
  std::vector<std::filesystem::path> scenes;
  std::error_code ec;
  if (std::filesystem::is_directory(o.scenes, ec)) {
    for (const auto& e : std::filesystem::directory_iterator(o.scenes))
      if (e.path().extension() == ".yaml") scenes.push_back(e.path());
    std::sort(scenes.begin(), scenes.end());
  } else if (std::filesystem::is_regular_file(o.scenes, ec)) {
    scenes.push_back(o.scenes);
  }
  if (scenes.empty()) {
    std::fprintf(stderr, "activemap bench: no scene files (*.yaml) in %s\n", o.scenes.c_str());
    return kExitBadInput;
  }
  const auto strategies = split(o.strategies);
  const auto& known = slam::nbv::strategy_names();
  for (const auto& s : strategies)
    if (std::find(known.begin(), known.end(), s) == known.end()) {
      std::fprintf(stderr, "activemap bench: unknown strategy '%s' (known: init, random, coverage, object)\n",
                   s.c_str());
      return kExitBadInput;
    }
  if (strategies.empty() || o.seeds < 1 || o.jobs < 1) {
    std::fprintf(stderr, "activemap bench: give at least one strategy, --seeds >= 1 and --jobs >= 1\n");
    return kExitBadInput;
  }
  BenchShard shard;
  std::string why;
  if (!o.shard.empty() && !parse_bench_shard(o.shard, &shard, &why)) {
    std::fprintf(stderr, "activemap bench: %s\n", why.c_str());
    return kExitBadInput;
  }
  const std::vector<BenchRun> all = bench_run_list(scenes, strategies, o.seeds);
  std::vector<BenchRun> jobs;  // this shard's runs (all without --shard), dirs under --out
  for (const auto& r : all)
    if (shard_owns(shard, r.index)) {
      jobs.push_back(r);
      jobs.back().dir = o.out / r.dir;
    }
  if (!o.exploration.validate(&why)) {
    std::fprintf(stderr, "activemap bench: %s\n", why.c_str());
    return kExitBadInput;
  }
  std::filesystem::create_directories(o.out);
  std::fprintf(stderr, "bench: %zu runs (%zu scenes x %zu strategies x %d seeds), %d at a time\n", all.size(),
               scenes.size(), strategies.size(), o.seeds, o.jobs);
  if (!o.shard.empty()) {
    std::fprintf(stderr, "bench: shard %d/%d: %zu of the %zu runs, manifest %s\n", shard.k, shard.n, jobs.size(),
                 all.size(), (o.out / shard_manifest_name(shard)).c_str());
    write_shard_manifest(o.out, shard, o, scenes, strategies, all.size(), jobs);
  }
  std::map<pid_t, std::pair<size_t, Clock::time_point>> running;
  size_t next = 0, finished = 0;
  while (next < jobs.size() || !running.empty()) {
    while (next < jobs.size() && static_cast<int>(running.size()) < o.jobs) {
      const pid_t pid = spawn(o, jobs[next]);
      if (pid < 0) {
        std::fprintf(stderr, "activemap bench: fork failed\n");
        jobs[next].status = -1;
      } else {
        running[pid] = {next, Clock::now()};
      }
      ++next;
    }
    if (running.empty()) continue;
    int st = 0;
    struct rusage ru {};
    const pid_t pid = wait4(-1, &st, 0, &ru);
    if (pid < 0) break;
    const auto it = running.find(pid);
    if (it == running.end()) continue;
    BenchRun& j = jobs[it->second.first];
    j.finished = true;
    j.status = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
    j.child_s = seconds_since(it->second.second);
    j.cpu_s = static_cast<double>(ru.ru_utime.tv_sec + ru.ru_stime.tv_sec) +
              1e-6 * static_cast<double>(ru.ru_utime.tv_usec + ru.ru_stime.tv_usec);
    running.erase(it);
    ++finished;
    std::fprintf(stderr, "[%zu/%zu] %s %s seed %d: %s (%.1f s, %.1f s CPU)\n", finished, jobs.size(),
                 j.scene.c_str(), j.strategy.c_str(), j.seed,
                 j.status == 0 ? "ok" : ("exit " + std::to_string(j.status)).c_str(), j.child_s, j.cpu_s);
    if (!o.shard.empty()) write_shard_manifest(o.out, shard, o, scenes, strategies, all.size(), jobs);
  }
  int failed = 0;
  double cpu_total = 0.0;
  for (const auto& j : jobs) failed += j.status != 0, cpu_total += j.cpu_s;
  if (!o.shard.empty()) {
    std::printf("wrote %s/{%s, runs/}: shard %d/%d, %zu of %zu runs, %d failed, %.1f s; the tables: activemap "
                "bench-merge --out DIR and the folders of all %d shards\n",
                shown_path(o.out).c_str(), shard_manifest_name(shard).c_str(), shard.k, shard.n, jobs.size(), all.size(), failed,
                seconds_since(t0), shard.n);
    return failed ? kExitFailure : kExitOk;
  }

  RunInfo info;
  info.command = "bench";
  info.seed = "1.." + std::to_string(o.seeds);
  info.config = bench_config_json(o);
  info.wall_s = seconds_since(t0);
  info.results = {{"runs", static_cast<double>(jobs.size())}, {"failed", static_cast<double>(failed)},
                  {"children_cpu_s", cpu_total}};
  const std::string md = write_bench_tables(
      o.out, jobs, scenes.size(), strategies, o,
      "\nBench wall time " + std::to_string(static_cast<int>(info.wall_s)) + " s with " + std::to_string(o.jobs) +
          " jobs; the runs took " + std::to_string(static_cast<int>(cpu_total)) + " s of CPU in all.\n");
  write_run_info(o.out, info);
  std::printf("%s", md.c_str());
  std::printf("wrote %s/{table.csv, table.md, table1.md, history_*.png, run.json, runs/}; %zu runs, %d failed, %.1f s\n",
              shown_path(o.out).c_str(), jobs.size(), failed, info.wall_s);
  return failed ? kExitFailure : kExitOk;
}

}  // namespace activemap::app
