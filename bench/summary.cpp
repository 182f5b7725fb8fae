// The reporter and the summary tables (see summary.h).
#include "summary.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

void SummaryReporter::ReportRuns(const std::vector<Run>& runs) {
  ConsoleReporter::ReportRuns(runs);
  for (const Run& run : runs) {
    if (run.error_occurred || run.iterations <= 0) continue;
    const bool single = run.run_type == Run::RT_Iteration && run.repetitions <= 1;
    const bool aggregate = run.run_type == Run::RT_Aggregate;
    Timing& timing = timings[run.run_name.function_name];
    if (single || (aggregate && run.aggregate_name == "min")) {
      const double iterations = static_cast<double>(run.iterations);
      timing.real = run.real_accumulated_time / iterations;
      timing.cpu = run.cpu_accumulated_time / iterations;
    }
    if (single || (aggregate && run.aggregate_name == "median"))
      for (const auto& [name, counter] : run.counters) timing.counters[name] = counter.value;
  }
}

double fastest(const std::vector<double>& values) {
  return values.empty() ? 0.0 : *std::min_element(values.begin(), values.end());
}

namespace {

const double kMissing = std::numeric_limits<double>::quiet_NaN();  // not measured (filtered out)

// A table cell: "-" for a value that was not measured.
std::string cell(double value, int decimals) {
  if (std::isnan(value)) return "-";
  char text[32];
  std::snprintf(text, sizeof text, "%.*f", decimals, value);
  return text;
}

double ratio(double a, double b) { return b > 0 ? a / b : kMissing; }

// Bytes per node beyond the one-robot scene: heap, and RSS when it grew by at least 1 MB (below
// that, page granularity and the allocator's caching hide it).
std::string memoryCells(const SceneMemory& m, const SceneMemory& one) {
  const double nodes = static_cast<double>(m.nodes) - static_cast<double>(one.nodes);
  const long rss = m.residentBytes - one.residentBytes;
  return cell(static_cast<double>(m.heapBytes - one.heapBytes) / nodes, 0) + " | " +
         (rss < (1L << 20) ? std::string("-") : cell(static_cast<double>(rss) / nodes, 0));
}

}  // namespace

void printTables(const std::map<std::string, Timing>& timings, const std::map<int, SceneCounts>& counts,
                 const std::vector<int>& crowds, const std::vector<int>& sizes,
                 const std::map<int, SceneMemory>& memory) {
  auto real = [&timings](const std::string& name) {  // what a user waits for, GL threads included
    const auto found = timings.find(name);
    return found == timings.end() ? kMissing : found->second.real;
  };
  auto cpu = [&timings](const std::string& name) {  // the traversals: one thread, no GL
    const auto found = timings.find(name);
    return found == timings.end() ? kMissing : found->second.cpu;
  };
  const SceneMemory& one = memory.at(1);
  const int size = kBenchSize, largest = crowds.back();

  std::printf("\n### Traversal: every shape's MVM, no GL (CPU ns per node), and memory per node\n\n");
  std::printf(
      "| scene | nodes | visit only | graph | flat | chains | graph / flat | graph / chains "
      "| heap B/node | RSS B/node |\n|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n");
  for (int r : crowds) {
    const double nodes = static_cast<double>(counts.at(r).nodes);
    const std::string s = sceneName(r);
    const double v = cpu("traverse_visit_only/" + s) * 1e9 / nodes, g = cpu("traverse_graph/" + s) * 1e9 / nodes;
    const double f = cpu("traverse_flat/" + s) * 1e9 / nodes, c = cpu("traverse_chains/" + s) * 1e9 / nodes;
    std::printf("| %s | %.0f | %s | %s | %s | %s | %s | %s | %s |\n", s.c_str(), nodes, cell(v, 1).c_str(),
                cell(g, 1).c_str(), cell(f, 1).c_str(), cell(c, 1).c_str(), cell(ratio(g, f), 2).c_str(),
                cell(ratio(g, c), 2).c_str(), memoryCells(memory.at(r), one).c_str());
  }
  for (const auto& [robots, m] : memory)  // larger crowds, measured for memory only
    if (robots > largest) std::printf("| %d | %zu | | | | | | | %s |\n", robots, m.nodes, memoryCells(m, one).c_str());

  auto pairRatio = [&timings](int r, int windowSize) {  // Drawer / flat, timed in turns (frame_pair)
    const auto found = timings.find(benchKey("frame_pair", r, windowSize));
    if (found == timings.end() || !found->second.counters.count("drawer_over_flat")) return kMissing;
    return found->second.counters.at("drawer_over_flat");
  };
  std::printf("\n### Frame (glFinish included), %dx%d\n\n", size, size);
  std::printf(
      "| scene | Drawer ms | flat GL calls ms | Drawer / flat (in turns) | Drawer us/shape |\n"
      "|---|---:|---:|---:|---:|\n");
  for (int r : crowds) {
    const double g = real(benchKey("frame_graph", r, size)), f = real(benchKey("frame_flat", r, size));
    std::printf("| %s | %s | %s | %s | %s |\n", sceneName(r).c_str(), cell(g * 1e3, 2).c_str(),
                cell(f * 1e3, 2).c_str(), cell(pairRatio(r, size), 3).c_str(),
                cell(g * 1e6 / static_cast<double>(counts.at(r).shapes), 2).c_str());
  }

  auto pickRow = [&](int r, int windowSize, const std::string& label) {
    const double frame = real(benchKey("frame_graph", r, windowSize));
    std::printf("| %s | %s |", label.c_str(), cell(frame * 1e3, 2).c_str());
    for (const PickVariant& v : kPickVariants) {
      const double pick = real(benchKey(v.name, r, windowSize));
      std::printf(" %s (%s) |", cell(pick * 1e3, 2).c_str(), cell(ratio(pick, frame), 2).c_str());
    }
    std::printf("\n");
  };
  const char* header =
      "| frame ms | no scissor | 1x1 scissor | cull | scissor + cull |\n|---|---:|---:|---:|---:|---:|\n";
  std::printf("\n### Pick: ms (and pick / frame), %dx%d\n\n| scene %s", size, size, header);
  for (int r : crowds) pickRow(r, size, sceneName(r));
  std::printf("\n### Pick vs window size, scene %s\n\n| window %s", sceneName(largest).c_str(), header);
  for (int s : sizes) pickRow(largest, s, std::to_string(s) + "x" + std::to_string(s));

  const std::string big = sceneName(largest);
  const double traversal = ratio(cpu("traverse_graph/" + big), cpu("traverse_flat/" + big));
  const double drawing = pairRatio(largest, size);
  const double picking =
      ratio(real(benchKey("pick_scissor_cull", largest, size)), real(benchKey("frame_graph", largest, size)));
  auto line = [](const char* what, double value, int decimals, double target) {
    const char* verdict = std::isnan(value) ? "-" : value <= target ? "met" : "not met";
    std::printf("- %s: %s (target <= %.2f: %s)\n", what, cell(value, decimals).c_str(), target, verdict);
  };
  std::printf("\n### Targets, scene %s, %dx%d\n\n", big.c_str(), size, size);
  line("traversal graph / flat", traversal, 2, 1.3);
  line("frame Drawer / flat GL calls", drawing, 3, 1.05);
  line("pick (scissor + cull) / frame", picking, 3, 0.10);
}
