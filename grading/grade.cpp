// asst4-grade: runs each check against a submission's asst4-headless and asst4-probe in a confined
// child of its own (grading/sandbox.h), judges the raw outputs itself (judge.h), writes report.md
// and report.json (report.h). Links no task file. Usage and exit status: grading/README.md.
#include <CLI/CLI.hpp>
#include <filesystem>
#include <iostream>
#include <map>
#include <sstream>

#include "files/image.h"
#include "grading/checkfile.h"
#include "grading/judge.h"
#include "grading/report.h"
#include "grading/sandbox.h"

namespace fs = std::filesystem;

namespace {

// Exit statuses (grading/README.md).
constexpr int kAllPassed = 0;
constexpr int kSomeFailed = 1;
constexpr int kBadInput = 2;       // before any check ran: the command line, a check file, a folder
constexpr int kGraderFailed = 3;   // the grader itself failed while grading; the report has what it has

struct Options {
  std::vector<std::string> checkFolders;  // public first; a folder named "private" holds private checks
  std::string headless, probe, reference, expected, out, work, notBuilt, only;
  std::string reportFiles;  // where the report's files go while grading (ReportFolder::staging)
  double timeout = -1;
  std::vector<std::string> limits;  // NAME=VALUE, over the checks' own
  bool makeExpected = false;
  bool unconfined = false;
  uid_t uid = 65534;
  gid_t gid = 65534;
};

// What a run left in a file (its stdout or stderr), or "" if it left none.
std::string outputOf(const fs::path& path) {
  try {
    return readWholeFile(path.string(), "output");
  } catch (const std::runtime_error&) {
    return "";
  }
}

std::string lastLine(const std::string& text) {
  std::istringstream in(text);
  std::string last;
  for (std::string line; std::getline(in, line);)
    if (!line.empty()) last = line;
  return last.size() > 300 ? last.substr(0, 300) + "..." : last;
}

// "file<TAB>first compiler error" lines, written by grade.sh for the task files that do not compile.
std::map<std::string, std::string> readNotBuilt(const std::string& path) {
  std::map<std::string, std::string> notBuilt;
  if (path.empty()) return notBuilt;
  std::istringstream in(readWholeFile(path, "list of files that do not compile"));
  for (std::string line; std::getline(in, line);) {
    const size_t tab = line.find('\t');
    if (tab != std::string::npos) notBuilt[line.substr(0, tab)] = line.substr(tab + 1);
  }
  return notBuilt;
}

std::vector<std::string> headlessArgs(const std::string& program, const Check& check, const std::string& script) {
  std::vector<std::string> args{program, "--script", script};
  args.insert(args.end(), check.options.begin(), check.options.end());
  return args;
}

// Where one check runs: `input` (the script, read-only to the child) and `run` (the child's
// working folder, the only place it can write; its raw outputs are judged from there).
struct RunFolders {
  fs::path input, run;
};

// The limits: the sandbox's defaults, then the check's own (timeout, limits), then the command line.
SandboxOptions sandboxFor(const Options& o, const Check& check) {
  SandboxOptions options;
  options.confined = !o.unconfined;
  options.uid = o.uid;
  options.gid = o.gid;
  options.limits.wallSeconds = check.timeoutSeconds;
  for (const auto& limit : check.limits) setSandboxLimit(options.limits, limit);
  if (o.timeout > 0) options.limits.wallSeconds = o.timeout;
  for (const auto& limit : o.limits) setSandboxLimit(options.limits, limit);
  return options;
}

// Runs the submission's `program` for a check: it sees itself, the shaders beside it and the input
// folder, read-only, and writes only into the run folder.
SandboxResult runSubmission(const Options& o, const Check& check, const std::vector<std::string>& argv,
                            const RunFolders& folders) {
  SandboxView view{{argv[0], folders.input.string()}, folders.run.string()};
  const fs::path shaders = fs::path(argv[0]).parent_path() / "shaders";
  if (fs::is_directory(shaders)) view.readOnly.push_back(shaders.string());
  return runSandboxed(argv, view, sandboxFor(o, check));
}

// text with the grader's own folders replaced by what a student knows: the child's script by the
// check file (run.txt's line N is the check's line N, checkfile.h), the probe's calls by the
// check, the other folders by their role.
std::string withoutGraderPaths(std::string text, const Options& o, const Check& check, const RunFolders& folders) {
  const std::pair<std::string, std::string> names[] = {
      {(folders.input / "run.txt").string(), check.name + ".check"},
      {(folders.input / "calls.txt").string(), check.name + ".check (its probe calls)"},
      {folders.run.string() + "/", ""},
      {folders.input.string(), "(the check's input)"},
      {o.work, "(the grader's runs)"},
      {o.reportFiles, "(the report)"},
      {o.expected, "(the expected files)"},
      {o.headless, "asst4-headless"},
      {o.probe, "asst4-probe"},
  };
  for (const auto& [path, name] : names) {
    if (path.empty()) continue;
    for (size_t at = text.find(path); at != std::string::npos; at = text.find(path, at + name.size()))
      text.replace(at, path.size(), name);
  }
  return text;
}

// The run's reason for failing, if it did not exit with status 0: the sandbox's reason and the
// last line the program printed on stderr, without the grader's folders.
std::string runFailure(const Options& o, const Check& check, const SandboxResult& r, const RunFolders& folders) {
  if (r.succeeded()) return "";
  const std::string err = lastLine(outputOf(folders.run / "stderr.txt"));
  return withoutGraderPaths(err.empty() ? r.describe() : r.describe() + ": " + err, o, check, folders);
}

bool needsReference(const Check& check) {
  for (const auto& e : check.expectations)
    if (e.kind == CheckExpectKind::State || e.kind == CheckExpectKind::Image) return true;
  return false;
}

// Makes the reference's files for the check's state and image expectations, if any is missing.
void ensureExpected(const Options& o, const Check& check) {
  if (!needsReference(check)) return;
  const fs::path folder = fs::path(o.expected) / check.name;
  bool complete = fs::exists(folder / "run.txt") && outputOf(folder / "run.txt") == childScript(check, true);
  for (const auto& e : check.expectations)
    if ((e.kind == CheckExpectKind::State || e.kind == CheckExpectKind::Image) && !fs::exists(folder / e.value)) complete = false;
  if (complete || o.reference.empty()) return;
  fs::remove_all(folder);
  fs::create_directories(folder);
  writeFileAtomic((folder / "run.txt").string(), childScript(check, true));
  SandboxOptions reference;  // the instructor's own program: limits only
  reference.confined = false;
  reference.limits.wallSeconds = 60;
  const SandboxResult r = runSandboxed(headlessArgs(o.reference, check, "run.txt"),
                                       SandboxView{{}, folder.string()}, reference);
  if (!r.succeeded())
    throw std::runtime_error("the reference program failed on check " + check.name + " (" + r.describe() +
                             "): " + lastLine(outputOf(folder / "stderr.txt")));
  fs::remove(folder / "stdout.txt");
  fs::remove(folder / "stderr.txt");
}

void runProbe(const Options& o, const Check& check, const RunFolders& folders, CheckResult& result) {
  std::string calls;
  for (const auto& e : check.expectations)
    calls += e.source + " " + e.destination + " " + std::to_string(e.offset) + "\n";
  const fs::path input = folders.input / "calls.txt";
  writeFileAtomic(input.string(), calls, FileSync::NoWait);
  const SandboxResult r = runSubmission(o, check, {o.probe, check.probe, input.string()}, folders);
  result.seconds = r.seconds;
  std::vector<std::string> lines;
  std::istringstream out(outputOf(folders.run / "stdout.txt"));
  for (std::string line; std::getline(out, line);) lines.push_back(line);
  result.failures = judgeProbe(check, lines);
  result.reason = runFailure(o, check, r, folders);
}

void runScript(const Options& o, const Check& check, const RunFolders& folders, CheckResult& result) {
  const fs::path script = folders.input / "run.txt";
  writeFileAtomic(script.string(), childScript(check, false), FileSync::NoWait);
  const SandboxResult r = runSubmission(o, check, headlessArgs(o.headless, check, script.string()), folders);
  result.seconds = r.seconds;
  result.reason = runFailure(o, check, r, folders);
  const fs::path& work = folders.run;
  for (size_t i = 0; i < check.expectations.size(); ++i) {
    const Expectation& e = check.expectations[i];
    Failure f;
    const std::string reference = (fs::path(o.expected) / check.name / e.value).string();
    if (judgeScriptExpectation(e, (work / outputFile(check, i)).string(), reference, f)) continue;
    if (f.comparison.width > 0) {  // expected | seen | difference
      f.picture = check.name + "-line-" + std::to_string(e.line) + ".png";
      writePngAtomic((fs::path(o.reportFiles) / f.picture).string(), f.comparison);
      f.comparison = Image();
    }
    result.failures.push_back(std::move(f));
  }
  if (!result.failures.empty() || !result.reason.empty()) {
    const fs::path frame = work / "final.png";
    if (fs::is_regular_file(frame)) {
      result.frame = check.name + ".png";
      fs::copy_file(frame, fs::path(o.reportFiles) / result.frame, fs::copy_options::overwrite_existing);
    }
  }
}

CheckResult runCheck(const Options& o, const Check& check, const std::map<std::string, std::string>& notBuilt) {
  CheckResult result;
  result.check = &check;
  for (const auto& file : check.needs) {
    const auto found = notBuilt.find(file);
    if (found == notBuilt.end()) continue;
    result.reason = "not run: " + file + " does not compile: " + found->second;
    result.notCompiled = file;
    return result;
  }
  const fs::path work = fs::path(o.work) / check.name;
  fs::remove_all(work);
  const RunFolders folders{work / "input", work / "run"};
  fs::create_directories(folders.input);
  fs::create_directories(folders.run);
  if (check.probe.empty()) runScript(o, check, folders, result);
  else runProbe(o, check, folders, result);
  result.passed = result.reason.empty() && result.failures.empty();
  return result;
}

// Whether a check is chosen by --only: every check when it is empty, else those whose name contains
// one of its comma-separated parts.
bool selected(const std::string& only, const std::string& name) {
  if (only.empty()) return true;
  std::istringstream parts(only);
  for (std::string part; std::getline(parts, part, ',');)
    if (!part.empty() && name.find(part) != std::string::npos) return true;
  return false;
}

void parseUser(const std::string& text, Options& o) {
  if (text.empty()) return;
  const size_t colon = text.find(':');
  try {
    size_t used = 0;
    o.uid = static_cast<uid_t>(std::stoul(text.substr(0, colon), &used));
    if (used != colon && colon != std::string::npos) throw std::invalid_argument("");
    o.gid = colon == std::string::npos ? o.uid : static_cast<gid_t>(std::stoul(text.substr(colon + 1)));
  } catch (const std::logic_error&) {
    throw std::invalid_argument("--sandbox-user " + text + ": expected UID:GID (numbers)");
  }
  if (o.uid == 0 || o.gid == 0) throw std::invalid_argument("--sandbox-user: the programs under test must not run as root");
}

// Says how the programs under test will run; false (grading refused) when they cannot be confined
// and --unconfined was not given.
bool announceConfinement(const Options& o) {
  if (o.unconfined) {
    std::cerr << "asst4-grade: --unconfined: the programs under test run with limits only, as this user, and can "
                 "read and write whatever this user can\n";
    return true;
  }
  const std::string problem = confinementProblem();
  if (problem.empty()) return true;
  std::cerr << "asst4-grade: cannot confine the programs under test: " << problem
            << ".\nGrade as root on Linux, or pass --unconfined to run them with limits only (only for code you trust).\n";
  return false;
}

}  // namespace

namespace {

std::vector<Check> loadAllChecks(const Options& o) {
  std::vector<Check> checks;
  for (const auto& folder : o.checkFolders) {
    if (!fs::is_directory(folder)) throw CheckError(folder + ": not a folder of checks");
    const bool isPublic = fs::path(folder).filename() != "private";
    for (auto& c : loadChecks(folder, isPublic))
      if (selected(o.only, c.name)) checks.push_back(c);
  }
  return checks;
}

// Runs every check and writes the report: kAllPassed, kSomeFailed, or kGraderFailed when the
// grader failed on the way (the report then holds the checks run before, and the error). Throws
// (bad input) only before the first check runs.
int gradeAll(Options& o, const std::vector<Check>& checks) {
  if (o.headless.empty() || o.probe.empty() || o.out.empty())
    throw CheckError("grading needs --headless, --probe and --out");
  if (!announceConfinement(o)) return kBadInput;
  GradeReport report;
  report.confined = !o.unconfined;
  report.notBuilt = readNotBuilt(o.notBuilt);
  ReportFolder folder(o.out);
  o.out = folder.path();
  o.reportFiles = folder.staging();
  if (o.work.empty()) o.work = (fs::path(o.reportFiles) / "runs").string();  // OUT/runs once committed
  o.work = fs::absolute(o.work).string();
  o.headless = fs::absolute(o.headless).string();
  o.probe = fs::absolute(o.probe).string();
  int passed = 0;
  try {
    for (const auto& c : checks) {
      ensureExpected(o, c);
      report.results.push_back(runCheck(o, c, report.notBuilt));
      passed += report.results.back().passed ? 1 : 0;
      std::cout << (report.results.back().passed ? "pass " : "FAIL ") << "task " << c.task << " " << c.name << "\n"
                << std::flush;
    }
  } catch (const std::exception& e) {
    report.graderError = e.what();
    for (size_t i = report.results.size(); i < checks.size(); ++i) {
      CheckResult notRun;
      notRun.check = &checks[i];
      notRun.reason = "not run: the grader failed before this check";
      report.results.push_back(notRun);
    }
  }
  try {
    folder.commit(report);
  } catch (const std::exception& e) {
    std::cerr << "asst4-grade: " << e.what() << "\n";
    return kGraderFailed;
  }
  if (!report.graderError.empty()) {
    std::cerr << "asst4-grade: the grader failed: " << report.graderError << "\n(the report in " << o.out
              << " holds the checks run before it)\n";
    return kGraderFailed;
  }
  std::cout << "score " << summarize(report.results).score << " / 100: " << passed << " of " << report.results.size()
            << " checks passed; report in " << o.out << "/report.md\n";
  return passed == static_cast<int>(report.results.size()) ? kAllPassed : kSomeFailed;
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  CLI::App cli("asst4-grade: run the check suite against a submission's built programs");
  cli.add_option("--checks", o.checkFolders, "folders of *.check files (a folder named private holds private checks)")
      ->required();
  cli.add_option("--headless", o.headless, "the submission's asst4-headless");
  cli.add_option("--probe", o.probe, "the submission's asst4-probe");
  cli.add_option("--reference", o.reference, "the reference asst4-headless, to make missing expected files");
  cli.add_option("--expected", o.expected, "the reference's files for state and image expectations")->required();
  cli.add_option("--out", o.out, "where report.md, report.json and failed frames go");
  cli.add_option("--work", o.work, "scratch folder for the runs (default OUT/runs)");
  cli.add_option("--not-built", o.notBuilt, "FILE<TAB>first error lines for task files that do not compile");
  cli.add_option("--only", o.only, "run only checks whose name contains this (or one of several, comma-separated)");
  cli.add_option("--timeout", o.timeout, "seconds per check, overriding the checks' own limits");
  cli.add_flag("--make-expected", o.makeExpected, "only make the expected files with --reference");
  cli.add_option("--limit", o.limits,
                 "NAME=VALUE over every check's limits: wall, cpu (seconds), memory, file (bytes, K/M/G), "
                 "processes, files (open files); repeatable");
  cli.add_flag("--unconfined", o.unconfined,
               "run the programs under test with limits only: no private file system view, no network namespace, "
               "not as another user. For your own code, or where confinement is not available");
  std::string user;
  cli.add_option("--sandbox-user", user, "UID:GID the programs under test run as when the grader is root (default 65534:65534)");
  try {
    cli.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return cli.exit(e) == 0 ? 0 : kBadInput;
  }
  try {
    parseUser(user, o);
    SandboxLimits ignored;
    for (const auto& limit : o.limits) setSandboxLimit(ignored, limit);
  } catch (const std::invalid_argument& e) {
    std::cerr << "asst4-grade: " << e.what() << "\n";
    return kBadInput;
  }
  try {
    const std::vector<Check> checks = loadAllChecks(o);
    // The children run in folders of their own: every path they are given is absolute.
    o.expected = fs::absolute(o.expected).string();
    if (!o.reference.empty()) o.reference = fs::absolute(o.reference).string();
    if (!o.makeExpected) return gradeAll(o, checks);
    if (o.reference.empty()) throw CheckError("--make-expected needs --reference");
    for (const auto& c : checks) ensureExpected(o, c);
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "asst4-grade: " << e.what() << "\n";
    return kBadInput;
  }
}
