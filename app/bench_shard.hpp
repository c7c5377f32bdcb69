#pragma once
// The bench over many machines (docs/explore.md, "The bench on many machines"):
// `bench --shard K/N` runs only the runs i of the full run list (bench_run_list) with
// i mod N = K - 1 and writes the shard manifest shard-K-of-N.json beside its runs/;
// `bench-merge` (run_bench_merge, commands.hpp) checks the manifests and builds the tables.
#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

#include "bench_table.hpp"
#include "commands.hpp"

namespace activemap::app {

struct BenchShard {
  int k = 1;  // this shard, 1..n
  int n = 1;  // the number of shards
};

// "K/N" with 1 <= K <= N. False, with the reason in why, for anything else ("0/2", "3/2",
// "1/0", "x", "1/2/3", " 1/2").
bool parse_bench_shard(const std::string& text, BenchShard* shard, std::string* why);

// Whether run `index` of the full run list is this shard's: index mod n == k - 1. Depends
// on nothing but the config (the run list's order) and K/N.
inline bool shard_owns(const BenchShard& s, size_t index) {
  return index % static_cast<size_t>(s.n) == static_cast<size_t>(s.k - 1);
}

// shard-K-of-N.json
std::string shard_manifest_name(const BenchShard& s);

// Writes (atomically) out/shard-K-of-N.json: the bench's config (read back by --config),
// the scene files and strategies of the run list, its size, and every run the shard owns
// with whether it finished, its status and times (docs/formats.md, "Bench shard manifest").
void write_shard_manifest(const std::filesystem::path& out, const BenchShard& shard, const BenchOptions& o,
                          const std::vector<std::filesystem::path>& scene_files,
                          const std::vector<std::string>& strategies, size_t total_runs,
                          const std::vector<BenchRun>& owned);

}  // namespace activemap::app
