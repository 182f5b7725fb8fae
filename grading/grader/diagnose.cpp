// Signatures of the seeded mistakes, kept and matched (see diagnose.h).
#include "grading/grader/diagnose.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <sstream>
#include <string_view>

#include "app/files/fileio.h"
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
// tolerances of the mistake's, else the same verdict with the same thing seen; or neither run wrote
// it. `compared` becomes true when both did.
bool sameOutcome(const Expectation& e, const fs::path& mine, const fs::path& theirs, bool& compared) {
  const bool mineThere = fs::exists(mine), theirsThere = fs::exists(theirs);
  if (!mineThere || !theirsThere) return mineThere == theirsThere;
  compared = true;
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

// Whether the mistake's run on a check (its signature's folder) failed for the run's reason: the
// same normalised reason, not empty. A signature kept without its reason (before reasons were kept)
// has none, so it is never the same.
bool sameReason(const fs::path& folder, const std::string& reason) {
  const std::string mine = normalisedReason(reason);
  const fs::path file = folder / kSignatureReasonFile;
  std::error_code error;
  if (mine.empty() || !fs::is_regular_file(file, error)) return false;
  try {
    const std::string theirs = readWholeFile(file.string(), "a signature's reason");
    return theirs.substr(0, theirs.find('\n')) == mine;
  } catch (const std::exception&) {
    return false;
  }
}

bool delimitsPath(char c) {
  return std::isspace(static_cast<unsigned char>(c)) ||
         std::string_view("'\"`:,;()[]<>=").find(c) != std::string_view::npos;
}

bool wordBefore(const std::string& text, size_t at, std::string_view word) {
  return at >= word.size() && text.compare(at - word.size(), word.size(), word) == 0 &&
         (at == word.size() || !std::isalnum(static_cast<unsigned char>(text[at - word.size() - 1])));
}

}  // namespace

std::string normalisedReason(const std::string& reason) {
  std::string line = reason.substr(0, reason.find('\n'));
  while (!line.empty() && std::isspace(static_cast<unsigned char>(line.back()))) line.pop_back();
  std::string out;
  for (size_t i = 0; i < line.size();) {
    const bool wordStart = i == 0 || !std::isalnum(static_cast<unsigned char>(line[i - 1]));
    if (line[i] == '/' && (i == 0 || delimitsPath(line[i - 1]))) {  // an absolute path: its last part
      size_t end = i;
      while (end < line.size() && !delimitsPath(line[end])) ++end;
      std::string path = line.substr(i, end - i);
      while (path.size() > 1 && path.back() == '/') path.pop_back();
      out += path.substr(path.rfind('/') + 1);
      i = end;
    } else if (wordStart && line.compare(i, 2, "0x") == 0 && i + 2 < line.size() &&
               std::isxdigit(static_cast<unsigned char>(line[i + 2]))) {  // an address
      out += "0x?";
      for (i += 2; i < line.size() && std::isxdigit(static_cast<unsigned char>(line[i])); ++i) {}
    } else if (wordStart && std::isdigit(static_cast<unsigned char>(line[i])) &&
               (wordBefore(line, i, "pid ") || wordBefore(line, i, "pid=") || wordBefore(line, i, "process ") ||
                wordBefore(line, i, "thread "))) {  // a process's or a thread's ID
      out += "?";
      while (i < line.size() && std::isdigit(static_cast<unsigned char>(line[i]))) ++i;
    } else {
      out += line[i++];
    }
  }
  return out;
}

std::vector<Diagnosis> diagnoseScript(const std::string& signatures, const Check& check, const std::string& outputs,
                                      const std::string& reason) {
  std::vector<Diagnosis> found;
  for (const auto& mistake : signaturesOf(signatures, check)) {
    bool same = true, compared = false;
    for (size_t i = 0; i < check.expectations.size() && same; ++i) {
      const std::string file = outputFile(check, i);
      same = sameOutcome(check.expectations[i], fs::path(outputs) / file, mistake / check.name / file, compared);
    }
    // Neither run wrote an output: what is left to compare is why they ended.
    if (same && !compared) same = sameReason(mistake / check.name, reason);
    if (same) found.push_back({mistake.filename().string(), firstLineOf(mistake / "what.txt")});
  }
  return found;
}

std::vector<Diagnosis> diagnoseProbe(const std::string& signatures, const Check& check,
                                     const std::vector<std::string>& lines, const std::string& reason) {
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
    if (same && lines.empty()) same = sameReason(mistake / check.name, reason);  // neither answered
    if (same) found.push_back({mistake.filename().string(), firstLineOf(mistake / "what.txt")});
  }
  return found;
}

namespace {

void keepReason(const std::string& reason, const std::string& folder) {
  const std::string text = normalisedReason(reason);
  writeFileAtomic((fs::path(folder) / kSignatureReasonFile).string(), text.empty() ? "" : text + "\n",
                  FileSync::NoWait);
}

}  // namespace

void keepScriptOutputs(const Check& check, const std::string& outputs, const std::string& reason,
                       const std::string& folder) {
  fs::create_directories(folder);
  for (size_t i = 0; i < check.expectations.size(); ++i) {
    const fs::path from = fs::path(outputs) / outputFile(check, i);
    if (fs::exists(from))
      fs::copy_file(from, fs::path(folder) / outputFile(check, i), fs::copy_options::overwrite_existing);
  }
  keepReason(reason, folder);
}

void keepProbeOutputs(const std::vector<std::string>& lines, const std::string& reason, const std::string& folder) {
  fs::create_directories(folder);
  std::string text;
  for (const auto& line : lines) text += line + "\n";
  writeFileAtomic((fs::path(folder) / "probe.txt").string(), text, FileSync::NoWait);
  keepReason(reason, folder);
}
