// asst4-bench: what a traversal, a frame and a pick cost on OSMesa (llvmpipe), and how they grow
// with the crowd and the window; Google Benchmark times them, then the summary tables of
// bench/README.md are printed. Options (CLI11): --crowd=2,10,100,1000 (2 = the default scene),
// --sizes=256,512,1024 (window sizes for the pick sweep, on the largest crowd), plus Google
// Benchmark's own (--benchmark_filter, --benchmark_min_time, ...), passed on to it.
#include <benchmark/benchmark.h>

#include <CLI/CLI.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <fstream>
#include <iostream>
#include <map>
#include <string>
#include <thread>
#include <vector>

#include "bench_fixture.h"
#include "app/files/image.h"
#include "memory.h"
#include "session/options.h"
#include "summary.h"

namespace {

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
  std::vector<std::string> benchmarkFlags;  // Google Benchmark's, passed on to it
};

// Our --crowd and --sizes through CLI11; every other argument (Google Benchmark's --benchmark_*
// flags) is passed on, with defaults added for the flags it does not set. Returns -1 to go on, or
// the exit status: 0 after --help, 2 after saying what is wrong.
int parseArguments(int argc, char** argv, BenchArguments& a) {
  CLI::App cli{
      "asst4-bench: what a traversal, a frame and a pick cost on OSMesa, and how they grow (bench/README.md). "
      "Any Google Benchmark flag (--benchmark_filter=..., --benchmark_min_time=...) is passed on."};
  cli.allow_extras();
  cli.add_option("--crowd", a.crowds, "robot counts, comma-separated (2 = the default scene)")
      ->delimiter(',')
      ->check(CLI::Range(1, 5000))  // as asst4-headless --crowd
      ->capture_default_str();
  cli.add_option("--sizes", a.sizes, "window sizes of the pick sweep, on the largest crowd")
      ->delimiter(',')
      ->check(CLI::Range(1, 16384))  // as --size
      ->capture_default_str();
  if (const int status = parseCommandLine(cli, argc, argv, "asst4-bench"); status >= 0) return status;
  for (auto* list : {&a.crowds, &a.sizes}) {
    std::sort(list->begin(), list->end());
    list->erase(std::unique(list->begin(), list->end()), list->end());
  }
  a.benchmarkFlags = cli.remaining();
  // Defaults that keep `make bench` short (about a minute) and steady on a shared machine; the
  // same flags on the command line take precedence.
  const auto given = [&a](const char* flag) {
    return std::any_of(a.benchmarkFlags.begin(), a.benchmarkFlags.end(),
                       [flag](const std::string& arg) { return arg.find(flag) != std::string::npos; });
  };
  if (!given("--benchmark_min_time")) a.benchmarkFlags.push_back("--benchmark_min_time=0.1");
  if (!given("--benchmark_repetitions")) a.benchmarkFlags.push_back("--benchmark_repetitions=3");
  if (!given("aggregates_only")) a.benchmarkFlags.push_back("--benchmark_display_aggregates_only=true");
  if (!given("random_interleaving"))  // spreads load drift over all
    a.benchmarkFlags.push_back("--benchmark_enable_random_interleaving=true");
  return -1;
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
    std::printf("machine: %u threads, %s; GL: %s, %s; %s\n", std::thread::hardware_concurrency(), cpuModel().c_str(),
                world.context().renderer().c_str(), world.context().glVersion().c_str(), date);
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
  if (const int status = parseArguments(argc, argv, arguments); status >= 0) return status;
  std::vector<char*> benchmarkArgs{argv[0]};  // argv[0] and Google Benchmark's flags
  for (std::string& flag : arguments.benchmarkFlags) benchmarkArgs.push_back(flag.data());
  int benchArgc = static_cast<int>(benchmarkArgs.size());
  benchmark::Initialize(&benchArgc, benchmarkArgs.data());
  if (benchmark::ReportUnrecognizedArguments(benchArgc, benchmarkArgs.data())) return 2;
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
