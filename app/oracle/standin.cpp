// The stand-ins (see standin.h): the oracles' answers, and the process's one set of parts stood in.
// The Drawer's is in standindraw.cpp, so that a program that draws nothing links no GL for them.
#include "app/oracle/standin.h"

#include <sstream>
#include <stdexcept>

#include "app/graph/paths.h"
#include "app/oracle/pathproduct.h"

namespace {

unsigned g_standIns = 0;  // StandIn bits; set once by the runner, before any App

}  // namespace

void requireStandIn(StandIn part, const char* name) {
  if (!standingIn(part))
    throw std::logic_error(std::string(name) +
                           " is the grader's stand-in for another part of the assignment: it answers only in a "
                           "check of another part, not in the student's own code");
}

bool standingIn(StandIn part) { return (g_standIns & static_cast<unsigned>(part)) != 0; }

RigTForm standInEyeRbt(const std::shared_ptr<SgTransformNode>& world, const std::shared_ptr<SgTransformNode>& eye) {
  requireStandIn(StandIn::Eye, "standInEyeRbt");
  return pathProductRbt(findPath(world, eye));
}

RigTForm standInPathAccumRbt(const std::shared_ptr<SgTransformNode>& source,
                             const std::shared_ptr<SgTransformNode>& destination, int offsetFromDestination) {
  requireStandIn(StandIn::Accumulator, "standInPathAccumRbt");
  return pathProductRbt(findPath(source, destination), offsetFromDestination);
}

void setStandIns(const std::string& list) {
  unsigned parts = 0;
  std::istringstream in(list);
  for (std::string name; std::getline(in, name, ',');) {
    if (name == "eye")
      parts |= static_cast<unsigned>(StandIn::Eye);
    else if (name == "view")
      parts |= static_cast<unsigned>(StandIn::View);
    else if (name == "draw")
      parts |= static_cast<unsigned>(StandIn::Drawing);
    else if (name == "accumulator")
      parts |= static_cast<unsigned>(StandIn::Accumulator);
    else if (!name.empty())
      throw std::invalid_argument("unknown stand-in '" + name + "' (eye, view, draw, accumulator)");
  }
  g_standIns = parts;
}
