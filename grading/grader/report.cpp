// The grade's report (see report.h): report.md and report.json from the checks' results, every
// string made valid UTF-8 first, and the folder that holds them replaced whole. Relies on
// nlohmann-json, app/files/'s atomic writer and POSIX mkdtemp/rename (renameat2 on Linux).
#include "grading/grader/report.h"

#include <stdlib.h>
#include <sys/stat.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <stdexcept>
#ifdef __linux__
#include <fcntl.h>  // AT_FDCWD; renameat2 and RENAME_EXCHANGE come with <cstdio> (glibc 2.28 and later)
#endif

#include "app/files/fileio.h"
#include "grading/grader/run.h"

namespace fs = std::filesystem;
using json = nlohmann::ordered_json;

namespace {

// The length of the well-formed UTF-8 sequence at text[i], or 0 if there is none (RFC 3629's
// table: the second byte's range depends on the first, which rules out overlong forms, surrogates
// and code points above U+10FFFF).
size_t sequenceLength(const std::string& text, size_t i) {
  const auto byte = [&](size_t k) { return static_cast<unsigned char>(text[k]); };
  const unsigned char c = byte(i);
  if (c < 0x80) return 1;
  size_t length = 0;
  unsigned char low = 0x80, high = 0xBF;  // the second byte's range
  if (c >= 0xC2 && c <= 0xDF)
    length = 2;
  else if (c == 0xE0)
    length = 3, low = 0xA0;
  else if ((c >= 0xE1 && c <= 0xEC) || c == 0xEE || c == 0xEF)
    length = 3;
  else if (c == 0xED)
    length = 3, high = 0x9F;
  else if (c == 0xF0)
    length = 4, low = 0x90;
  else if (c >= 0xF1 && c <= 0xF3)
    length = 4;
  else if (c == 0xF4)
    length = 4, high = 0x8F;
  else
    return 0;
  if (i + length > text.size()) return 0;
  if (byte(i + 1) < low || byte(i + 1) > high) return 0;
  for (size_t k = i + 2; k < i + length; ++k)
    if (byte(k) < 0x80 || byte(k) > 0xBF) return 0;
  return length;
}

// Every string in j (keys included) made valid UTF-8, so that dump() cannot throw.
json validStrings(const json& j) {
  if (j.is_string()) return validUtf8(j.get<std::string>());
  if (j.is_array()) {
    json out = json::array();
    for (const auto& e : j) out.push_back(validStrings(e));
    return out;
  }
  if (j.is_object()) {
    json out = json::object();
    for (auto it = j.begin(); it != j.end(); ++it) out[validUtf8(it.key())] = validStrings(it.value());
    return out;
  }
  return j;
}

json orNull(const std::string& s) { return s.empty() ? json(nullptr) : json(s); }

std::string osError() { return std::strerror(errno); }

}  // namespace

std::string validUtf8(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (size_t i = 0; i < text.size();) {
    const size_t length = sequenceLength(text, i);
    if (length > 0) {
      out.append(text, i, length);
      i += length;
      continue;
    }
    char escaped[8];
    std::snprintf(escaped, sizeof escaped, "\\x%02X", static_cast<unsigned char>(text[i]));
    out += escaped;
    ++i;
  }
  return out;
}

std::string escapeMarkdown(const std::string& text) {
  std::string out;
  for (const char c : validUtf8(text)) {
    if (c == '\n' || c == '\r')
      out += ' ';
    else if (std::string("\\`*_[]<>|").find(c) != std::string::npos)
      out += std::string("\\") + c;
    else if (static_cast<unsigned char>(c) < 0x20 || c == 0x7F)
      out += '?';
    else
      out += c;
  }
  return out;
}

const PartScore& Summary::partOf(const Check& check) const {
  for (const auto& p : parts)
    if (p.part->name == check.part) return p;
  if (check.part.empty())  // not given a part (assignParts was not run): its task's first
    for (const auto& p : parts)
      if (p.part->task == check.task) return p;
  throw std::logic_error("check " + check.name + " counts for part '" + check.part + "', which the rubric has not");
}

Summary summarize(const std::vector<CheckResult>& results, const Rubric& rubric) {
  Summary s;
  for (const auto& part : rubric.parts) s.parts.push_back({&part});
  for (const auto& r : results) {
    PartScore& p = s.parts[static_cast<size_t>(&s.partOf(*r.check) - s.parts.data())];
    ++p.total;
    if (r.passed) ++p.passed;
  }
  for (auto& p : s.parts) {
    p.score = p.total > 0 ? p.part->points * p.passed / p.total : 0.0;
    TaskScore& task = s.tasks[p.part->task];
    task.weight += p.part->points;
    task.passed += p.passed;
    task.total += p.total;
    task.score += p.score;
    s.score += p.score;
  }
  return s;
}

namespace {

// The handout's section a part is in: the quoted title of its rubric line ("Task 3, \"RBT
// Accumulator\": ..."), or the task's name when it quotes none.
std::string handoutSection(const RubricPart& part) {
  const size_t open = part.what.find('"');
  const size_t close = open == std::string::npos ? open : part.what.find('"', open + 1);
  if (close == std::string::npos) return "Task " + std::to_string(part.task);
  return part.what.substr(open + 1, close - open - 1);
}

json diagnosesJson(const CheckResult& r, const Summary& s) {
  json list = json::array();
  const std::string section = handoutSection(*s.partOf(*r.check).part);
  for (const auto& d : r.diagnoses) list.push_back({{"mistake", d.mistake}, {"what", d.what}, {"handout", section}});
  return list;
}

}  // namespace

std::string reportJson(const GradeReport& report) {
  const Summary s = summarize(report.results, report.rubric);
  json j{{"format", 1},
         {"score", s.score},
         {"complete", report.graderError.empty()},
         {"grader_error", orNull(report.graderError)},
         {"confined", report.confined},
         {"could_see", couldSeeAt(report)},
         {"public_only", report.publicOnly},
         {"notes", report.notes},
         {"rubric", orNull(report.rubric.source)},
         {"tasks", json::array()},
         {"parts", json::array()},
         {"compile_errors", json::array()},
         {"checks", json::array()}};
  for (int t = 1; t <= 4; ++t)
    j["tasks"].push_back({{"task", t},
                          {"weight", s.tasks[t].weight},
                          {"passed", s.tasks[t].passed},
                          {"total", s.tasks[t].total},
                          {"score", s.tasks[t].score}});
  for (const auto& p : s.parts)
    j["parts"].push_back({{"part", p.part->name},
                          {"task", p.part->task},
                          {"what", p.part->what},
                          {"points", p.part->points},
                          {"passed", p.passed},
                          {"total", p.total},
                          {"score", p.score}});
  for (const auto& [file, error] : report.notBuilt) j["compile_errors"].push_back({{"file", file}, {"error", error}});
  for (const auto& r : report.results) {
    json failures = json::array();
    for (const auto& f : r.failures) {
      json nodes = json::array();
      for (const auto& n : f.nodesOff) nodes.push_back({{"name", n.name}, {"units", n.units}, {"degrees", n.degrees}});
      failures.push_back({{"line", f.line},
                          {"expectation", f.expectation},
                          {"expected", f.expected},
                          {"seen", f.seen},
                          {"nodes_off", nodes},
                          {"fraction_differing", f.fraction >= 0 ? json(f.fraction) : json(nullptr)},
                          {"picture", orNull(f.picture)}});
    }
    const double share = s.partOf(*r.check).share();
    j["checks"].push_back({{"name", r.check->name},
                           {"task", r.check->task},
                           {"part", r.check->part},
                           {"max_points", share},
                           {"points", r.passed ? share : 0.0},
                           {"public", r.check->isPublic},
                           {"what", r.check->what},
                           {"passed", r.passed},
                           {"reason", r.reason},
                           {"not_compiled", orNull(r.notCompiled)},
                           {"failures", failures},
                           {"frame", orNull(r.frame)},
                           {"seconds", r.seconds},
                           {"build", r.build},
                           {"confinement", orNull(r.confinement)},
                           {"diagnoses", diagnosesJson(r, s)}});
  }
  return validStrings(j).dump(2) + "\n";
}

namespace {

// One check of the Markdown report: its verdict, why it failed, each failed expectation, and the
// mistakes whose results these are.
void writeCheck(std::ostringstream& md, const CheckResult& r, const RubricPart& part) {
  md << "- " << (r.passed ? "PASS" : "FAIL") << " `" << r.check->name << "`" << (r.check->isPublic ? "" : " (private)")
     << ": " << escapeMarkdown(r.check->what) << "\n";
  if (!r.notCompiled.empty())
    md << "  - failed because `" << escapeMarkdown(r.notCompiled) << "` does not compile (see above)\n";
  else if (!r.reason.empty())
    md << "  - " << escapeMarkdown(r.reason) << "\n";
  for (const auto& f : r.failures) {
    md << "  - line " << f.line << ", `" << escapeMarkdown(f.expectation) << "`: expected "
       << escapeMarkdown(f.expected) << "; seen " << escapeMarkdown(f.seen) << "\n";
    if (!f.picture.empty())
      md << "    - expected | seen | difference (red: the pixels that differ): [" << f.picture << "](" << f.picture
         << ")\n";
  }
  if (!r.frame.empty()) md << "  - last frame: [" << r.frame << "](" << r.frame << ")\n";
  for (const auto& d : r.diagnoses)
    md << "  - **This is what happens when** " << escapeMarkdown(d.what) << " (see the handout's \""
       << escapeMarkdown(handoutSection(part)) << "\")\n";
}

}  // namespace

std::string reportMarkdown(const GradeReport& report) {
  const Summary s = summarize(report.results, report.rubric);
  std::ostringstream md;
  md.precision(1);
  md << std::fixed << "# Grading report\n\nScore: **" << s.score << " / 100**"
     << (report.publicOnly ? " from the public checks only: the grade runs more checks of each task" : "") << "\n\n";
  for (const auto& note : report.notes) md << "**Note:** " << escapeMarkdown(note) << "\n\n";
  if (!report.graderError.empty())
    md << "**The grade is incomplete**: the grader failed (" << escapeMarkdown(report.graderError)
       << "). The checks after that point did not run.\n\n";
  md << (!report.confined      ? "The programs under test ran **unconfined** (limits only)"
         : report.identityOnly ? "The programs under test ran confined by identity (`uid`): limits, a user of their "
                                 "own, no network but Unix sockets, no private file system view"
                               : "The programs under test ran confined: limits, a private file system view, no "
                                 "network, an unprivileged user")
     << ". They could see " << escapeMarkdown(couldSeeAt(report)) << ".\n\n";
  // The rubric's parts, each task's rows followed by its total when it has more than one part.
  md << "| task | part | points | checks passed | score |\n|---|---|---|---|---|\n";
  for (int t = 1; t <= 4; ++t) {
    int rows = 0;
    for (const auto& p : s.parts) {
      if (p.part->task != t) continue;
      ++rows;
      md << "| Task " << t << " | " << escapeMarkdown(p.part->name) << " | " << p.part->points << " | " << p.passed
         << " / " << p.total << " | " << p.score << " |\n";
    }
    if (rows > 1)
      md << "| **Task " << t << "** | | " << s.tasks[t].weight << " | " << s.tasks[t].passed << " / "
         << s.tasks[t].total << " | **" << s.tasks[t].score << "** |\n";
  }
  md << "\nEach part's points are shared equally by its checks";
  if (!report.rubric.source.empty())
    md << " (the rubric: `" << escapeMarkdown(fs::path(report.rubric.source).filename().string()) << "`)";
  md << ".\n";
  if (!report.notBuilt.empty()) {
    md << "\n## Files that do not compile\n\nThe checks that need them did not run; they count as failed.\n\n";
    for (const auto& [file, error] : report.notBuilt)
      md << "- `" << escapeMarkdown(file) << "`: " << escapeMarkdown(error) << "\n";
  }
  for (int t = 1; t <= 4; ++t) {
    md << "\n## Task " << t << "\n\n";
    std::set<std::string> builds;  // which build the task's checks ran on, said once
    for (const auto& r : report.results)
      if (r.check->task == t && !r.build.empty() && builds.insert(r.build).second)
        md << "Ran on " << escapeMarkdown(r.build) << ".\n\n";
    for (const auto& part : s.parts) {
      if (part.part->task != t) continue;
      md << "### " << escapeMarkdown(part.part->name) << ": " << part.score << " of " << part.part->points
         << " points\n\n"
         << escapeMarkdown(part.part->what) << ".\n\n";
      if (part.total == 0) md << "No check of this part ran.\n\n";
      for (const auto& r : report.results) {
        if (&s.partOf(*r.check) == &part) writeCheck(md, r, *part.part);
      }
    }
  }
  return md.str();
}

std::string couldSeeAt(const GradeReport& report) {
  if (!report.couldSee.empty()) return report.couldSee;
  if (!report.confined) return "everything the grader's user can read and write";
  if (report.identityOnly)
    return "the machine's files that every user may read, as a uid of their own: the grader's files are hidden "
           "from them only where they are locked away (grading/instructor/grading.md, \"Locking files down\")";
  return "only the system folders, their own program and input (read-only) and their own run folder";
}

ReportFolder::ReportFolder(const std::string& path, bool closed) : closed_(closed) {
  const fs::path final = fs::absolute(path).lexically_normal();
  const fs::path named = final.filename().empty() ? final.parent_path() : final;  // "out/" is "out"
  path_ = named.string();
  if (fs::exists(named) && !fs::is_directory(named))
    throw std::runtime_error("the report folder '" + path_ + "' is a file, not a folder");
  fs::create_directories(named.parent_path());
  std::string pattern = (named.parent_path() / ("." + named.filename().string() + ".tmp-XXXXXX")).string();
  if (!::mkdtemp(pattern.data()))
    throw std::runtime_error("cannot make a folder beside the report folder '" + path_ + "': " + osError());
  staging_ = pattern;
  // mkdtemp makes it 0700; a report folder gets the permissions of any new folder.
  const mode_t mask = ::umask(0);
  ::umask(mask);
  ::chmod(staging_.c_str(), closed_ ? 0711 : 0777 & ~mask);
  if (closed_ && fs::exists(named)) lockDownForSandbox(named.string());  // its pictures hold expected frames
}

void ReportFolder::keepFromOthers(const std::string& file) const {
  if (closed_) ::chmod(file.c_str(), 0600);
}

ReportFolder::~ReportFolder() {
  if (staging_.empty()) return;
  std::error_code ignored;
  fs::remove_all(staging_, ignored);
}

void ReportFolder::commit(const GradeReport& report) {
  if (closed_) ::chmod(staging_.c_str(), 0700);
  writeFileAtomic((fs::path(staging_) / "report.json").string(), reportJson(report));
  writeFileAtomic((fs::path(staging_) / "report.md").string(), reportMarkdown(report));
  const std::string failure = "cannot put the report in place at '" + path_ + "': ";
  if (!fs::exists(path_)) {
    if (std::rename(staging_.c_str(), path_.c_str()) != 0) throw std::runtime_error(failure + osError());
    staging_.clear();
    return;
  }
#ifdef __linux__
  if (::renameat2(AT_FDCWD, staging_.c_str(), AT_FDCWD, path_.c_str(), RENAME_EXCHANGE) == 0) {
    std::error_code ignored;
    fs::remove_all(staging_, ignored);  // the previous report, under the temporary name now
    staging_.clear();
    return;
  }
#endif
  // Two renames: the old folder out of the way (onto an empty folder of its own), the new one in.
  std::string old = fs::path(path_).parent_path() / ("." + fs::path(path_).filename().string() + ".old-XXXXXX");
  if (!::mkdtemp(old.data()) || std::rename(path_.c_str(), old.c_str()) != 0)
    throw std::runtime_error(failure + osError());
  if (std::rename(staging_.c_str(), path_.c_str()) != 0) {
    const std::string error = osError();
    std::rename(old.c_str(), path_.c_str());
    throw std::runtime_error(failure + error);
  }
  staging_.clear();
  std::error_code ignored;
  fs::remove_all(old, ignored);
}
