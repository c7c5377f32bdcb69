// The bench's tables (bench_table.hpp): table.csv, table.md and the per-object IoU bars
// from the run folders, for `bench` and `bench-merge` alike.
#include "bench_table.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <opencv2/imgproc.hpp>
#include <tuple>

#include "activemap/slam/io/atomic_file.hpp"
#include "bench_table1.hpp"
#include "map_outputs.hpp"

namespace activemap::app {

namespace {
struct Row {
  bool ok = false;
  double iou3d = 0, iou2d = 0, cde_cm = 0, yae_deg = 0, path_m = 0, views = 0, wall_s = 0;
  int missed = 0;
  int true_objects = 0, degraded = 0;  // true objects; degraded during the run (0 for an older build's run)
  std::vector<std::tuple<std::string, double, double>> objects;  // name, 3D IoU, 2D IoU
};

Row read_row(const BenchRun& j) {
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
    r.true_objects = static_cast<int>(res.value("objects", 0.0));
    r.degraded = static_cast<int>(res.value("degraded", 0.0));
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

std::string bench_run_name(const BenchRun& r) { return r.scene + "_" + r.strategy + "_s" + std::to_string(r.seed); }

std::vector<BenchRun> bench_run_list(const std::vector<std::filesystem::path>& scene_files,
                                     const std::vector<std::string>& strategies, int seeds) {
  std::vector<BenchRun> runs;
  for (const auto& f : scene_files)
    for (const auto& s : strategies)
      for (int seed = 1; seed <= seeds; ++seed) {
        BenchRun r;
        r.scene = f.stem().string();
        r.file = f;
        r.strategy = s;
        r.seed = seed;
        r.index = runs.size();
        r.dir = std::filesystem::path("runs") / bench_run_name(r);
        runs.push_back(r);
      }
  return runs;
}

std::string write_bench_tables(const std::filesystem::path& out, const std::vector<BenchRun>& runs,
                               size_t n_scenes, const std::vector<std::string>& strategies, const BenchOptions& o,
                               const std::string& footer) {
  // table.csv
  std::string csv =
      "scene,strategy,seed,iou3d,iou2d,cde_cm,yae_deg,path_m,views,wall_s,missed,degraded,objects,status,cpu_s\n";
  std::map<std::string, std::map<std::string, Mean>> per_scene;  // scene -> strategy
  std::map<std::string, Mean> per_strategy;
  std::vector<Row> rows;
  for (const auto& j : runs) {
    const Row r = read_row(j);
    rows.push_back(r);
    char buf[320];
    std::snprintf(buf, sizeof buf, "%s,%s,%d,%.4f,%.4f,%.3f,%.3f,%.3f,%.0f,%.2f,%d,%d,%d,%s,%.2f\n", j.scene.c_str(),
                  j.strategy.c_str(), j.seed, r.iou3d, r.iou2d, r.cde_cm, r.yae_deg, r.path_m, r.views, r.wall_s,
                  r.missed, r.degraded, r.true_objects, r.ok ? "ok" : "failed", j.cpu_s);
    csv += buf;
    per_scene[j.scene][j.strategy].add(r);
  }
  slam::io::write_file_atomic(out / "table.csv", csv);

  // table.md: per scene, then the mean over scenes (of the per-scene means) per strategy.
  std::string md = "# Exploration bench\n\n" + std::to_string(n_scenes) + " scenes x " +
                   std::to_string(strategies.size()) + " strategies x " + std::to_string(o.seeds) +
                   " seeds, " + std::to_string(o.exploration.steps) +
                   " NBV steps after the four init views; tracked poses, sensor and detector noise on; detector " +
                   (o.detector_model.empty() ? std::string("each scene's model") : o.detector_model) +
                   (o.exploration.follow_leads ? "; the object strategy follows leads (--leads)" : "") +
                   (o.exploration.class_uncertainty ? "; it weighs class uncertainty (--class-uncertainty)" : "") + ". "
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
  for (size_t i = 0; i < runs.size(); ++i) {
    if (!rows[i].ok) continue;
    if (runs[i].scene == "scene4") {
      bar_scene = "scene4";
      break;
    }
    if (rows[i].objects.size() > most) most = rows[i].objects.size(), bar_scene = runs[i].scene;
  }
  if (!bar_scene.empty()) {
    std::map<std::string, std::map<std::string, std::pair<double, double>>> bars;
    std::map<std::string, std::map<std::string, int>> counts;
    std::vector<std::string> objects;
    for (size_t i = 0; i < runs.size(); ++i) {
      if (runs[i].scene != bar_scene || !rows[i].ok) continue;
      for (const auto& [name, i3, i2] : rows[i].objects) {
        if (std::find(objects.begin(), objects.end(), name) == objects.end()) objects.push_back(name);
        auto& b = bars[runs[i].strategy][name];
        b.first += i3;
        b.second += i2;
        ++counts[runs[i].strategy][name];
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
    write_iou_bars(out / png, bar_scene, strategies, bars, objects);
    md += "\n![per-object IoU, " + bar_scene + "](" + png + ")\n";
  }
  // The Table-1 section (bench_table1.hpp), also alone in table1.md.
  std::vector<Table1Run> t1;
  for (size_t i = 0; i < runs.size(); ++i) {
    Table1Run t;
    t.scene = runs[i].scene, t.strategy = runs[i].strategy, t.seed = runs[i].seed, t.ok = rows[i].ok;
    t.iou3d = rows[i].iou3d, t.iou2d = rows[i].iou2d, t.cde_cm = rows[i].cde_cm, t.yae_deg = rows[i].yae_deg,
    t.path_m = rows[i].path_m, t.views = rows[i].views, t.objects = rows[i].true_objects, t.degraded = rows[i].degraded;
    if (t.ok) read_table1_extras(runs[i].dir, &t);
    t1.push_back(std::move(t));
  }
  const std::string table1 = write_bench_table1(out, bench_set_name(o.scenes), t1, strategies);
  slam::io::write_file_atomic(out / "table1.md", table1);
  md += "\n" + table1;
  md += footer;
  slam::io::write_file_atomic(out / "table.md", md);
  return md;
}

}  // namespace activemap::app
