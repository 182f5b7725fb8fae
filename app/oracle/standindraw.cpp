// The Drawer's stand-in (see standin.h), apart from the others: it alone needs GL.
#include "drawer.h"
#include "app/oracle/standin.h"

void standInDraw(SgTransformNode& world, const RigTForm& invEyeRbt, const ShaderState& curSS) {
  requireStandIn(StandIn::Drawing, "standInDraw");
  Drawer drawer(invEyeRbt, curSS);
  world.accept(drawer);
}
