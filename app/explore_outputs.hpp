#pragma once
// The files of an exploration run besides the map's (docs/formats.md): views.json, the
// top-view plot (true vs estimated footprints, camera path, views), the entropy-per-step
// plot and report.md.
#include <filesystem>
#include <string>

#include "activemap/hw/sim/scene.hpp"
#include "activemap/slam/eval/object_metrics.hpp"
#include "activemap/pipeline/exploration_session.hpp"

namespace activemap::app {

using pipeline::ExploreResult;
using pipeline::ExploreView;

std::string views_json(const ExploreResult& r, const std::string& strategy);
void write_top_view_png(const std::filesystem::path& file, const hw::sim::Scene& scene, const ExploreResult& r,
                        const std::string& title);
void write_entropy_png(const std::filesystem::path& file, const ExploreResult& r, const std::string& title);
std::string explore_report_markdown(const hw::sim::Scene& scene, const ExploreResult& r, const std::string& strategy,
                                    const slam::eval::SceneObjectMetrics& m, double wall_s);

}  // namespace activemap::app
