// activemap bench: an exploration per scene x strategy x seed, each through the pipeline in
// a forked worker (fork without exec: the same code in-process, with its own GL context and
// its own log.txt, and the runs in parallel), then table.csv, table.md (per scene and mean
// per strategy, the paper's Table 1) and the per-object IoU bar plot of scene 4.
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
#include <opencv2/imgproc.hpp>
#include <sstream>

#include "activemap/pipeline/config_fields.hpp"
#include "activemap/pipeline/options_io.hpp"
#include "activemap/slam/io/atomic_file.hpp"
#include "activemap/slam/nbv/strategy.hpp"
#include "commands.hpp"
#include "map_outputs.hpp"
#include "run_info.hpp"

namespace activemap::app {

// bench's config (run.json "config", --config): found by ADL from pipeline::write_fields.
template <class V>
void visit_fields(BenchOptions& o, V& v) {
  v("scenes", o.scenes);
  v("strategies", o.strategies);
  v("seeds", o.seeds);
  v("jobs", o.jobs);
  v("noise", o.noise);
  v.nested("exploration", o.exploration);
}

namespace {
struct Job {
  std::string scene;  // file stem
  std::filesystem::path file;
  std::string strategy;
  int seed = 1;
  std::filesystem::path dir;
  int status = -1;
  double child_s = 0.0;  // wall
  double cpu_s = 0.0;    // user + system CPU of the child
};

struct Row {
  bool ok = false;
  double iou3d = 0, iou2d = 0, cde_cm = 0, yae_deg = 0, path_m = 0, views = 0, wall_s = 0;
  int missed = 0;
  std::vector<std::tuple<std::string, double, double>> objects;  // name, 3D IoU, 2D IoU
};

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
ExploreOptions job_options(const BenchOptions& o, const Job& j) {
  ExploreOptions e;
  e.scene = j.file;
  e.exploration = o.exploration;
  e.exploration.strategy = j.strategy;
  e.exploration.seed = static_cast<uint64_t>(j.seed);
  e.exploration.follow_leads = o.exploration.follow_leads && j.strategy == "object";
  e.noise = o.noise;
  e.noise_seed = static_cast<uint64_t>(j.seed);
  e.out = j.dir;
  return e;
}

// Forks a worker that runs the job's exploration in-process (run_explore) with its output
// in the job's log.txt, as `activemap -q explore --config RUN/run.json` would.
pid_t spawn(const BenchOptions& o, const Job& j) {
  std::filesystem::create_directories(j.dir);
  const ExploreOptions e = job_options(o, j);
  // The explore command that repeats the run: its run.json holds its whole config.
  const std::vector<std::string> argv{"activemap", "-q",  "explore", "--config", (j.dir / "run.json").string(),
                                      "--out",     j.dir.string()};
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

Row read_row(const Job& j) {
  Row r;
  if (j.status != 0) return r;
  try {
    std::ifstream rf(j.dir / "run.json");
    const auto run = nlohmann::json::parse(rf);
    const auto& res = run.at("results");
    r.iou3d = res.at("iou3d");
    r.iou2d = res.at("iou2d");
    r.cde_cm = res.at("cde_cm");
    r.yae_deg = res.at("yae_deg");
    r.path_m = res.at("path_m");
    r.views = res.at("views");
    r.wall_s = res.at("wall_s");
    r.missed = static_cast<int>(res.value("missed", 0.0));
    std::ifstream mf(j.dir / "metrics.json");
    const auto m = nlohmann::json::parse(mf);
    for (const auto& o : m.at("objects"))
      r.objects.emplace_back(o.at("name").get<std::string>(), o.at("iou3d").get<double>(), o.at("iou2d").get<double>());
    r.ok = true;
  } catch (const std::exception& e) {
    spdlog::warn("{}: unreadable results: {}", j.dir.string(), e.what());
  }
  return r;
}

struct Mean {
  double iou3d = 0, iou2d = 0, cde_cm = 0, yae_deg = 0, path_m = 0, views = 0, wall_s = 0;
  int n = 0, failed = 0;
  void add(const Row& r) {
    if (!r.ok) {
      ++failed;
      return;
    }
    iou3d += r.iou3d, iou2d += r.iou2d, cde_cm += r.cde_cm, yae_deg += r.yae_deg, path_m += r.path_m,
        views += r.views, wall_s += r.wall_s;
    ++n;
  }
  Mean done() const {
    Mean m = *this;
    if (n == 0) return m;
    const double k = 1.0 / n;
    m.iou3d *= k, m.iou2d *= k, m.cde_cm *= k, m.yae_deg *= k, m.path_m *= k, m.views *= k, m.wall_s *= k;
    return m;
  }
};

std::string md_row(const std::string& a, const std::string& b, const Mean& m) {
  char buf[320];
  std::snprintf(buf, sizeof buf, "| %s | %s | %.3f | %.3f | %.2f | %.2f | %.2f | %.1f | %.1f | %d%s |\n", a.c_str(),
                b.c_str(), m.iou3d, m.iou2d, m.cde_cm, m.yae_deg, m.path_m, m.views, m.wall_s, m.n,
                m.failed ? (" (" + std::to_string(m.failed) + " failed)").c_str() : "");
  return buf;
}

// Per-object 3D and 2D IoU of one scene, mean over seeds, one bar per strategy.
void write_iou_bars(const std::filesystem::path& file, const std::string& scene,
                    const std::vector<std::string>& strategies,
                    const std::map<std::string, std::map<std::string, std::pair<double, double>>>& per_strategy,
                    const std::vector<std::string>& objects) {
  const int n_obj = static_cast<int>(objects.size()), n_s = static_cast<int>(strategies.size());
  const int group = std::max(1, n_s) * 12 + 14, L = 50, T = 40, panel_h = 220, B = 90;
  const int W = L + n_obj * group + 20, H = T + 2 * panel_h + 40 + B + 16;
  cv::Mat img(H, std::max(W, 420), CV_8UC3, cv::Scalar(255, 255, 255));
  const cv::Scalar colours[] = {{120, 120, 120}, {60, 160, 230}, {60, 170, 60}, {200, 80, 30}, {160, 60, 160}};
  for (int panel = 0; panel < 2; ++panel) {
    const int y0 = T + panel * (panel_h + 40);
    cv::line(img, {L, y0 + panel_h}, {W - 10, y0 + panel_h}, cv::Scalar(0, 0, 0), 1);
    cv::line(img, {L, y0}, {L, y0 + panel_h}, cv::Scalar(0, 0, 0), 1);
    for (int g = 0; g <= 4; ++g) {
      const int y = y0 + panel_h - panel_h * g / 4;
      cv::line(img, {L - 4, y}, {L, y}, cv::Scalar(0, 0, 0), 1);
      char buf[16];
      std::snprintf(buf, sizeof buf, "%.2f", g / 4.0);
      cv::putText(img, buf, {8, y + 4}, cv::FONT_HERSHEY_SIMPLEX, 0.35, cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
    }
    cv::putText(img, panel == 0 ? "3D IoU" : "2D IoU", {L + 5, y0 - 6}, cv::FONT_HERSHEY_SIMPLEX, 0.45,
                cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
    for (int i = 0; i < n_obj; ++i) {
      for (int s = 0; s < n_s; ++s) {
        const auto& m = per_strategy.at(strategies[s]);
        const auto it = m.find(objects[i]);
        const double v = it == m.end() ? 0.0 : (panel == 0 ? it->second.first : it->second.second);
        const int x = L + 8 + i * group + s * 12;
        cv::rectangle(img, {x, y0 + panel_h - static_cast<int>(v * panel_h)}, {x + 10, y0 + panel_h},
                      colours[s % 5], cv::FILLED);
      }
      if (panel == 1) {
        // Object names, rotated: drawn on a strip and rotated by 90 deg.
        cv::Mat strip(14, B - 10, CV_8UC3, cv::Scalar(255, 255, 255));
        cv::putText(strip, objects[i], {2, 11}, cv::FONT_HERSHEY_SIMPLEX, 0.35, cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
        cv::Mat rot;
        cv::rotate(strip, rot, cv::ROTATE_90_COUNTERCLOCKWISE);
        const int x = L + 8 + i * group;
        const cv::Rect roi(x, y0 + panel_h + 4, rot.cols, rot.rows);
        if (roi.x + roi.width <= img.cols && roi.y + roi.height <= img.rows) rot.copyTo(img(roi));
      }
    }
  }
  int lx = L + 70;
  for (int s = 0; s < n_s; ++s) {
    cv::rectangle(img, {lx, 10}, {lx + 10, 20}, colours[s % 5], cv::FILLED);
    cv::putText(img, strategies[s], {lx + 14, 20}, cv::FONT_HERSHEY_SIMPLEX, 0.4, cv::Scalar(0, 0, 0), 1,
                cv::LINE_AA);
    lx += 90;
  }
  cv::putText(img, scene + ": per-object IoU (mean over seeds)", {10, img.rows - 6}, cv::FONT_HERSHEY_SIMPLEX, 0.4,
              cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
  write_png_atomic(file, img);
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
  std::vector<Job> jobs;
  for (const auto& f : scenes)
    for (const auto& s : strategies)
      for (int seed = 1; seed <= o.seeds; ++seed) {
        Job j;
        j.scene = f.stem().string();
        j.file = f;
        j.strategy = s;
        j.seed = seed;
        j.dir = o.out / "runs" / (j.scene + "_" + s + "_s" + std::to_string(seed));
        jobs.push_back(j);
      }
  std::string why;
  if (!o.exploration.validate(&why)) {
    std::fprintf(stderr, "activemap bench: %s\n", why.c_str());
    return kExitBadInput;
  }
  std::filesystem::create_directories(o.out);
  std::fprintf(stderr, "bench: %zu runs (%zu scenes x %zu strategies x %d seeds), %d at a time\n", jobs.size(),
               scenes.size(), strategies.size(), o.seeds, o.jobs);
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
    Job& j = jobs[it->second.first];
    j.status = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
    j.child_s = seconds_since(it->second.second);
    j.cpu_s = static_cast<double>(ru.ru_utime.tv_sec + ru.ru_stime.tv_sec) +
              1e-6 * static_cast<double>(ru.ru_utime.tv_usec + ru.ru_stime.tv_usec);
    running.erase(it);
    ++finished;
    std::fprintf(stderr, "[%zu/%zu] %s %s seed %d: %s (%.1f s, %.1f s CPU)\n", finished, jobs.size(),
                 j.scene.c_str(), j.strategy.c_str(), j.seed,
                 j.status == 0 ? "ok" : ("exit " + std::to_string(j.status)).c_str(), j.child_s, j.cpu_s);
  }

  // table.csv
  std::string csv = "scene,strategy,seed,iou3d,iou2d,cde_cm,yae_deg,path_m,views,wall_s,missed,status,cpu_s\n";
  std::map<std::string, std::map<std::string, Mean>> per_scene;  // scene -> strategy
  std::map<std::string, Mean> per_strategy;
  std::vector<Row> rows;
  double cpu_total = 0.0;
  for (const auto& j : jobs) {
    const Row r = read_row(j);
    rows.push_back(r);
    char buf[320];
    std::snprintf(buf, sizeof buf, "%s,%s,%d,%.4f,%.4f,%.3f,%.3f,%.3f,%.0f,%.2f,%d,%s,%.2f\n", j.scene.c_str(),
                  j.strategy.c_str(), j.seed, r.iou3d, r.iou2d, r.cde_cm, r.yae_deg, r.path_m, r.views, r.wall_s,
                  r.missed, r.ok ? "ok" : "failed", j.cpu_s);
    cpu_total += j.cpu_s;
    csv += buf;
    per_scene[j.scene][j.strategy].add(r);
  }
  slam::io::write_file_atomic(o.out / "table.csv", csv);

  // table.md: per scene, then the mean over scenes (of the per-scene means) per strategy.
  std::string md = "# Exploration bench\n\n" + std::to_string(scenes.size()) + " scenes x " +
                   std::to_string(strategies.size()) + " strategies x " + std::to_string(o.seeds) +
                   " seeds, " + std::to_string(o.exploration.steps) +
                   " NBV steps after the four init views; tracked poses, sensor and detector noise on" +
                   (o.exploration.follow_leads ? "; the object strategy follows leads (--leads)" : "") + ". "
                   "Each cell: mean over the seeds.\n\n";
  const std::string head =
      "| scene | strategy | 3D IoU | 2D IoU | CDE (cm) | YAE (deg) | path (m) | views | wall (s) | runs |\n"
      "|---|---|---|---|---|---|---|---|---|---|\n";
  md += head;
  std::map<std::string, Mean> sum;
  for (const auto& [scene, by] : per_scene)
    for (const auto& s : strategies) {
      const Mean m = by.at(s).done();
      md += md_row(scene, s, m);
      if (m.n > 0) {
        Row r;
        r.ok = true;
        r.iou3d = m.iou3d, r.iou2d = m.iou2d, r.cde_cm = m.cde_cm, r.yae_deg = m.yae_deg, r.path_m = m.path_m,
        r.views = m.views, r.wall_s = m.wall_s;
        sum[s].add(r);
      } else {
        sum[s].add(Row{});
      }
    }
  md += "\n## Mean over the scenes\n\n" + head;
  for (const auto& s : strategies) md += md_row("mean", s, sum[s].done());
  auto has = [&](const std::string& s) { return std::find(strategies.begin(), strategies.end(), s) != strategies.end(); };
  if (has("object")) {
    const Mean ob = sum["object"].done();
    md += "\n";
    for (const char* other : {"coverage", "random", "init"}) {
      if (!has(other)) continue;
      const Mean m = sum[other].done();
      char buf[256];
      std::snprintf(buf, sizeof buf, "object vs %s: %+.1f points of 3D IoU, %+.1f of 2D IoU, %+.2f cm CDE\n\n",
                    other, 100 * (ob.iou3d - m.iou3d), 100 * (ob.iou2d - m.iou2d), ob.cde_cm - m.cde_cm);
      md += buf;
    }
    md += "(The paper: object-driven +8.9 and +15.5 points of 3D IoU over coverage and random.)\n";
  }

  // The per-object IoU bars of scene 4 (else the scene with the most objects).
  std::string bar_scene;
  size_t most = 0;
  for (size_t i = 0; i < jobs.size(); ++i) {
    if (!rows[i].ok) continue;
    if (jobs[i].scene == "scene4") {
      bar_scene = "scene4";
      break;
    }
    if (rows[i].objects.size() > most) most = rows[i].objects.size(), bar_scene = jobs[i].scene;
  }
  if (!bar_scene.empty()) {
    std::map<std::string, std::map<std::string, std::pair<double, double>>> bars;
    std::map<std::string, std::map<std::string, int>> counts;
    std::vector<std::string> objects;
    for (size_t i = 0; i < jobs.size(); ++i) {
      if (jobs[i].scene != bar_scene || !rows[i].ok) continue;
      for (const auto& [name, i3, i2] : rows[i].objects) {
        if (std::find(objects.begin(), objects.end(), name) == objects.end()) objects.push_back(name);
        auto& b = bars[jobs[i].strategy][name];
        b.first += i3;
        b.second += i2;
        ++counts[jobs[i].strategy][name];
      }
    }
    for (auto& [s, m] : bars)
      for (auto& [n, v] : m) {
        const double k = 1.0 / counts[s][n];
        v.first *= k;
        v.second *= k;
      }
    for (const auto& s : strategies) bars[s];
    const std::string png = "iou_" + bar_scene + ".png";
    write_iou_bars(o.out / png, bar_scene, strategies, bars, objects);
    md += "\n![per-object IoU, " + bar_scene + "](" + png + ")\n";
  }
  RunInfo info;
  info.command = "bench";
  info.seed = "1.." + std::to_string(o.seeds);
  info.config = bench_config_json(o);
  info.wall_s = seconds_since(t0);
  int failed = 0;
  for (const auto& j : jobs) failed += j.status != 0;
  info.results = {{"runs", static_cast<double>(jobs.size())}, {"failed", static_cast<double>(failed)},
                  {"children_cpu_s", cpu_total}};
  md += "\nBench wall time " + std::to_string(static_cast<int>(info.wall_s)) + " s with " + std::to_string(o.jobs) +
        " jobs; the runs took " + std::to_string(static_cast<int>(cpu_total)) + " s of CPU in all.\n";
  slam::io::write_file_atomic(o.out / "table.md", md);
  write_run_info(o.out, info);
  std::printf("%s", md.c_str());
  std::printf("wrote %s/{table.csv, table.md, run.json, runs/}; %zu runs, %d failed, %.1f s\n", o.out.c_str(),
              jobs.size(), failed, info.wall_s);
  return failed ? kExitFailure : kExitOk;
}

}  // namespace activemap::app
