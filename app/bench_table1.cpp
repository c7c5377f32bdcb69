// The bench's Table-1 section (bench_table1.hpp).
#include "bench_table1.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "activemap/slam/eval/paired_difference.hpp"
#include "line_plot.hpp"

namespace activemap::app {

namespace {
std::vector<pipeline::ObjectHistoryRow> read_history_csv(const std::filesystem::path& file) {
  std::vector<pipeline::ObjectHistoryRow> rows;
  std::ifstream f(file);
  std::string line;
  if (!std::getline(f, line)) return rows;  // the header
  while (std::getline(f, line)) {
    std::vector<std::string> c;
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, ',')) c.push_back(cell);
    if (c.size() != 7) continue;
    try {
      pipeline::ObjectHistoryRow r;
      r.step = std::stoi(c[0]);
      r.view = std::stoi(c[1]);
      r.object = c[2];
      r.class_name = c[3];
      r.keyframes = std::stoi(c[4]);
      r.iou3d = std::stod(c[5]);
      r.iou2d = std::stod(c[6]);
      rows.push_back(r);
    } catch (const std::exception&) {
      spdlog::warn("{}: a row that is not numbers: {}", file.string(), line);
    }
  }
  return rows;
}

std::string fmt(const char* f, double v) {
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  char buf[64];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}

std::string percent(int k, int n) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%d of %d (%.1f %%)", k, n, n > 0 ? 100.0 * k / n : 0.0);
  return buf;
}

struct Mean1 {
  double iou3d = 0, iou2d = 0, cde_cm = 0, yae_deg = 0, path_m = 0, views = 0;
  int n = 0, failed = 0, objects = 0, degraded = 0;
};
}  // namespace

void read_table1_extras(const std::filesystem::path& dir, Table1Run* run) {
  try {
    std::ifstream mf(dir / "metrics.json");
    if (mf) {
      const auto m = nlohmann::json::parse(mf);
      if (m.contains("degraded_objects"))
        for (const auto& d : m.at("degraded_objects"))
          run->degraded_objects.push_back({d.at("name").get<std::string>(), d.at("best_iou3d").get<double>(),
                                           d.at("final_iou3d").get<double>(), d.value("best_view", 0)});
    }
  } catch (const std::exception& e) {
    spdlog::warn("{}: unreadable degraded objects: {}", dir.string(), e.what());
  }
  if (std::filesystem::exists(dir / "object_history.csv")) run->history = read_history_csv(dir / "object_history.csv");
}

std::string bench_set_name(const std::filesystem::path& scenes) {
  std::filesystem::path p = scenes.lexically_normal();
  if (p.has_filename() && p.extension() == ".yaml") p = p.parent_path();
  if (!p.has_filename()) p = p.parent_path();  // "folder/"
  const std::string name = p.filename().string();
  return name.empty() ? "scenes" : name;
}

std::string write_bench_table1(const std::filesystem::path& out, const std::string& set,
                               const std::vector<Table1Run>& runs, const std::vector<std::string>& strategies) {
  auto has = [&](const std::string& s) { return std::find(strategies.begin(), strategies.end(), s) != strategies.end(); };
  std::map<std::string, Mean1> mean;
  for (const auto& r : runs) {
    Mean1& m = mean[r.strategy];
    if (!r.ok) {
      ++m.failed;
      continue;
    }
    m.iou3d += r.iou3d, m.iou2d += r.iou2d, m.cde_cm += r.cde_cm, m.yae_deg += r.yae_deg, m.path_m += r.path_m,
        m.views += r.views;
    m.objects += r.objects, m.degraded += r.degraded;
    ++m.n;
  }
  for (auto& [s, m] : mean)
    if (m.n > 0) {
      const double k = 1.0 / m.n;
      m.iou3d *= k, m.iou2d *= k, m.cde_cm *= k, m.yae_deg *= k, m.path_m *= k, m.views *= k;
    }
  std::string md = "## Table 1: " + set + "\n\n";
  md += "Each row: the mean over the strategy's scene x seed runs (failed runs left out); degraded: true objects "
        "whose final 3D IoU is more than 0.05 below their best after any view, over all its runs' true objects.\n\n";
  md += "| strategy | 3D IoU | 2D IoU | CDE (cm) | YAE (deg) | path (m) | views | degraded | runs |\n"
        "|---|---|---|---|---|---|---|---|---|\n";
  char buf[512];
  int all_objects = 0, all_degraded = 0;
  for (const auto& s : strategies) {
    const Mean1& m = mean[s];
    all_objects += m.objects, all_degraded += m.degraded;
    std::snprintf(buf, sizeof buf, "| %s | %.3f | %.3f | %.3f | %.2f | %.2f | %.1f | %s | %d%s |\n", s.c_str(),
                  m.iou3d, m.iou2d, m.cde_cm, m.yae_deg, m.path_m, m.views, percent(m.degraded, m.objects).c_str(),
                  m.n, m.failed ? (" (" + std::to_string(m.failed) + " failed)").c_str() : "");
    md += buf;
  }

  // Paired statistics over the scene x seed runs both strategies finished.
  std::map<std::string, std::map<std::pair<std::string, int>, const Table1Run*>> by;
  std::vector<std::pair<std::string, int>> keys;
  for (const auto& r : runs) {
    if (!r.ok) continue;
    const auto key = std::make_pair(r.scene, r.seed);
    by[r.strategy][key] = &r;
    if (std::find(keys.begin(), keys.end(), key) == keys.end()) keys.push_back(key);
  }
  const std::pair<const char*, const char*> pairs[] = {
      {"object", "coverage"}, {"object", "random"}, {"object", "init"}, {"coverage", "random"}};
  std::string paired;
  std::map<std::string, slam::eval::PairedDifference> iou_pairs;
  for (const auto& [a, b] : pairs) {
    if (!has(a) || !has(b)) continue;
    std::vector<double> ia, ib, ca, cb;
    for (const auto& k : keys) {
      const auto ra = by[a].find(k), rb = by[b].find(k);
      if (ra == by[a].end() || rb == by[b].end()) continue;
      ia.push_back(100.0 * ra->second->iou3d), ib.push_back(100.0 * rb->second->iou3d);
      ca.push_back(ra->second->cde_cm), cb.push_back(rb->second->cde_cm);
    }
    const auto pi = slam::eval::paired_difference(ia, ib, true);
    const auto pc = slam::eval::paired_difference(ca, cb, false);
    iou_pairs[std::string(a) + "-" + b] = pi;
    std::snprintf(buf, sizeof buf, "| %s - %s | %d | %+.2f | %.2f | %s | %d of %d | %+.3f | %.3f | %s | %d of %d |\n", a,
                  b, pi.n, pi.mean, pi.se, fmt("%+.1f", pi.ratio).c_str(), pi.first_better, pi.n, pc.mean, pc.se,
                  fmt("%+.1f", pc.ratio).c_str(), pc.first_better, pc.n);
    paired += buf;
  }
  if (!paired.empty()) {
    md += "\nPaired over the scene x seed runs (first - second; se: the standard error of the mean difference, "
          "sd / sqrt(n); better: runs where the first has the higher 3D IoU, the lower CDE):\n\n"
          "| pair | runs | 3D IoU (points) | se | mean / se | first better | CDE (cm) | se | mean / se | first better |\n"
          "|---|---|---|---|---|---|---|---|---|---|\n" +
          paired;
  }

  // The acceptance on this set.
  if (has("object") && has("coverage") && has("random") && has("init")) {
    const double o = mean["object"].iou3d, c = mean["coverage"].iou3d, r = mean["random"].iou3d,
                 i = mean["init"].iou3d;
    const auto& oc = iou_pairs["object-coverage"];
    std::snprintf(buf, sizeof buf,
                  "\nAcceptance (issue 17): object > coverage > random and object > init on mean 3D IoU: %s "
                  "(%.3f, %.3f, %.3f; init %.3f); object - coverage >= 2 se: %s (%+.2f points, se %.2f); "
                  "degraded objects <= 5 %%: %s (%s).\n",
                  o > c && c > r && o > i ? "yes" : "no", o, c, r, i, oc.n >= 2 && oc.mean >= 2 * oc.se ? "yes" : "no",
                  oc.mean, oc.se, all_objects > 0 && all_degraded <= 0.05 * all_objects ? "yes" : "no",
                  percent(all_degraded, all_objects).c_str());
    md += buf;
  }

  // The degraded objects.
  md += "\nDegraded objects: " + percent(all_degraded, all_objects) + " over all strategies.\n";
  std::string list;
  for (const auto& r : runs)
    for (const auto& d : r.degraded_objects) {
      std::snprintf(buf, sizeof buf, "| %s | %d | %s | %s | %.3f (view %d) | %.3f |\n", r.scene.c_str(), r.seed,
                    r.strategy.c_str(), d.object.c_str(), d.best_iou3d, d.best_view, d.final_iou3d);
      list += buf;
    }
  if (!list.empty())
    md += "\n| scene | seed | strategy | object | best 3D IoU | final 3D IoU |\n|---|---|---|---|---|---|\n" + list;

  // The plots: per scene, one run's objects; the summary, per strategy.
  const std::string plot_strategy = has("object") ? "object" : (strategies.empty() ? "" : strategies.back());
  std::vector<std::string> scenes;
  for (const auto& r : runs)
    if (std::find(scenes.begin(), scenes.end(), r.scene) == scenes.end()) scenes.push_back(r.scene);
  std::string images;
  for (const auto& scene : scenes) {
    const Table1Run* pick = nullptr;
    for (const auto& r : runs)
      if (r.scene == scene && r.strategy == plot_strategy && r.ok && !r.history.empty() &&
          (!pick || r.seed < pick->seed))
        pick = &r;
    if (!pick) continue;
    std::vector<PlotSeries> series;
    std::map<std::string, size_t> index;
    for (const auto& h : pick->history) {
      auto [it, fresh] = index.try_emplace(h.object, series.size());
      if (fresh) series.push_back({h.object, {}});
      series[it->second].points.emplace_back(h.keyframes, h.iou3d);
    }
    const std::string png = "history_" + scene + ".png";
    write_line_plot_png(out / png, series, "keyframes that observed the object (at each view)", "3D IoU",
                        scene + " (" + plot_strategy + ", seed " + std::to_string(pick->seed) + "): 3D IoU per object");
    images += "![" + scene + ": 3D IoU against keyframes](" + png + ") ";
  }
  constexpr int kMaxKeyframes = 30;  // the summary's last bin: 30 and more
  std::vector<PlotSeries> summary;
  for (const auto& s : strategies) {
    std::vector<double> sum(kMaxKeyframes + 1, 0.0);
    std::vector<int> count(kMaxKeyframes + 1, 0);
    for (const auto& r : runs)
      if (r.strategy == s && r.ok)
        for (const auto& h : r.history) {
          const int k = std::clamp(h.keyframes, 0, kMaxKeyframes);
          sum[k] += h.iou3d;
          ++count[k];
        }
    PlotSeries p{s, {}};
    for (int k = 0; k <= kMaxKeyframes; ++k)
      if (count[k] > 0) p.points.emplace_back(k, sum[k] / count[k]);
    if (!p.points.empty()) summary.push_back(p);
  }
  if (!summary.empty()) {
    write_line_plot_png(out / "history_summary.png", summary, "keyframes that observed the object (30: 30 or more)",
                        "mean 3D IoU", set + ": mean 3D IoU of the true objects after each view");
    images += "![" + set + ": mean 3D IoU against keyframes](history_summary.png)";
  }
  if (!images.empty()) md += "\n" + images + "\n";
  return md;
}

}  // namespace activemap::app
