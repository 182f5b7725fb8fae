// Where click-part clicks (see partpixel.h).
#include "replay/partpixel.h"

#include <cmath>
#include <stdexcept>

#include "app.h"
#include "graph/paths.h"
#include "oracle/pathproduct.h"

PartPixel partWindowPixel(const App& app, const std::string& node) {
  const auto& world = app.scene().world;
  const auto target = findNodeByName(world, node);
  if (!target) throw std::runtime_error("click-part: the scene has no node called '" + node + "'");
  std::shared_ptr<SgShapeNode> shape;
  for (int i = 0; i < target->getNumChildren() && !shape; ++i)
    shape = std::dynamic_pointer_cast<SgShapeNode>(target->getChild(i));
  if (!shape) throw std::runtime_error("click-part: '" + node + "' has no shape directly under it");
  const Cvec3 center = Cvec3(rigTFormToMatrix(pathProductRbt(findPath(world, target))) * shape->getAffineMatrix() *
                             Cvec4(0, 0, 0, 1));
  const RigTForm eye = pathProductRbt(findPath(world, app.eyeNode()));
  const Cvec3 inEye = Cvec3(inv(eye) * Cvec4(center, 1.0));
  if (!(inEye[2] < 0)) throw std::runtime_error("click-part: '" + node + "' is not in front of the eye");
  const int fbWidth = app.framebufferWidth(), fbHeight = app.framebufferHeight();
  if (fbWidth < 1 || fbHeight < 1 || app.windowWidth() < 1 || app.windowHeight() < 1)
    throw std::runtime_error("click-part: the window is minimised");
  // GL pixel coordinates (pixel i's centre at i), then the window pixel of that framebuffer pixel.
  const Cvec4 clip = app.projection() * Cvec4(inEye, 1.0);
  const double glX = (clip[0] / clip[3] + 1) * fbWidth / 2 - 0.5, glY = (clip[1] / clip[3] + 1) * fbHeight / 2 - 0.5;
  const double fx = std::floor(glX + 0.5), fyTop = fbHeight - 1 - std::floor(glY + 0.5);
  if (!(fx >= 0 && fx < fbWidth && fyTop >= 0 && fyTop < fbHeight))
    throw std::runtime_error("click-part: '" + node + "' is drawn outside the window");
  PartPixel p;
  p.x = static_cast<int>(std::floor(fx * app.windowWidth() / fbWidth));
  p.y = static_cast<int>(std::floor(fyTop * app.windowHeight() / fbHeight));
  return p;
}
