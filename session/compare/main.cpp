// asst4-compare: compares two state files (every node's RBT and world frame within tolerances, the
// window, the eye and the picked node) or two PNG frames (pixels beyond a per-channel threshold,
// with a diff image). Exit 0 same, 1 different, 2 bad input. Relies on statecompare.h and
// imagecompare.h, the same code scripts' `expect state` and `expect image` use.
#include <CLI/CLI.hpp>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <string>

#include "session/compare/imagecompare.h"
#include "session/compare/statecompare.h"
#include "session/options.h"
#include "session/statefile/statefile.h"

namespace {

constexpr int kSame = 0, kDifferent = 1, kBadInput = 2;

struct CompareOptions {
  std::string expected, seen;
  StateTolerance state;
  ImageTolerance image;
  std::string diff;  // where to write the diff image ("" = nowhere)
};

// A finite number in lo..hi (CLI::Range lets NaN through).
CLI::Validator finiteIn(double lo, double hi) {
  return CLI::Validator(
      [lo, hi](std::string& text) -> std::string {
        double value = 0;
        if (!CLI::detail::lexical_cast(text, value) || !std::isfinite(value) || value < lo || value > hi)
          return "expected a number in " + CLI::detail::to_string(lo) + ".." + CLI::detail::to_string(hi) + ", got '" +
                 text + "'";
        return "";
      },
      "");
}

// True if the file starts with PNG's 8-byte signature. Throws naming the path if it cannot be opened.
bool looksLikePng(const std::string& path) {
  static const unsigned char kSignature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  unsigned char head[8] = {};
  FILE* f = std::fopen(path.c_str(), "rb");
  if (!f) throw std::runtime_error("cannot read '" + path + "': " + std::strerror(errno));
  const size_t n = std::fread(head, 1, sizeof head, f);
  std::fclose(f);
  return n == sizeof head && std::memcmp(head, kSignature, sizeof head) == 0;
}

int compareStateFiles(const CompareOptions& o) {
  if (!o.diff.empty()) throw std::invalid_argument("--diff is for two PNG images, not state files");
  const SceneState expected = readStateFile(o.expected), seen = readStateFile(o.seen);
  requireCompleteState(expected, o.expected);
  requireCompleteState(seen, o.seen);
  const StateComparison c = compareStates(expected, seen, o.state, o.expected, o.seen);
  std::cout << stateSummaryLine(c) << "\n\n" << stateTable(c);
  return c.same() ? kSame : kDifferent;
}

int comparePngFiles(const CompareOptions& o) {
  const Image expected = readPng(o.expected), seen = readPng(o.seen);
  const ImageComparison c = compareImages(expected, seen, o.image);
  std::cout << imageSummaryLine(c) << '\n';
  if (!o.diff.empty()) {
    writePngAtomic(o.diff, diffImage(expected, seen, o.image.channelThreshold));
    std::cerr << "wrote " << o.diff << '\n';
  }
  return c.same() ? kSame : kDifferent;
}

}  // namespace

int main(int argc, char** argv) {
  CompareOptions o;
  CLI::App cli{
      "Compares two state files (written by --state-out or a script's `state`) or two PNG frames. "
      "Exit status: 0 the same within the tolerances, 1 different, 2 bad input."};
  cli.add_option("expected", o.expected, "the expected one: a state file or a PNG")->required()->type_name("FILE");
  cli.add_option("seen", o.seen, "the one to check, of the same kind")->required()->type_name("FILE");
  cli.add_option("--translation", o.state.translation, "states: how far a node's origin may move, in world units")
      ->capture_default_str()
      ->check(finiteIn(0, 1e6))
      ->type_name("UNITS");
  cli.add_option("--angle", o.state.angleDegrees, "states: how far a node may turn, in degrees")
      ->capture_default_str()
      ->check(finiteIn(0, 180))
      ->type_name("DEGREES");
  cli.add_option("--threshold", o.image.channelThreshold,
                 "images: a pixel differs if a channel differs by more than this")
      ->capture_default_str()
      ->check(CLI::Range(0, 255).description(""))
      ->type_name("0..255");
  cli.add_option("--max-fraction", o.image.maxFraction, "images: the fraction of pixels that may differ")
      ->capture_default_str()
      ->check(finiteIn(0, 1))
      ->type_name("0..1");
  cli.add_option("--diff", o.diff, "images: write a diff image here (differing pixels red)")->type_name("FILE.png");
  cli.set_version_flag("--version", kVersion);
  try {
    cli.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return cli.exit(e);  // --help, --version
    std::cerr << "asst4-compare: " << e.what() << "\n\n" << cli.help();
    return kBadInput;
  }
  try {
    const bool expectedIsPng = looksLikePng(o.expected), seenIsPng = looksLikePng(o.seen);
    if (expectedIsPng != seenIsPng)
      throw std::invalid_argument("'" + (expectedIsPng ? o.expected : o.seen) + "' is a PNG image but '" +
                                  (expectedIsPng ? o.seen : o.expected) + "' is not: compare two states or two images");
    return expectedIsPng ? comparePngFiles(o) : compareStateFiles(o);
  } catch (const std::exception& e) {
    std::cout.flush();
    std::cerr << "asst4-compare: " << e.what() << '\n';
    return kBadInput;
  }
}
