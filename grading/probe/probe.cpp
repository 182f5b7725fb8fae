// asst4-probe: the API checks' program, built from the submission's files: builds probe_graph.h's
// graph with its scene graph, and for each line "SOURCE DEST OFFSET" of CALLS prints what
// getPathAccumRbt returns ("ok tx ty tz qw qx qy qz" or "error MESSAGE"); asst4-grade judges it.
#include <cstdio>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <sstream>

#include "grading/probe/probe_graph.h"
#include "scenegraph.h"

namespace {

// A shape with nothing to draw: visitors must step over shapes without being disturbed by them.
class ProbeShape : public SgShapeNode {
public:
  Matrix4 getAffineMatrix() const override { return Matrix4::makeScale(Cvec3(2, 3, 4)); }
  void draw(const ShaderState&) const override {}
};

std::map<std::string, std::shared_ptr<SgTransformNode>> buildGraph() {
  std::map<std::string, std::shared_ptr<SgTransformNode>> nodes;
  for (const ProbeNode& n : probeGraph()) {
    std::shared_ptr<SgTransformNode> node;
    if (n.parent.empty())
      node = std::make_shared<SgRootNode>(n.name);
    else
      node = std::make_shared<SgRbtNode>(n.name, n.rbt);
    if (n.shapeBefore) node->addChild(std::make_shared<ProbeShape>());
    if (!n.parent.empty()) nodes.at(n.parent)->addChild(node);
    nodes[n.name] = node;
  }
  return nodes;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3 || std::string(argv[1]) != "path-accum") {
    std::cerr << "usage: asst4-probe path-accum CALLS\n";
    return 2;
  }
  std::ifstream calls(argv[2]);
  if (!calls) {
    std::cerr << "asst4-probe: cannot read " << argv[2] << "\n";
    return 2;
  }
  const auto nodes = buildGraph();
  for (std::string line; std::getline(calls, line);) {
    std::istringstream in(line);
    std::string source, destination;
    int offset = 0;
    if (!(in >> source >> destination >> offset) || !nodes.count(source) || !nodes.count(destination)) {
      std::cerr << "asst4-probe: bad call '" << line << "'\n";
      return 2;
    }
    try {
      const RigTForm r = getPathAccumRbt(nodes.at(source), nodes.at(destination), offset);
      const Cvec3 t = r.getTranslation();
      const Quat q = r.getRotation();
      std::printf("ok %.17g %.17g %.17g %.17g %.17g %.17g %.17g\n", t[0], t[1], t[2], q[0], q[1], q[2], q[3]);
    } catch (const std::exception& e) {
      std::printf("error %s\n", e.what());
    }
    std::fflush(stdout);
  }
  return 0;
}
