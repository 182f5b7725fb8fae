// Judging a check's raw outputs (state JSON, PNG, probe lines) against its expectations, outside
// the program that produced them. Only the harness's own code runs here.
#pragma once

#include <string>
#include <vector>

#include "grading/checkfile.h"

// A student's solution may compute the same frames in another order than the reference: the
// grader's tolerances are looser than asst4-compare's defaults (compare/), which it uses.
constexpr double kGradingTranslationTolerance = 1e-3;  // world units
constexpr double kGradingAngleTolerance = 0.05;        // degrees
constexpr double kGradingImageFraction = 0.002;        // of the frame's pixels
constexpr int kGradingChannelThreshold = 24;           // of 255: smaller differences are rounding

struct Failure {
  int line = 0;
  std::string expectation, expected, seen;
};

// Judges expectation e from the run's output file `output` (in the run's folder) and, for state
// and image expectations, the reference's file `reference`. Returns false and fills `failure`
// when it is not met (a missing or unreadable output is not met).
bool judgeScriptExpectation(const Expectation& e, const std::string& output, const std::string& reference,
                            Failure& failure, std::string& failedImage);

// Judges the probe's output lines (one per accum expectation, in order).
std::vector<Failure> judgeProbe(const Check& check, const std::vector<std::string>& outputLines);
