// Where click-part clicks (see partpixel.h): the part's visible pixels, found by ray casting a grid
// over where its shapes can be drawn, and the middle of the largest patch of them.
#include "session/replay/partpixel.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

#include "app/app.h"
#include "app/graph/paths.h"
#include "app/oracle/pathproduct.h"
#include "app/oracle/raypick.h"

namespace {

constexpr int kMaxSamplesPerSide = 128;  // 16384 rays at most: a few tens of milliseconds

// The largest 4-connected group of `on` cells in an nx x ny grid (the first found, in reading
// order, among equals), and in it the cell farthest (city-block) from any cell outside it or the
// grid's edge; ties go to the cell nearest the group's centroid, then to the first in reading
// order. Returns the cell's index (j * nx + i), or -1 if no cell is on.
long middleOfLargestPatch(const std::vector<char>& on, size_t nx, size_t ny) {
  const size_t cells = nx * ny, none = cells;
  std::vector<size_t> patch(cells, none), queue, best;  // patch: the first cell of each cell's group
  for (size_t start = 0; start < cells; ++start) {
    if (!on[start] || patch[start] != none) continue;
    queue.assign(1, start);
    patch[start] = start;
    for (size_t q = 0; q < queue.size(); ++q) {
      const size_t k = queue[q], i = k % nx, j = k / nx;
      const size_t neighbours[4] = {i > 0 ? k - 1 : none, i + 1 < nx ? k + 1 : none, j > 0 ? k - nx : none,
                                    j + 1 < ny ? k + nx : none};
      for (const size_t n : neighbours) {
        if (n == none || !on[n] || patch[n] != none) continue;
        patch[n] = start;
        queue.push_back(n);
      }
    }
    if (queue.size() > best.size()) best = queue;
  }
  if (best.empty()) return -1;
  // City-block distance to the nearest cell outside the group (outside the grid counts), in two
  // passes: from the top left, then from the bottom right.
  const size_t group = best.front();
  std::vector<size_t> distance(cells, 0);
  for (const size_t k : best) distance[k] = cells;
  for (size_t k = 0; k < cells; ++k) {
    if (patch[k] != group) continue;
    const size_t left = k % nx > 0 ? distance[k - 1] : 0, up = k / nx > 0 ? distance[k - nx] : 0;
    distance[k] = std::min({distance[k], left + 1, up + 1});
  }
  for (size_t k = cells; k-- > 0;) {
    if (patch[k] != group) continue;
    const size_t right = k % nx + 1 < nx ? distance[k + 1] : 0, down = k / nx + 1 < ny ? distance[k + nx] : 0;
    distance[k] = std::min({distance[k], right + 1, down + 1});
  }
  // The centroid, times the group's size, so that the comparison stays in whole numbers.
  const long n = static_cast<long>(best.size());
  long sumI = 0, sumJ = 0;
  for (const size_t k : best) {
    sumI += static_cast<long>(k % nx);
    sumJ += static_cast<long>(k / nx);
  }
  const auto offCentre = [&](size_t k) {
    const long di = static_cast<long>(k % nx) * n - sumI, dj = static_cast<long>(k / nx) * n - sumJ;
    return di * di + dj * dj;
  };
  std::sort(best.begin(), best.end());  // reading order
  size_t chosen = best.front();
  for (const size_t k : best)
    if (distance[k] > distance[chosen] || (distance[k] == distance[chosen] && offCentre(k) < offCentre(chosen)))
      chosen = k;
  return static_cast<long>(chosen);
}

}  // namespace

PartPixel partWindowPixel(const App& app, const std::string& node) {
  const auto& world = app.scene().world;
  const auto target = findNodeByName(world, node);
  if (!target) throw std::runtime_error("click-part: the scene has no node called '" + node + "'");
  // The part: every shape drawn with NODE as its transform node, on every path to NODE.
  std::vector<SgPathVisit> part;
  for (SgPathVisit& visit : listPaths(world))
    if (visit.shape && visit.path.back() == target) part.push_back(std::move(visit));
  if (part.empty()) throw std::runtime_error("click-part: '" + node + "' has no shape directly under it");

  // Where the part can be drawn, in NDC: the bounds of its vertices in front of the eye. A shape
  // reaching behind the eye's plane can be drawn anywhere in the window.
  const RigTForm eye = pathProductRbt(findPath(world, app.eyeNode()));
  const Matrix4 projection = app.projection();
  bool inFront = false, unbounded = false;
  double lo[2] = {std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()};
  double hi[2] = {-lo[0], -lo[1]};
  for (const SgPathVisit& visit : part) {
    const auto* shape = dynamic_cast<const MyShapeNode*>(visit.shape.get());
    if (!shape) continue;  // no geometry: nothing drawn, nothing to click
    const Matrix4 toEye = rigTFormToMatrix(inv(eye) * pathProductRbt(visit.path)) * shape->getAffineMatrix();
    for (const auto& v : shape->getGeometry()->mesh().vertices) {
      const Cvec3 p = Cvec3(toEye * Cvec4(v.p[0], v.p[1], v.p[2], 1.0));
      if (!(p[2] < 0)) {
        unbounded = true;
        continue;
      }
      inFront = true;
      const Cvec4 clip = projection * Cvec4(p, 1.0);
      for (int a = 0; a < 2; ++a) {
        lo[a] = std::min(lo[a], clip[a] / clip[3]);
        hi[a] = std::max(hi[a], clip[a] / clip[3]);
      }
    }
  }
  if (!inFront) throw std::runtime_error("click-part: '" + node + "' is not in front of the eye");
  const int fbWidth = app.framebufferWidth(), fbHeight = app.framebufferHeight();
  const int winWidth = app.windowWidth(), winHeight = app.windowHeight();
  if (fbWidth < 1 || fbHeight < 1 || winWidth < 1 || winHeight < 1)
    throw std::runtime_error("click-part: the window is minimised");

  // The framebuffer pixels (GL: pixel i's centre at i, origin bottom-left) that bound the part,
  // then the window pixels that land on them (a pixel more each way, for the rounding between them).
  const int sizes[2] = {fbWidth, fbHeight};
  int glLo[2], glHi[2];
  for (int a = 0; a < 2; ++a) {
    const double pixelLo = unbounded ? 0 : std::floor((lo[a] + 1) * sizes[a] / 2 - 0.5);
    const double pixelHi = unbounded ? sizes[a] - 1 : std::ceil((hi[a] + 1) * sizes[a] / 2 - 0.5);
    glLo[a] = static_cast<int>(std::max(0.0, pixelLo));
    glHi[a] = static_cast<int>(std::min(sizes[a] - 1.0, pixelHi));
    if (!(pixelLo <= sizes[a] - 1 && pixelHi >= 0))
      throw std::runtime_error("click-part: '" + node + "' is drawn outside the window");
  }
  const double sx = static_cast<double>(fbWidth) / winWidth, sy = static_cast<double>(fbHeight) / winHeight;
  const int x0 = std::max(0, static_cast<int>(std::floor(glLo[0] / sx)) - 1);
  const int x1 = std::min(winWidth - 1, static_cast<int>(std::ceil((glHi[0] + 1) / sx)));
  const int y0 = std::max(0, static_cast<int>(std::floor((fbHeight - 1 - glHi[1]) / sy)) - 1);
  const int y1 = std::min(winHeight - 1, static_cast<int>(std::ceil((fbHeight - glLo[1]) / sy)));

  // The grid of samples, each ray cast through the framebuffer pixel a click there lands on.
  const int step = std::max(1, (std::max(x1 - x0, y1 - y0) + kMaxSamplesPerSide) / kMaxSamplesPerSide);
  const int nx = (x1 - x0) / step + 1, ny = (y1 - y0) / step + 1;
  const RayCaster caster(world, eye, projection, fbWidth, fbHeight);
  std::vector<char> onPart;
  onPart.reserve(static_cast<size_t>(nx) * static_cast<size_t>(ny));
  for (int j = 0; j < ny; ++j) {
    for (int i = 0; i < nx; ++i) {
      const Cvec2 p = app.toFramebuffer(x0 + i * step, y0 + j * step);
      const SgPathVisit* hit = caster.nearestShape(static_cast<int>(p[0]), static_cast<int>(p[1]));
      onPart.push_back(hit && hit->path.back() == target);
    }
  }
  const long chosen = middleOfLargestPatch(onPart, static_cast<size_t>(nx), static_cast<size_t>(ny));
  if (chosen < 0) {
    const std::string box = "(" + std::to_string(x0) + ", " + std::to_string(y0) + ") to (" + std::to_string(x1) +
                            ", " + std::to_string(y1) + ")";
    throw std::runtime_error(
        "click-part: no pixel of '" + node + "' is visible from the eye (" + app.eyeNode()->getName() +
        "): other shapes cover it wherever it is drawn (" +
        (step == 1 ? "every window pixel from " + box + " was tried)"
                   : "window pixels " + box + " were tried, every " + std::to_string(step) + " pixels each way)"));
  }
  PartPixel pixel;
  pixel.x = x0 + static_cast<int>(chosen % nx) * step;
  pixel.y = y0 + static_cast<int>(chosen / nx) * step;
  return pixel;
}
