// Judging a check's raw outputs (state JSON, PNG, probe lines) against its expectations, outside
// the program that produced them. Only the harness's own code runs here.
#pragma once

#include <string>
#include <vector>

#include "app/files/image.h"
#include "grading/grader/checkfile.h"

// A student's solution may compute the same frames in another order than the reference: the
// grader's tolerances are looser than asst4-compare's defaults (session/compare/), which it uses.
constexpr double kGradingTranslationTolerance = 1e-3;  // world units
constexpr double kGradingAngleTolerance = 0.05;        // degrees
constexpr double kGradingImageFraction = 0.002;        // of the frame's pixels
constexpr int kGradingChannelThreshold = 24;           // of 255: smaller differences are rounding

// A node of a failed state expectation, and how far its RBT is from the reference's.
struct NodeOff {
  std::string name;
  double units = 0, degrees = 0;  // the translation's distance (world units) and the rotation's angle
};

struct Failure {
  int line = 0;
  std::string expectation, expected, seen;
  std::vector<NodeOff> nodesOff;  // state: the nodes beyond the tolerance, in the reference's order
  double fraction = -1;           // image: the fraction of the pixels that differ (-1: not compared)
  Image comparison;               // image: expected | seen | difference, side by side (0 x 0: none)
  std::string picture;            // the report-relative PNG the grader wrote comparison to, or ""
};

// Judges expectation e from the run's output file `output` (in the run's folder) and, for state
// and image expectations, the reference's file `reference`. Returns false and fills `failure`
// when it is not met (a missing or unreadable output is not met).
bool judgeScriptExpectation(const Expectation& e, const std::string& output, const std::string& reference,
                            Failure& failure);

// Judges the probe's output lines (one per accum expectation, in order).
std::vector<Failure> judgeProbe(const Check& check, const std::vector<std::string>& outputLines);
