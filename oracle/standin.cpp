// The stand-ins (see standin.h): the oracles' answers, and the process's one set of parts stood in.
#include "oracle/standin.h"

#include <sstream>
#include <stdexcept>

#include "drawer.h"
#include "graph/paths.h"
#include "oracle/pathproduct.h"

namespace {

unsigned g_standIns = 0;  // StandIn bits; set once by the runner, before any App

void require(StandIn part, const char* name) {
  if (!standingIn(part))
    throw std::logic_error(std::string(name) +
                           " is the grader's stand-in for another part of the assignment: it answers only in a "
                           "check of another part, not in the student's own code");
}

}  // namespace

bool standingIn(StandIn part) { return (g_standIns & static_cast<unsigned>(part)) != 0; }

RigTForm standInEyeRbt(const std::shared_ptr<SgTransformNode>& world, const std::shared_ptr<SgTransformNode>& eye) {
  require(StandIn::Eye, "standInEyeRbt");
  return pathProductRbt(findPath(world, eye));
}

void standInDraw(SgTransformNode& world, const RigTForm& invEyeRbt, const ShaderState& curSS) {
  require(StandIn::Drawing, "standInDraw");
  Drawer drawer(invEyeRbt, curSS);
  world.accept(drawer);
}

RigTForm standInPathAccumRbt(const std::shared_ptr<SgTransformNode>& source,
                             const std::shared_ptr<SgTransformNode>& destination, int offsetFromDestination) {
  require(StandIn::Accumulator, "standInPathAccumRbt");
  return pathProductRbt(findPath(source, destination), offsetFromDestination);
}

void setStandIns(const std::string& list) {
  unsigned parts = 0;
  std::istringstream in(list);
  for (std::string name; std::getline(in, name, ',');) {
    if (name == "eye") parts |= static_cast<unsigned>(StandIn::Eye);
    else if (name == "view") parts |= static_cast<unsigned>(StandIn::View);
    else if (name == "draw") parts |= static_cast<unsigned>(StandIn::Drawing);
    else if (name == "accumulator") parts |= static_cast<unsigned>(StandIn::Accumulator);
    else if (!name.empty())
      throw std::invalid_argument("unknown stand-in '" + name + "' (eye, view, draw, accumulator)");
  }
  g_standIns = parts;
}
