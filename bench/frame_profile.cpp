// asst4-frame-profile: the benchmark's two frames (the Drawer's, BenchScene::frameGraph, and the
// same GL calls from the flat arrays, frameFlat) on their own, for a profiler: after warm-up frames
// of both it draws --frames frames of the one asked for, with callgrind's collection switched on
// around them only (run it under `valgrind --tool=callgrind --collect-atstart=no`; outside valgrind
// the switch does nothing), and prints the calling thread's CPU time and the wall time per frame.
//
//   asst4-frame-profile graph|flat|pair [--robots=1000] [--frames=20] [--size=512]
//
// pair draws the two in turns (graph first, then flat, --frames times) and prints both.
#if __has_include(<valgrind/callgrind.h>)
#include <valgrind/callgrind.h>
#else
#define CALLGRIND_TOGGLE_COLLECT  // no valgrind headers: nothing to switch
#endif

#include <time.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include "bench_fixture.h"

namespace {

double threadCpuSeconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + static_cast<double>(t.tv_nsec) * 1e-9;
}

double wallSeconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

struct Times {
  double cpu = 0, wall = 0;
};

template <typename Frame>
void timed(Times& times, Frame&& frame) {
  const double cpu = threadCpuSeconds(), wall = wallSeconds();
  CALLGRIND_TOGGLE_COLLECT;
  frame();
  CALLGRIND_TOGGLE_COLLECT;
  times.cpu += threadCpuSeconds() - cpu;
  times.wall += wallSeconds() - wall;
}

int intOption(const char* arg, const char* name, int fallback) {
  const size_t n = std::strlen(name);
  return std::strncmp(arg, name, n) == 0 ? std::atoi(arg + n) : fallback;
}

}  // namespace

int main(int argc, char** argv) {
  std::string which = "pair";
  int robots = 1000, frames = 20, size = kBenchSize;
  for (int i = 1; i < argc; ++i) {
    const char* a = argv[i];
    if (a[0] != '-') {
      which = a;
      continue;
    }
    robots = intOption(a, "--robots=", robots);
    frames = intOption(a, "--frames=", frames);
    size = intOption(a, "--size=", size);
  }
  if ((which != "graph" && which != "flat" && which != "pair") || robots < 1 || frames < 1 || size < 1) {
    std::fprintf(stderr, "usage: asst4-frame-profile graph|flat|pair [--robots=N] [--frames=K] [--size=S]\n");
    return 2;
  }
  BenchWorld world(size);
  BenchScene& s = world.scene(robots);
  for (int i = 0; i < 3; ++i) {  // llvmpipe compiles its draw code on first use
    s.frameGraph();
    s.frameFlat();
  }
  Times graph, flat;
  for (int i = 0; i < frames; ++i) {
    if (which != "flat") timed(graph, [&s] { s.frameGraph(); });
    if (which != "graph") timed(flat, [&s] { s.frameFlat(); });
  }
  if (which != "flat")
    std::printf("graph: CPU %.3f ms/frame (calling thread), wall %.3f ms/frame\n", 1e3 * graph.cpu / frames,
                1e3 * graph.wall / frames);
  if (which != "graph")
    std::printf("flat:  CPU %.3f ms/frame (calling thread), wall %.3f ms/frame\n", 1e3 * flat.cpu / frames,
                1e3 * flat.wall / frames);
  if (which == "pair")
    std::printf("graph / flat: CPU %.4f, wall %.4f (%d robots, %d frames each, %dx%d)\n", graph.cpu / flat.cpu,
                graph.wall / flat.wall, robots, frames, size, size);
  return 0;
}
