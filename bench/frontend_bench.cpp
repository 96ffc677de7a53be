// Front-end benchmarks: lexing+parsing throughput (MB/s) over every model and assertion file of
// the corpus, and the time to check the whole corpus (every project folder, as `robochart check`
// does). Targets (issue 2): >= 50 MB/s parsing; the whole corpus checked in < 0.5 s.
#include <benchmark/benchmark.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "sema/driver.h"
#include "syntax/parser.h"

namespace fs = std::filesystem;

namespace {

fs::path corpus() { return fs::path(RC_CORPUS_DIR); }

// Model files to parse: the corpus when present, else the project's own examples.
std::vector<fs::path> modelFiles() {
  std::vector<fs::path> out;
  fs::path root = fs::is_directory(corpus()) ? corpus() : fs::path(RC_SOURCE_DIR) / "examples";
  for (auto it = fs::recursive_directory_iterator(root); it != fs::recursive_directory_iterator(); ++it) {
    if (it->is_directory() && it->path().filename() == "csp-gen") { it.disable_recursion_pending(); continue; }
    auto ext = it->path().extension();
    if (it->is_regular_file() && (ext == ".rct" || ext == ".assertions")) out.push_back(it->path());
  }
  std::sort(out.begin(), out.end());
  return out;
}

// The project folders `robochart check` would be run on: each folder holding model files
// directly, skipping robosim (RoboSim halves) — the same grouping as the corpus tests.
std::vector<std::string> projectFolders() {
  std::set<std::string> dirs;
  for (auto& f : modelFiles()) dirs.insert(f.parent_path().string());
  return {dirs.begin(), dirs.end()};
}

void BM_LexParse(benchmark::State& state) {
  rc::SourceManager sm;
  std::vector<rc::FileId> ids;
  size_t bytes = 0;
  for (auto& f : modelFiles()) {
    std::string err;
    rc::FileId id = sm.addFile(f.string(), &err);
    if (id == rc::kNoFile) continue;
    ids.push_back(id);
    bytes += sm.text(id).size();
  }
  for (auto _ : state) {
    for (auto id : ids) {
      rc::DiagnosticEngine diags;
      auto file = rc::parseFile(sm, id, diags);
      benchmark::DoNotOptimize(file);
    }
  }
  state.SetBytesProcessed(static_cast<int64_t>(bytes) * state.iterations());
  state.counters["files"] = static_cast<double>(ids.size());
}
BENCHMARK(BM_LexParse)->Unit(benchmark::kMillisecond);

void BM_CheckWholeCorpus(benchmark::State& state) {
  auto folders = projectFolders();
  for (auto _ : state) {
    for (auto& d : folders) {
      auto p = rc::sema::checkPaths({d});
      benchmark::DoNotOptimize(p);
    }
  }
  state.counters["projects"] = static_cast<double>(folders.size());
}
BENCHMARK(BM_CheckWholeCorpus)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
