// The bench's results: a Google Benchmark reporter that keeps every timing, and the summary tables
// (Markdown, as in bench/README.md) printed from them at the end of the run.
#pragma once

#include <benchmark/benchmark.h>

#include <map>
#include <string>
#include <vector>

#include "bench_fixture.h"
#include "memory.h"

// Seconds per iteration: of the fastest repetition (the machine may be shared; the minimum is the
// run least disturbed by others), or of the only one.
struct Timing {
  double real = 0, cpu = 0;
  std::map<std::string, double> counters;  // the median over repetitions (ratios have no useful minimum)
};

// Prints as the console reporter does, and keeps each benchmark's timing by name.
class SummaryReporter : public benchmark::ConsoleReporter {
public:
  void ReportRuns(const std::vector<Run>& runs) override;
  std::map<std::string, Timing> timings;
};

// The statistic SummaryReporter looks for: ComputeStatistics("min", fastest).
double fastest(const std::vector<double>& values);

struct SceneCounts {
  size_t nodes = 0, shapes = 0;
};

// crowds sorted ascending, with their node counts; sizes of the window sweep (on the largest crowd);
// memory by robot count, including 1 (the baseline that the per-node figures are measured from).
void printTables(const std::map<std::string, Timing>& timings, const std::map<int, SceneCounts>& counts,
                 const std::vector<int>& crowds, const std::vector<int>& sizes,
                 const std::map<int, SceneMemory>& memory);
