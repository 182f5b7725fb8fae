// Signatures of the seeded mistakes, kept and matched (see diagnose.h).
#include "grading/grader/diagnose.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <sstream>

#include "files/fileio.h"
#include "grading/grader/judge.h"

namespace fs = std::filesystem;

namespace {

std::string firstLineOf(const fs::path& file) {
  try {
    const std::string text = readWholeFile(file.string(), "a mistake's what.txt");
    return text.substr(0, text.find('\n'));
  } catch (const std::exception&) {
    return "";
  }
}

// The mistakes that failed this check: SIGNATURES/MISTAKE/CHECK folders, by name.
std::vector<fs::path> signaturesOf(const std::string& signatures, const Check& check) {
  std::vector<fs::path> found;
  std::error_code error;
  if (signatures.empty() || !fs::is_directory(signatures, error)) return found;
  for (const auto& entry : fs::directory_iterator(signatures, error))
    if (entry.is_directory() && fs::is_directory(entry.path() / check.name)) found.push_back(entry.path());
  std::sort(found.begin(), found.end());
  return found;
}

// Whether expectation e came out the same in both runs: an image or a state within the check's
// tolerances of the mistake's, else the same verdict with the same thing seen.
bool sameOutcome(const Expectation& e, const fs::path& mine, const fs::path& theirs) {
  const bool mineThere = fs::exists(mine), theirsThere = fs::exists(theirs);
  if (!mineThere || !theirsThere) return mineThere == theirsThere;
  Failure f;
  if (e.kind == CheckExpectKind::Image || e.kind == CheckExpectKind::State)
    return judgeScriptExpectation(e, mine.string(), theirs.string(), f);
  Failure g;
  const bool minePassed = judgeScriptExpectation(e, mine.string(), "", f);
  const bool theirsPassed = judgeScriptExpectation(e, theirs.string(), "", g);
  return minePassed == theirsPassed && f.seen == g.seen;
}

// Two probe answers: "ok tx ty tz qw qx qy qz" within 1e-6 (q and -q are one rotation), or both
// "error ...".
bool sameAnswer(const std::string& a, const std::string& b) {
  std::istringstream x(a), y(b);
  std::string sa, sb;
  x >> sa;
  y >> sb;
  if (sa != sb) return false;
  if (sa != "ok") return sa == "error";
  double u[7], v[7];
  for (int k = 0; k < 7; ++k)
    if (!(x >> u[k]) || !(y >> v[k])) return false;
  bool same = true, opposite = true;
  for (int k = 0; k < 7; ++k) {
    if (k < 3 && std::fabs(u[k] - v[k]) > 1e-6) return false;
    if (k >= 3) {
      same = same && std::fabs(u[k] - v[k]) <= 1e-6;
      opposite = opposite && std::fabs(u[k] + v[k]) <= 1e-6;
    }
  }
  return same || opposite;
}

}  // namespace

std::vector<Diagnosis> diagnoseScript(const std::string& signatures, const Check& check, const std::string& outputs) {
  std::vector<Diagnosis> found;
  for (const auto& mistake : signaturesOf(signatures, check)) {
    bool same = true;
    for (size_t i = 0; i < check.expectations.size() && same; ++i) {
      const std::string file = outputFile(check, i);
      same = sameOutcome(check.expectations[i], fs::path(outputs) / file, mistake / check.name / file);
    }
    if (same) found.push_back({mistake.filename().string(), firstLineOf(mistake / "what.txt")});
  }
  return found;
}

std::vector<Diagnosis> diagnoseProbe(const std::string& signatures, const Check& check,
                                     const std::vector<std::string>& lines) {
  std::vector<Diagnosis> found;
  for (const auto& mistake : signaturesOf(signatures, check)) {
    std::vector<std::string> theirs;
    try {
      std::istringstream in(readWholeFile((mistake / check.name / "probe.txt").string(), "a probe's signature"));
      for (std::string line; std::getline(in, line);) theirs.push_back(line);
    } catch (const std::exception&) {
      continue;
    }
    bool same = theirs.size() == lines.size();
    for (size_t i = 0; i < lines.size() && same; ++i) same = sameAnswer(lines[i], theirs[i]);
    if (same) found.push_back({mistake.filename().string(), firstLineOf(mistake / "what.txt")});
  }
  return found;
}

void keepScriptOutputs(const Check& check, const std::string& outputs, const std::string& folder) {
  fs::create_directories(folder);
  for (size_t i = 0; i < check.expectations.size(); ++i) {
    const fs::path from = fs::path(outputs) / outputFile(check, i);
    if (fs::exists(from)) fs::copy_file(from, fs::path(folder) / outputFile(check, i), fs::copy_options::overwrite_existing);
  }
}

void keepProbeOutputs(const std::vector<std::string>& lines, const std::string& folder) {
  fs::create_directories(folder);
  std::string text;
  for (const auto& line : lines) text += line + "\n";
  writeFileAtomic((fs::path(folder) / "probe.txt").string(), text, FileSync::NoWait);
}
