// Scene states compared within tolerances (see statecompare.h).
#include "session/compare/statecompare.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "app/files/image.h"

namespace {

std::string number(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3g", v);
  return text;
}

std::string windowText(const StateHeader& h) { return sizeText(h.width, h.height); }
std::string pickedText(const StateHeader& h) { return h.picked.empty() ? "none" : h.picked; }

StateHeader headerOf(const SceneState& s) { return {s.width, s.height, s.eye, s.picked}; }

std::string toleranceText(const StateTolerance& t) {
  return number(t.translation) + " units and " + number(t.angleDegrees) + " degrees";
}

void checkSameScene(const SceneState& a, const SceneState& b, const std::string& aName, const std::string& bName) {
  const size_t n = std::min(a.nodes.size(), b.nodes.size());
  for (size_t i = 0; i < n; ++i) {
    if (a.nodes[i].name != b.nodes[i].name || a.nodes[i].parent != b.nodes[i].parent)
      throw StatesNotComparable("different scenes: node " + std::to_string(i) + " is '" + a.nodes[i].name +
                                "' (parent '" + a.nodes[i].parent + "') in " + aName + " but '" + b.nodes[i].name +
                                "' (parent '" + b.nodes[i].parent + "') in " + bName);
  }
  if (a.nodes.size() != b.nodes.size())
    throw StatesNotComparable("different scenes: " + aName + " has " + std::to_string(a.nodes.size()) + " nodes, " +
                              bName + " has " + std::to_string(b.nodes.size()));
}

}  // namespace

StateComparison compareStates(const SceneState& expected, const SceneState& seen, const StateTolerance& tolerance,
                              const std::string& expectedName, const std::string& seenName) {
  checkSameScene(expected, seen, expectedName, seenName);
  StateComparison c;
  c.tolerance = tolerance;
  c.expected = headerOf(expected);
  c.seen = headerOf(seen);
  const auto within = [&](const RbtDifference& d) {
    return d.distance <= tolerance.translation && d.angleDegrees <= tolerance.angleDegrees;
  };
  for (size_t i = 0; i < expected.nodes.size(); ++i) {
    NodeComparison n;
    n.name = expected.nodes[i].name;
    n.rbt = rbtDifference(expected.nodes[i].rbt, seen.nodes[i].rbt);
    n.world = rbtDifference(expected.nodes[i].world, seen.nodes[i].world);
    n.within = within(n.rbt) && within(n.world);
    c.nodesOff += n.within ? 0 : 1;
    c.nodes.push_back(n);
  }
  c.sameWindow = expected.width == seen.width && expected.height == seen.height;
  c.sameEye = expected.eye == seen.eye;
  c.samePicked = expected.picked == seen.picked;
  return c;
}

std::string stateSummaryLine(const StateComparison& c) {
  std::ostringstream line;
  const std::string nodes = std::to_string(c.nodes.size());
  if (c.same()) {
    line << "same: " << nodes << " nodes within " << toleranceText(c.tolerance) << ", window " << windowText(c.expected)
         << ", eye " << c.expected.eye << ", picked " << pickedText(c.expected);
    return line.str();
  }
  line << "different: " << c.nodesOff << " of " << nodes << " nodes beyond " << number(c.tolerance.translation)
       << " units or " << number(c.tolerance.angleDegrees) << " degrees";
  if (!c.sameWindow) line << ", window " << windowText(c.expected) << " vs " << windowText(c.seen);
  if (!c.sameEye) line << ", eye " << c.expected.eye << " vs " << c.seen.eye;
  if (!c.samePicked) line << ", picked " << pickedText(c.expected) << " vs " << pickedText(c.seen);
  return line.str();
}

std::string stateDifferences(const StateComparison& c) {
  const int kListed = 3;
  std::vector<std::string> parts;
  if (c.nodesOff > 0) {
    std::ostringstream nodes;
    nodes << c.nodesOff << " of " << c.nodes.size() << " nodes off: ";
    int listed = 0;
    for (const NodeComparison& n : c.nodes) {
      if (n.within || listed == kListed) continue;
      nodes << (listed++ ? ", " : "") << n.name << " (rbt " << number(n.rbt.distance) << " units, "
            << number(n.rbt.angleDegrees) << " degrees; world " << number(n.world.distance) << " units, "
            << number(n.world.angleDegrees) << " degrees)";
    }
    if (c.nodesOff > kListed) nodes << ", ...";
    parts.push_back(nodes.str());
  }
  if (!c.sameWindow) parts.push_back("window " + windowText(c.seen) + " (expected " + windowText(c.expected) + ")");
  if (!c.sameEye) parts.push_back("eye " + c.seen.eye + " (expected " + c.expected.eye + ")");
  if (!c.samePicked) parts.push_back("picked " + pickedText(c.seen) + " (expected " + pickedText(c.expected) + ")");
  std::string text;
  for (const std::string& part : parts) text += (text.empty() ? "" : "; ") + part;
  return text;
}

std::string stateTable(const StateComparison& c) {
  size_t width = 4;
  for (const NodeComparison& n : c.nodes) width = std::max(width, n.name.size());
  std::ostringstream out;
  char row[512];
  std::snprintf(row, sizeof row, "%-*s  %10s  %10s  %10s  %10s  %s\n", static_cast<int>(width), "node", "rbt dist",
                "rbt deg", "world dist", "world deg", "verdict");
  out << row;
  for (const NodeComparison& n : c.nodes) {
    std::snprintf(row, sizeof row, "%-*s  %10.3g  %10.3g  %10.3g  %10.3g  %s\n", static_cast<int>(width),
                  n.name.c_str(), n.rbt.distance, n.rbt.angleDegrees, n.world.distance, n.world.angleDegrees,
                  n.within ? "same" : "DIFFERENT");
    out << row;
  }
  const auto line = [&](const char* what, const std::string& a, const std::string& b, bool same) {
    std::snprintf(row, sizeof row, "%-*s  expected %s, seen %s: %s\n", static_cast<int>(width), what, a.c_str(),
                  b.c_str(), same ? "same" : "DIFFERENT");
    out << row;
  };
  line("window", windowText(c.expected), windowText(c.seen), c.sameWindow);
  line("eye", c.expected.eye, c.seen.eye, c.sameEye);
  line("picked", pickedText(c.expected), pickedText(c.seen), c.samePicked);
  return out.str();
}
