// Counting operator new, RSS and scene-graph memory (see memory.h). Replacing the global operator
// new/delete is allowed once per program; only the bench program links this file.
#include "app/crowd.h"
#include "app/graph/paths.h"
#include "memory.h"

#include <malloc.h>

#include <atomic>
#include <cstdlib>
#include <fstream>
#include <new>
#include <string>

#include "app/scene.h"

namespace {
std::atomic<long> gLiveBytes{0};  // atomic: Mesa's and LLVM's threads allocate too
// Only measureSceneMemory counts: elsewhere the two atomic operations and the usable-size look-up
// of every allocation would be timed too (a pick allocates one map node per shape), which the
// app's own operator new does not pay.
std::atomic<bool> gCounting{false};

void* countedAlloc(std::size_t size) {
  void* p = std::malloc(size == 0 ? 1 : size);
  if (!p) throw std::bad_alloc();
  if (gCounting.load(std::memory_order_relaxed))
    gLiveBytes.fetch_add(static_cast<long>(malloc_usable_size(p)), std::memory_order_relaxed);
  return p;
}

void countedFree(void* p) noexcept {
  if (!p) return;
  if (gCounting.load(std::memory_order_relaxed))
    gLiveBytes.fetch_sub(static_cast<long>(malloc_usable_size(p)), std::memory_order_relaxed);
  std::free(p);
}
}  // namespace

void* operator new(std::size_t size) { return countedAlloc(size); }
void* operator new[](std::size_t size) { return countedAlloc(size); }
void operator delete(void* p) noexcept { countedFree(p); }
void operator delete[](void* p) noexcept { countedFree(p); }
void operator delete(void* p, std::size_t) noexcept { countedFree(p); }
void operator delete[](void* p, std::size_t) noexcept { countedFree(p); }

long liveHeapBytes() { return gLiveBytes.load(std::memory_order_relaxed); }

long residentBytes() {
  std::ifstream status("/proc/self/status");
  std::string line;
  while (std::getline(status, line))
    if (line.compare(0, 6, "VmRSS:") == 0) return std::stol(line.substr(6)) * 1024;  // "VmRSS:  1234 kB"
  return 0;
}

void releaseFreeMemory() { malloc_trim(0); }

SceneMemory measureSceneMemory(int robots) {
  SceneMemory m;
  m.robots = robots;
  releaseFreeMemory();
  const long heapBefore = liveHeapBytes(), rssBefore = residentBytes();
  {
    gCounting = true;
    const Scene scene = makeCrowdScene(robots);
    gCounting = false;
    m.heapBytes = liveHeapBytes() - heapBefore;
    m.residentBytes = residentBytes() - rssBefore;
    m.nodes = listPaths(scene.world).size();  // after measuring: listPaths allocates too
  }
  return m;
}
