// asst4-startup: what one headless run costs before its script does anything, split into the
// phases a batch run (asst4-headless --batch) pays once instead of once per script. Each phase is
// timed in a fresh child process (this program re-run with --once), since a second context or
// compile in one process is cheaper than a cold one. Prints one table row per phase (medians).
#include <GL/glew.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "app/app.h"
#include "app/files/image.h"
#include "front/headless/offscreen.h"
#include "support/test_process.h"  // spawnProcess, shared with the tests

namespace {

using Clock = std::chrono::steady_clock;

double msSince(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

// The phases of one cold start, in milliseconds.
struct Phases {
  double context = 0, shaders = 0, firstFrame = 0, secondFrame = 0, scene = 0, png = 0;
};

// One cold start in this process: context, scene, shaders, two frames, one PNG encode.
Phases measureOnce() {
  keepFreedMemoryForMesa();
  Phases p;
  auto start = Clock::now();
  auto context = std::make_unique<OffscreenContext>(512, 512, GlProfile::Core);
  p.context = msSince(start);
  std::ostringstream out;
  start = Clock::now();
  auto app = std::make_unique<App>(AppOptions{}, out);
  p.scene = msSince(start);
  start = Clock::now();
  app->initGL();
  glFinish();
  p.shaders = msSince(start);
  start = Clock::now();
  app->display();
  glFinish();
  p.firstFrame = msSince(start);
  start = Clock::now();
  app->display();
  glFinish();
  p.secondFrame = msSince(start);
  const Image frame = readFramebuffer(512, 512);
  char path[] = "/tmp/asst4-startup-XXXXXX";
  const int fd = mkstemp(path);
  if (fd >= 0) close(fd);
  start = Clock::now();
  writePngAtomic(path, frame);
  p.png = msSince(start);
  std::remove(path);
  app.reset();
  return p;
}

// Runs args (args[0] the program) as a child and waits; returns its wall time in ms, or -1 if it
// failed. stdout goes to stdoutPath, stderr nowhere.
double timeChild(const std::vector<std::string>& args, const std::string& stdoutPath = "/dev/null") {
  SpawnOptions options;
  options.stdoutPath = stdoutPath;
  options.stderrPath = "/dev/null";
  options.withoutDisplay = false;  // the environment as it is
  const auto start = Clock::now();
  try {
    const int status = waitForExit(spawnProcess(args[0], {args.begin() + 1, args.end()}, options));
    const double ms = msSince(start);
    return status == 0 ? ms : -1;
  } catch (const std::runtime_error&) {
    return -1;
  }
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0 : v[v.size() / 2];
}

void printRow(const char* phase, const std::vector<double>& values, const char* note) {
  std::printf("| %s | %.2f | %s |\n", phase, median(values), note);
}

}  // namespace

// asst4-startup HEADLESS [RUNS]: HEADLESS is the asst4-headless to time; RUNS (default 20) cold
// starts per phase. asst4-startup --once prints one start's phases (used by the parent).
int main(int argc, char** argv) {
  if (argc >= 2 && std::strcmp(argv[1], "--once") == 0) {
    const Phases p = measureOnce();
    std::printf("%.4f %.4f %.4f %.4f %.4f %.4f\n", p.context, p.scene, p.shaders, p.firstFrame, p.secondFrame, p.png);
    return 0;
  }
  if (argc < 2) {
    std::fprintf(stderr, "usage: asst4-startup PATH/TO/asst4-headless [RUNS]\n");
    return 2;
  }
  const std::string headless = argv[1];
  const int runs = argc >= 3 ? std::max(1, std::atoi(argv[2])) : 20;
  char self[4096] = {};
  const ssize_t n = readlink("/proc/self/exe", self, sizeof self - 1);
  if (n <= 0) return 1;

  std::vector<double> versionRun, emptyRun, context, scene, shaders, first, second, png;
  const std::string phasesPath = "/tmp/asst4-startup-phases-" + std::to_string(getpid());
  for (int i = 0; i < runs; ++i) {
    versionRun.push_back(timeChild({headless, "--version"}));
    emptyRun.push_back(timeChild({headless}));
    if (timeChild({self, "--once"}, phasesPath) < 0) return 1;
    FILE* f = std::fopen(phasesPath.c_str(), "r");
    Phases p;
    if (!f || std::fscanf(f, "%lf %lf %lf %lf %lf %lf", &p.context, &p.scene, &p.shaders, &p.firstFrame, &p.secondFrame,
                          &p.png) != 6)
      return 1;
    std::fclose(f);
    context.push_back(p.context);
    scene.push_back(p.scene);
    shaders.push_back(p.shaders);
    first.push_back(p.firstFrame);
    second.push_back(p.secondFrame);
    png.push_back(p.png);
  }
  std::remove(phasesPath.c_str());
  std::printf("median of %d cold starts, ms\n\n| phase | ms | what |\n|---|---:|---|\n", runs);
  printRow("process", versionRun, "`asst4-headless --version`: exec, loading the shared libraries (Mesa, LLVM), exit");
  printRow("context", context, "`OffscreenContext`: OSMesa context 512x512, glewInit");
  printRow("scene", scene, "`App`: the scene graph and meshes");
  printRow("shaders", shaders, "`App::initGL`: compile and link the three programs");
  printRow("first frame", first, "`display` + `glFinish`: llvmpipe compiles the draw state on first use");
  printRow("second frame", second, "the same again, for comparison");
  printRow("PNG", png, "encoding and writing one 512x512 screenshot");
  printRow("whole empty run", emptyRun, "`asst4-headless` with no script: all of the above but the PNG, plus exit");
  return 0;
}
