// Candidate views with and without the wrist reach prefilter (the same views; items =
// sampled poses): what skipping IK on provably unreachable samples saves.
#include <benchmark/benchmark.h>

#include <filesystem>

#include "activemap/hw/arm/candidate_views.hpp"

namespace {
using namespace activemap::hw::arm;

const ArmModel& model() {
  static const ArmModel m = ArmModel::load(std::filesystem::path(ACTIVEMAP_SOURCE_DIR) /
                                           "assets/robot/kinova_mico/urdf/m1n6s200_standalone.urdf");
  return m;
}

void candidate_views(benchmark::State& state, bool prefilter, bool random) {
  const ArmCollision collision(model());
  InverseKinematics ik(model());
  ViewSamplingOptions o;
  o.wrist_prefilter = prefilter;
  o.random = random;
  int64_t kept = 0, sampled = 0;
  for (auto _ : state) {
    CandidateStats stats;
    const auto views = sample_candidate_views(ik, collision, {0.35, 0.0, 0.05}, model().home(), o, &stats);
    benchmark::DoNotOptimize(views);
    kept += stats.kept;
    sampled += stats.sampled;
  }
  state.SetItemsProcessed(sampled);
  state.counters["kept"] = static_cast<double>(kept) / static_cast<double>(state.iterations());
}
}  // namespace

int main(int argc, char** argv) {
  benchmark::RegisterBenchmark("BM_CandidateViewsGrid/prefilter", candidate_views, true, false)->Unit(benchmark::kMillisecond);
  benchmark::RegisterBenchmark("BM_CandidateViewsGrid/ik_only", candidate_views, false, false)->Unit(benchmark::kMillisecond);
  benchmark::RegisterBenchmark("BM_CandidateViewsRandom/prefilter", candidate_views, true, true)->Unit(benchmark::kMillisecond);
  benchmark::RegisterBenchmark("BM_CandidateViewsRandom/ik_only", candidate_views, false, true)->Unit(benchmark::kMillisecond);
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
