// Walking the scene graph by paths: given code beyond the course, for the app, the state dump, the
// pose files and the tests. A path (SgPath, scenegraph.h) names one of a node's places in a DAG.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "scenegraph.h"

// The first path (depth-first) from source down to destination; empty if there is none.
SgPath findPath(const std::shared_ptr<SgTransformNode>& source, const std::shared_ptr<SgTransformNode>& destination);

// The first transform node called name below (or at) root, or null.
std::shared_ptr<SgTransformNode> findNodeByName(const std::shared_ptr<SgTransformNode>& root, const std::string& name);

// Every transform node and every shape once per path, with the path's transform nodes: what the
// state dump, the ray-cast picker and the benchmarks walk over.
struct SgPathVisit {
  SgPath path;                         // transform nodes from the root to this node (inclusive)
  std::shared_ptr<SgShapeNode> shape;  // null for a transform node
};
std::vector<SgPathVisit> listPaths(const std::shared_ptr<SgTransformNode>& root);
