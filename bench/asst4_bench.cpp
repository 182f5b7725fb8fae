// asst4-bench: what a traversal, a frame and a pick cost on OSMesa (llvmpipe), and how they grow
// with the crowd and the window; Google Benchmark times them, then the summary tables of
// bench/README.md are printed. Options: --crowd=2,10,100,1000 (2 = the default scene),
// --sizes=256,512,1024 (window sizes for the pick sweep, on the largest crowd), plus Google
// Benchmark's own (--benchmark_filter, --benchmark_min_time, ...).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "bench_fixture.h"
#include "files/image.h"
#include "memory.h"
#include "summary.h"

namespace {

std::vector<int> parseList(const char* text) {
  std::vector<int> values;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) values.push_back(std::stoi(item));
  return values;
}

std::string cpuModel() {
  std::ifstream in("/proc/cpuinfo");
  std::string line;
  while (std::getline(in, line))
    if (line.compare(0, 10, "model name") == 0) return line.substr(line.find(':') + 2);
  return "unknown";
}

// ---------------------------------------------------------------- checks before timing

bool sameMatrices(const std::vector<Matrix4>& a, const std::vector<Matrix4>& b) {
  if (a.size() != b.size()) return false;
  for (size_t k = 0; k < a.size(); ++k)
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 4; ++j)
        if (a[k](i, j) != b[k](i, j)) return false;
  return true;
}

// The baselines must do the same work as the scene graph: bit-identical MVMs, pixel-identical
// frames, and the same pick for every ID-pass variant. Returns false (and says why) otherwise.
bool checkBaselines(BenchScene& s, int robots) {
  const std::string name = sceneName(robots);
  s.traverseGraph();
  const std::vector<Matrix4> graph = s.mvms;
  s.traverseFlat();
  const bool flatSame = sameMatrices(graph, s.mvms);
  s.traverseChains();
  if (!flatSame || !sameMatrices(graph, s.mvms)) {
    std::cerr << "asst4-bench: scene " << name << ": the flat MVMs differ from the visitor's\n";
    return false;
  }
  s.frameGraph();
  const Image drawer = readFramebuffer(kBenchSize, kBenchSize);
  s.frameFlat();
  if (readFramebuffer(kBenchSize, kBenchSize).rgb != drawer.rgb) {
    std::cerr << "asst4-bench: scene " << name << ": the flat frame differs from the Drawer's\n";
    return false;
  }
  const auto pixel = s.pickPixel();
  const PickResult reference = s.pick(pixel[0], pixel[1], {});
  for (const PickVariant& v : kPickVariants) {
    const PickResult r = s.pick(pixel[0], pixel[1], v.options);
    if (r.node != reference.node || r.path != reference.path) {
      std::cerr << "asst4-bench: scene " << name << ": " << v.name << " picks something else\n";
      return false;
    }
  }
  std::printf("check %-8s %6zu nodes: flat MVMs == visitor's, flat frame == Drawer's, pick at (%d, %d) = %s\n",
              name.c_str(), s.nodes, pixel[0], pixel[1], reference ? reference.node->getName().c_str() : "none");
  return true;
}

// ---------------------------------------------------------------- registration

void registerScene(BenchWorld& world, int robots) {
  auto add = [](const std::string& name, auto body) {
    benchmark::RegisterBenchmark(name.c_str(), body)->Unit(benchmark::kMicrosecond)->ComputeStatistics("min", fastest);
  };
  const std::string scene = sceneName(robots);
  add("traverse_visit_only/" + scene, [&world, robots](benchmark::State& state) {
    BenchScene& s = world.scene(robots);
    for (auto _ : state) benchmark::DoNotOptimize(countNodesWithVisitor(*s.app->scene().world));
  });
  add("traverse_graph/" + scene, [&world, robots](benchmark::State& state) {
    BenchScene& s = world.scene(robots);
    for (auto _ : state) {
      s.traverseGraph();
      benchmark::DoNotOptimize(s.mvms.data());
      benchmark::ClobberMemory();
    }
  });
  add("traverse_flat/" + scene, [&world, robots](benchmark::State& state) {
    BenchScene& s = world.scene(robots);
    for (auto _ : state) {
      s.traverseFlat();
      benchmark::DoNotOptimize(s.mvms.data());
      benchmark::ClobberMemory();
    }
  });
  add("traverse_chains/" + scene, [&world, robots](benchmark::State& state) {
    BenchScene& s = world.scene(robots);
    for (auto _ : state) {
      s.traverseChains();
      benchmark::DoNotOptimize(s.mvms.data());
      benchmark::ClobberMemory();
    }
  });
}

void registerFramesAndPicks(BenchWorld& world, int robots) {
  const int size = world.size();
  auto add = [](const std::string& name, auto body) {
    benchmark::RegisterBenchmark(name.c_str(), body)
        ->UseRealTime()  // llvmpipe rasterises in its own threads
        ->Unit(benchmark::kMillisecond)
        ->ComputeStatistics("min", fastest);
  };
  add(benchKey("frame_graph", robots, size), [&world, robots](benchmark::State& state) {
    BenchScene& s = world.scene(robots);
    for (auto _ : state) s.frameGraph();
  });
  if (size == kBenchSize) {
    add(benchKey("frame_flat", robots, size), [&world, robots](benchmark::State& state) {
      BenchScene& s = world.scene(robots);
      for (auto _ : state) s.frameFlat();
    });
    // Drawer and flat frames in turns, timed separately: whatever else the machine does slows both
    // alike, so their ratio holds steady when the separate timings above do not.
    add(benchKey("frame_pair", robots, size), [&world, robots](benchmark::State& state) {
      BenchScene& s = world.scene(robots);
      using Clock = std::chrono::steady_clock;
      Clock::duration drawer{}, flat{};
      bool drawerFirst = true;  // alternated, so that neither always runs after the other
      for (auto _ : state) {
        for (int i = 0; i < 2; ++i) {
          const bool drawerNow = (i == 0) == drawerFirst;
          const auto start = Clock::now();
          drawerNow ? s.frameGraph() : s.frameFlat();
          (drawerNow ? drawer : flat) += Clock::now() - start;
        }
        drawerFirst = !drawerFirst;
      }
      state.counters["drawer_over_flat"] = std::chrono::duration<double>(drawer) / std::chrono::duration<double>(flat);
    });
  }
  for (const PickVariant& v : kPickVariants)
    add(benchKey(v.name, robots, size), [&world, robots, options = v.options](benchmark::State& state) {
      BenchScene& s = world.scene(robots);
      const auto pixel = s.pickPixel();
      for (auto _ : state) benchmark::DoNotOptimize(s.pick(pixel[0], pixel[1], options));
    });
}

struct BenchArguments {
  std::vector<int> crowds{2, 10, 100, 1000}, sizes{256, 512, 1024};
  std::vector<char*> benchmarkArgs;  // argv[0] and Google Benchmark's flags
};

// Takes our --crowd= and --sizes= out of the command line and adds defaults for the Google
// Benchmark flags it does not set. Returns 0, or 2 after saying what is wrong.
int parseArguments(int argc, char** argv, BenchArguments& a) {
  a.benchmarkArgs = {argv[0]};
  // Defaults that keep `make bench` short (about a minute) and steady on a shared machine; the
  // same flags on the command line take precedence.
  static char minTime[] = "--benchmark_min_time=0.1", repetitions[] = "--benchmark_repetitions=3",
              aggregatesOnly[] = "--benchmark_display_aggregates_only=true",
              interleave[] = "--benchmark_enable_random_interleaving=true";  // spreads load drift over all
  bool hasMinTime = false, hasRepetitions = false, hasAggregates = false, hasInterleave = false;
  try {
    for (int i = 1; i < argc; ++i) {
      if (std::strncmp(argv[i], "--crowd=", 8) == 0) a.crowds = parseList(argv[i] + 8);
      else if (std::strncmp(argv[i], "--sizes=", 8) == 0) a.sizes = parseList(argv[i] + 8);
      else a.benchmarkArgs.push_back(argv[i]);
      hasMinTime = hasMinTime || std::strncmp(argv[i], "--benchmark_min_time", 20) == 0;
      hasRepetitions = hasRepetitions || std::strncmp(argv[i], "--benchmark_repetitions", 23) == 0;
      hasAggregates = hasAggregates || std::strstr(argv[i], "aggregates_only") != nullptr;
      hasInterleave = hasInterleave || std::strstr(argv[i], "random_interleaving") != nullptr;
    }
  } catch (const std::exception&) {
    std::cerr << "asst4-bench: --crowd and --sizes take comma-separated numbers, e.g. --crowd=2,10,100\n";
    return 2;
  }
  for (int r : a.crowds)
    if (r < 1) return std::cerr << "asst4-bench: crowd sizes must be >= 1\n", 2;
  for (int s : a.sizes)
    if (s < 1) return std::cerr << "asst4-bench: window sizes must be >= 1\n", 2;
  if (a.crowds.empty() || a.sizes.empty()) return std::cerr << "asst4-bench: --crowd or --sizes is empty\n", 2;
  for (auto* list : {&a.crowds, &a.sizes}) {
    std::sort(list->begin(), list->end());
    list->erase(std::unique(list->begin(), list->end()), list->end());
  }
  if (!hasMinTime) a.benchmarkArgs.push_back(minTime);
  if (!hasRepetitions) a.benchmarkArgs.push_back(repetitions);
  if (!hasAggregates) a.benchmarkArgs.push_back(aggregatesOnly);
  if (!hasInterleave) a.benchmarkArgs.push_back(interleave);
  return 0;
}

// Memory first, before GL exists, so that the RSS deltas are the scene graph's alone; then the
// timings at the main size, the window-size sweep, and the tables. Returns 0, or 1 if a baseline
// check fails; throws on other errors.
int runAll(std::vector<int> crowds, std::vector<int> sizes) {
  std::map<int, SceneMemory> memory;
  memory[1] = measureSceneMemory(1);
  for (int r : crowds) memory[r] = measureSceneMemory(r);
  memory[10 * crowds.back()] = measureSceneMemory(10 * crowds.back());  // is memory still linear?

  SummaryReporter reporter;
  std::map<int, SceneCounts> counts;
  {
    BenchWorld world(kBenchSize);
    char date[32];
    const std::time_t now = std::time(nullptr);
    std::strftime(date, sizeof date, "%Y-%m-%d", std::localtime(&now));
    std::printf("machine: %u threads, %s; GL: %s, %s; %s\n", std::thread::hardware_concurrency(),
                cpuModel().c_str(), world.context().renderer().c_str(), world.context().glVersion().c_str(), date);
    for (int r : crowds) {
      if (!checkBaselines(world.scene(r), r)) return 1;
      counts[r] = {world.scene(r).nodes, world.scene(r).shapes};
    }
    for (int r : crowds) registerScene(world, r);
    for (int r : crowds) registerFramesAndPicks(world, r);
    benchmark::RunSpecifiedBenchmarks(&reporter);
    benchmark::ClearRegisteredBenchmarks();
  }
  for (int size : sizes) {  // the window-size sweep, one context at a time
    if (size == kBenchSize) continue;
    BenchWorld world(size);
    registerFramesAndPicks(world, crowds.back());
    benchmark::RunSpecifiedBenchmarks(&reporter);
    benchmark::ClearRegisteredBenchmarks();
  }
  if (std::find(sizes.begin(), sizes.end(), kBenchSize) == sizes.end()) {
    sizes.push_back(kBenchSize);  // the sweep's table shows the main run's 512x512 row too
    std::sort(sizes.begin(), sizes.end());
  }
  printTables(reporter.timings, counts, crowds, sizes, memory);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  BenchArguments arguments;
  if (const int status = parseArguments(argc, argv, arguments); status != 0) return status;
  int benchArgc = static_cast<int>(arguments.benchmarkArgs.size());
  benchmark::Initialize(&benchArgc, arguments.benchmarkArgs.data());
  if (benchmark::ReportUnrecognizedArguments(benchArgc, arguments.benchmarkArgs.data())) return 2;
  int status = 0;
  try {
    status = runAll(arguments.crowds, arguments.sizes);
  } catch (const std::exception& e) {
    std::cerr << "asst4-bench: " << e.what() << '\n';
    return 1;
  }
  benchmark::Shutdown();
  return status;
}
