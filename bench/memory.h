// Memory measurements for the benchmarks: live heap bytes (operator new is replaced in the bench
// program to count them) and the process's resident set size from /proc/self/status.
#pragma once

#include <cstddef>

long liveHeapBytes();      // bytes allocated with operator new while measureSceneMemory counts (usable sizes)
long residentBytes();      // VmRSS; 0 if /proc/self/status cannot be read
void releaseFreeMemory();  // returns free heap pages to the system (glibc malloc_trim), before measuring RSS

// What a scene graph of `robots` robots costs: heap bytes and RSS growth while it exists.
struct SceneMemory {
  int robots = 0;
  size_t nodes = 0;    // transform and shape nodes
  long heapBytes = 0;  // the scene's operator-new bytes (graph, names, meshes on the CPU)
  long residentBytes = 0;
};
SceneMemory measureSceneMemory(int robots);  // needs no GL: meshes are uploaded only when drawn
