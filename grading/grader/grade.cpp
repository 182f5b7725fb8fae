// asst4-grade: runs the checks against a submission's asst4-headless and asst4-probe in confined
// children (grading/grader/run.h: the sandbox's, or limits only in a build without it): each task's
// checks on that task's build (--build N=DIR), the script checks of a build in one `--batch` child,
// judges the raw outputs itself (judge.h), writes report.md and report.json (report.h). Links no
// task file. Usage and exit status: grading/instructor/grading.md.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <atomic>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <map>
#include <mutex>
#include <sstream>
#include <thread>

#include "app/files/fileio.h"
#include "app/files/image.h"
#include "grading/grader/checkfile.h"
#include "grading/grader/diagnose.h"
#include "grading/grader/judge.h"
#include "grading/grader/report.h"
#include "grading/grader/run.h"
#include "front/headless/batchsummary.h"

namespace fs = std::filesystem;

namespace {

// Exit statuses (grading/instructor/grading.md).
constexpr int kAllPassed = 0;
constexpr int kSomeFailed = 1;
constexpr int kBadInput = 2;      // before any check ran: the command line, a check file, a folder
constexpr int kGraderFailed = 3;  // the grader itself failed while grading; the report has what it has

struct Options {
  std::vector<std::string> checkFolders;  // public first; a folder named "private" holds private checks
  std::string headless, probe, reference, expected, out, work, notBuilt, only, rubric;
  std::string signatures;                // --signatures: the seeded mistakes' outputs, to name a failed check's mistake
  std::string keepOutputs;               // --keep-outputs: where each failed check's outputs go (making signatures)
  std::string reportFiles;               // where the report's files go while grading (ReportFolder::staging)
  const ReportFolder* report = nullptr;  // the folder being written (its files kept from others at the uid level)
  std::vector<std::string> notes;        // --note: said at the top of the report
  std::string couldSee;                  // --could-see: what the programs under test could see
  bool othersSeeFiles = false;           // the uid level: the programs under test are "others" to every file
  std::string shaderCache;               // Mesa's shader cache made by the reference's runs (--shader-cache), or ""
  double timeout = -1;
  std::vector<std::string> limits;  // NAME=VALUE, over the checks' own
  std::vector<std::string> builds;  // N=DIR: Task N's checks run on DIR's programs
  bool makeExpected = false;
  bool unconfined = false;
  bool display = false;  // the runner is the window program (asst4 --script): it gets DISPLAY
  int jobs = 2;          // builds whose checks run at once
  uid_t uid = 0;         // 0: the sandbox gives each run a uid of its own (SandboxOptions)
  gid_t gid = 0;
};

// A build of the programs under test: grade.sh makes one per task, with the submission's code in
// that task's regions and the reference's in the others. Its folder holds asst4-headless,
// asst4-probe and shaders/, about.txt (one line: what it is built from) and not-built.txt
// (FILE<TAB>first error, for each file that did not compile or link; then it has no programs).
struct Build {
  int task = 0;  // 0: the programs of --headless and --probe, for every check
  std::string headless, probe, about;
  std::map<std::string, std::string> notBuilt;       // what kept asst4-headless from being made
  std::map<std::string, std::string> notBuiltProbe;  // ... asst4-probe (not-built-probe.txt; else notBuilt)
  const std::map<std::string, std::string>& notBuiltFor(const Check& check) const {
    return check.probe.empty() ? notBuilt : notBuiltProbe;
  }
};

// What a run left in a file (its stdout or stderr), or "" if it left none.
std::string outputOf(const fs::path& path) {
  try {
    return readWholeFile(path.string(), "output");
  } catch (const std::runtime_error&) {
    return "";
  }
}

void writeFile(const fs::path& path, const std::string& text) {
  writeFileAtomic(path.string(), text, FileSync::NoWait);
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

std::string firstLine(const std::string& text) { return text.substr(0, text.find('\n')); }

Build readBuild(const std::string& spec) {
  if (spec.size() < 3 || spec[1] != '=' || spec[0] < '1' || spec[0] > '4')
    throw CheckError("--build " + spec + ": expected N=DIR (N = 1..4)");
  const fs::path folder = fs::absolute(spec.substr(2));
  if (!fs::is_directory(folder)) throw CheckError("--build " + spec + ": not a folder");
  Build b;
  b.task = spec[0] - '0';
  b.headless = (folder / "asst4-headless").string();
  b.probe = (folder / "asst4-probe").string();
  b.about = firstLine(outputOf(folder / "about.txt"));
  if (b.about.empty()) b.about = "the Task " + std::to_string(b.task) + " build in " + folder.string();
  b.notBuilt = readNotBuilt((folder / "not-built.txt").string());
  const fs::path probe = folder / "not-built-probe.txt";
  b.notBuiltProbe = fs::exists(probe) ? readNotBuilt(probe.string()) : b.notBuilt;
  return b;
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

// A run's folders in `top`. At the uid level another run (of the build whose checks run at the same
// time) is "others" to them: the input lies in the run folder, which is root's alone (0700) until the
// sandbox gives it to the run's uid (0700 too), and the whole of `top` is locked once the run has
// ended (closeRunFolders), so no run reads another's script (a private check's) or outputs.
RunFolders makeRunFolders(const Options& o, const fs::path& top) {
  fs::remove_all(top);
  const RunFolders folders =
      o.othersSeeFiles ? RunFolders{top / "run" / "input", top / "run"} : RunFolders{top / "input", top / "run"};
  fs::create_directories(folders.run);
  if (o.othersSeeFiles) fs::permissions(folders.run, fs::perms::owner_all);
  fs::create_directories(folders.input);
  return folders;
}

void closeRunFolders(const Options& o, const RunFolders& folders) {
  if (o.othersSeeFiles) lockDownForSandbox(folders.run.parent_path().string());
}

// With --display, the runner is a window program: it gets the grader's DISPLAY and XAUTHORITY.
void passDisplay(const Options& o, SandboxOptions& options) {
  for (const char* name : {"DISPLAY", "XAUTHORITY"}) {
    const char* value = o.display ? std::getenv(name) : nullptr;
    if (value) options.environment.push_back(std::string(name) + "=" + value);
  }
}

// The limits: the sandbox's defaults, then the check's own (timeout, limits), then the command line.
SandboxOptions sandboxFor(const Options& o, const Check& check) {
  SandboxOptions options;
  options.confined = !o.unconfined;
  options.uid = o.uid;
  options.gid = o.gid;
  options.limits.wallSeconds = check.timeoutSeconds;
  for (const auto& limit : check.limits) setSandboxLimit(options.limits, limit);
  if (o.timeout > 0) options.limits.wallSeconds = o.timeout;
  passDisplay(o, options);
  for (const auto& limit : o.limits) setSandboxLimit(options.limits, limit);
  return options;
}

// The shader cache (--shader-cache): Mesa keeps the machine code it compiled for each shader there,
// keyed by the shader's source and the driver, so that a program started again skips compiling its
// shaders (most of a short run's time with llvmpipe). The reference's runs make it; a submission's
// run gets a copy of its own in its run folder, which it may change without reaching any other run.
// Whatever is in it, Mesa compiles what it does not find, so a grade never depends on it.
// Mesa keeps it in one file (MESA_DISK_CACHE_SINGLE_FILE: a database and its index, in three
// folders) rather than a file and a folder per shader, so a copy is a few files: on a disk where
// making and removing folders is slow (bench/README.md, "Grading") the copies cost little. The copy
// leaves out Mesa's `index` (the cache's size, a sparse file of 1.3 MB that a copy would write out
// whole): Mesa makes a new one.
constexpr const char* kShaderCacheMade = "made-by-asst4-grade";
constexpr const char* kShaderCacheMadeText = "Mesa's shader cache, made by the reference's runs (single file)\n";
constexpr const char* kShaderCacheCopy = "mesa-shader-cache";
constexpr const char* kShaderCacheIndex = "index";
constexpr const char* kShaderCacheSingleFile = "MESA_DISK_CACHE_SINGLE_FILE=1";

bool shaderCacheMade(const Options& o) {
  return outputOf(fs::path(o.shaderCache) / kShaderCacheMade) == kShaderCacheMadeText;
}

void copyShaderCache(const fs::path& from, const fs::path& to) {
  fs::create_directories(to);
  for (const auto& entry : fs::directory_iterator(from)) {
    const fs::path target = to / entry.path().filename();
    if (entry.is_directory())
      copyShaderCache(entry.path(), target);
    else if (entry.is_regular_file() && entry.path().filename() != kShaderCacheIndex)
      fs::copy_file(entry.path(), target);
  }
}

void giveShaderCache(const Options& o, const RunFolders& folders, SandboxOptions& options) {
  if (o.shaderCache.empty() || !shaderCacheMade(o)) return;
  const fs::path copy = folders.run / kShaderCacheCopy;
  try {
    copyShaderCache(o.shaderCache, copy);
  } catch (const fs::filesystem_error&) {
    return;  // no cache (or part of one): Mesa compiles what it does not find
  }
  options.environment.push_back(kShaderCacheSingleFile);
  options.environment.push_back("MESA_SHADER_CACHE_DIR=" + copy.string());
}

// At the uid level every run can read every process's command line in /proc (the grader's
// `--build N=DIR` among them), and its uid is "others" to every file: so there the builds' folders
// are root's alone (build-step.sh), and a run gets a copy of its own program, with the build's
// shaders beside it (where the program looks for them), in its run folder, which the sandbox gives
// to the run's uid alone (0700). No run can then execute another build's program, of its own grade
// or of a grade beside it (grade-all). The copy is removed when the run has ended. It costs a copy
// of the program (1.4 MB) a run: grading.md, "asst4-grade", gives the time.
constexpr const char* kProgramShaders = "shaders";

std::string copyProgram(const std::string& program, const RunFolders& folders, bool withShaders) {
  const fs::path copy = folders.run / fs::path(program).filename();
  fs::copy_file(program, copy);
  fs::permissions(copy, fs::perms::owner_all);
  const fs::path shaders = fs::path(program).parent_path() / kProgramShaders;
  if (withShaders && fs::is_directory(shaders))
    fs::copy(shaders, folders.run / kProgramShaders, fs::copy_options::recursive);
  return copy.string();
}

void removeProgramCopy(const std::string& copy, const RunFolders& folders) {
  std::error_code ignored;  // the run folder is the grader's again (the sandbox took it back)
  fs::remove(copy, ignored);
  fs::remove_all(folders.run / kProgramShaders, ignored);
}

// Runs the submission's `program` (argv[0]) for a check: it sees itself, the shaders beside it and
// the input folder, read-only, and writes only into the run folder. At the uid level it runs a copy
// of its own (copyProgram).
SandboxResult runSubmission(const Options& o, const Check& check, std::vector<std::string> argv,
                            const RunFolders& folders) {
  if (o.othersSeeFiles) argv[0] = copyProgram(argv[0], folders, check.probe.empty());
  SandboxView view{{argv[0], folders.input.string()}, folders.run.string()};
  const fs::path shaders = fs::path(argv[0]).parent_path() / kProgramShaders;
  if (!o.othersSeeFiles && fs::is_directory(shaders)) view.readOnly.push_back(shaders.string());
  SandboxOptions options = sandboxFor(o, check);
  if (check.probe.empty()) giveShaderCache(o, folders, options);  // the probe draws nothing
  SandboxResult result = runSandboxed(argv, view, options);
  if (o.othersSeeFiles) removeProgramCopy(argv[0], folders);
  closeRunFolders(o, folders);
  return result;
}

// text with the grader's own folders replaced by what a student knows: the child's script by the
// check file (run.txt's line N is the check's line N, checkfile.h), the probe's calls by the
// check, the other folders by their role, the programs by their names.
std::string withoutGraderPaths(std::string text, const Options& o, const Check& check, const RunFolders& folders,
                               const std::string& program) {
  const std::pair<std::string, std::string> names[] = {
      {(folders.input / "run.txt").string(), check.name + ".check"},
      {(folders.input / (check.name + ".txt")).string(), check.name + ".check"},
      {(folders.input / "calls.txt").string(), check.name + ".check (its probe calls)"},
      {folders.run.string() + "/", ""},
      {folders.input.string(), "(the check's input)"},
      {o.work, "(the grader's runs)"},
      {o.reportFiles, "(the report)"},
      {o.expected, "(the expected files)"},
      {program, fs::path(program).filename().string()},
      {fs::path(program).parent_path().string(), "(the build)"},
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
std::string runFailure(const Options& o, const Check& check, const SandboxResult& r, const RunFolders& folders,
                       const std::string& program) {
  if (r.succeeded()) return "";
  const std::string err = lastLine(outputOf(folders.run / "stderr.txt"));
  return withoutGraderPaths(err.empty() ? r.describe() : r.describe() + ": " + err, o, check, folders, program);
}

bool needsReference(const Check& check) {
  for (const auto& e : check.expectations)
    if (e.kind == CheckExpectKind::State || e.kind == CheckExpectKind::Image) return true;
  return false;
}

// How the reference runs: it is the instructor's own program, so limits only (60 s); it may be the
// window program too (--display).
SandboxOptions referenceRun(const Options& o) {
  SandboxOptions reference;
  reference.confined = false;
  reference.limits.wallSeconds = 60;
  passDisplay(o, reference);
  return reference;
}

// Makes the reference's files for the check's state and image expectations, if any is missing.
void ensureExpected(const Options& o, const Check& check) {
  if (!needsReference(check)) return;
  const fs::path folder = fs::path(o.expected) / check.name;
  std::string options;  // the run's options too (the rubric's stand-ins among them): a change remakes the files
  for (const auto& option : check.options) options += option + "\n";
  bool complete = fs::exists(folder / "run.txt") && outputOf(folder / "run.txt") == childScript(check, true) &&
                  outputOf(folder / "options.txt") == options;
  for (const auto& e : check.expectations)
    if ((e.kind == CheckExpectKind::State || e.kind == CheckExpectKind::Image) && !fs::exists(folder / e.value))
      complete = false;
  if (complete || o.reference.empty()) return;
  fs::remove_all(folder);
  fs::create_directories(folder);
  writeFile((folder / "run.txt").string(), childScript(check, true));
  writeFile((folder / "options.txt").string(), options);
  const SandboxResult r =
      runSandboxed(headlessArgs(o.reference, check, "run.txt"), SandboxView{{}, folder.string()}, referenceRun(o));
  if (!r.succeeded())
    throw std::runtime_error("the reference program failed on check " + check.name + " (" + r.describe() +
                             "): " + lastLine(outputOf(folder / "stderr.txt")));
  fs::remove(folder / "stdout.txt");
  fs::remove(folder / "stderr.txt");
}

// Makes the shader cache (--shader-cache) if it is not made yet: the reference runs every script
// check once, one --batch per set of options, with Mesa's cache in a new folder, which then takes
// the cache's place.
void makeShaderCache(const Options& o, const std::vector<Check>& checks) {
  if (o.shaderCache.empty() || o.reference.empty() || shaderCacheMade(o)) return;
  const fs::path fresh = o.shaderCache + ".new";
  fs::remove_all(fresh);
  fs::create_directories(fresh / "cache");
  std::map<std::vector<std::string>, std::vector<const Check*>> groups;
  for (const auto& c : checks)
    if (c.probe.empty()) groups[c.options].push_back(&c);
  int n = 0;
  for (const auto& [options, group] : groups) {
    const fs::path run = fresh / ("run-" + std::to_string(++n));
    fs::create_directories(run);
    std::vector<std::string> argv{o.reference, "--out-dir", (run / "out").string()};
    argv.insert(argv.end(), options.begin(), options.end());
    argv.push_back("--batch");
    for (const Check* c : group) {
      const fs::path script = run / (c->name + ".txt");
      writeFile(script, childScript(*c, false));
      argv.push_back(script.string());
    }
    SandboxOptions reference = referenceRun(o);
    reference.environment.push_back(kShaderCacheSingleFile);
    reference.environment.push_back("MESA_SHADER_CACHE_DIR=" + (fresh / "cache").string());
    // A batch whose checks fail still leaves the shaders it compiled: only the cache is kept.
    runSandboxed(argv, SandboxView{{}, run.string()}, reference);
    fs::remove_all(run);
  }
  writeFile(fresh / "cache" / kShaderCacheMade, kShaderCacheMadeText);
  const fs::path old = o.shaderCache + ".old";
  fs::remove_all(old);
  if (fs::exists(o.shaderCache)) fs::rename(o.shaderCache, old);
  fs::rename(fresh / "cache", o.shaderCache);
  fs::remove_all(fresh);
  fs::remove_all(old);
}

void runProbe(const Options& o, const Build& build, const Check& check, const RunFolders& folders,
              CheckResult& result) {
  std::string calls;
  for (const auto& e : check.expectations)
    calls += e.source + " " + e.destination + " " + std::to_string(e.offset) + "\n";
  const fs::path input = folders.input / "calls.txt";
  writeFile(input.string(), calls);
  const SandboxResult r = runSubmission(o, check, {build.probe, check.probe, input.string()}, folders);
  result.seconds = r.seconds;
  result.timedOut = r.end == SandboxResult::End::TimedOut;
  result.confinement = confinementName(r.confinement);
  std::vector<std::string> lines;
  std::istringstream out(outputOf(folders.run / "stdout.txt"));
  for (std::string line; std::getline(out, line);) lines.push_back(line);
  result.failures = judgeProbe(check, lines);
  result.reason = runFailure(o, check, r, folders, build.probe);
  if (result.failures.empty() && result.reason.empty()) return;
  if (!o.keepOutputs.empty()) keepProbeOutputs(lines, result.reason, (fs::path(o.keepOutputs) / check.name).string());
  result.diagnoses = diagnoseProbe(o.signatures, check, lines, result.reason);
}

// Judges a script check's outputs in `work` (the folder its script wrote into); a failed image
// expectation's expected | seen | difference picture and a failed check's last frame go into the
// report's folder.
void judgeScript(const Options& o, const Check& check, const fs::path& work, CheckResult& result) {
  for (size_t i = 0; i < check.expectations.size(); ++i) {
    const Expectation& e = check.expectations[i];
    Failure f;
    const std::string reference = (fs::path(o.expected) / check.name / e.value).string();
    if (judgeScriptExpectation(e, (work / outputFile(check, i)).string(), reference, f)) continue;
    if (f.comparison.width > 0) {
      f.picture = check.name + "-line-" + std::to_string(e.line) + ".png";
      writePngAtomic((fs::path(o.reportFiles) / f.picture).string(), f.comparison);
      if (o.report) o.report->keepFromOthers((fs::path(o.reportFiles) / f.picture).string());
      f.comparison = Image();
    }
    result.failures.push_back(std::move(f));
  }
  if (!result.failures.empty() || !result.reason.empty()) {
    if (!o.keepOutputs.empty())
      keepScriptOutputs(check, work.string(), result.reason, (fs::path(o.keepOutputs) / check.name).string());
    result.diagnoses = diagnoseScript(o.signatures, check, work.string(), result.reason);
    const fs::path frame = work / "final.png";
    if (fs::is_regular_file(frame)) {
      result.frame = check.name + ".png";
      fs::copy_file(frame, fs::path(o.reportFiles) / result.frame, fs::copy_options::overwrite_existing);
      if (o.report) o.report->keepFromOthers((fs::path(o.reportFiles) / result.frame).string());
    }
  }
}

void runScript(const Options& o, const Build& build, const Check& check, const RunFolders& folders,
               CheckResult& result) {
  const fs::path script = folders.input / "run.txt";
  writeFile(script.string(), childScript(check, false));
  const SandboxResult r = runSubmission(o, check, headlessArgs(build.headless, check, script.string()), folders);
  result.seconds = r.seconds;
  result.timedOut = r.end == SandboxResult::End::TimedOut;
  result.confinement = confinementName(r.confinement);
  result.reason = runFailure(o, check, r, folders, build.headless);
  judgeScript(o, check, folders.run, result);
}

// Why the check cannot run on the build, or "": a file of its program that did not compile or link.
std::string notBuiltReason(const Build& build, const Check& check) {
  const auto& notBuilt = build.notBuiltFor(check);
  if (notBuilt.empty()) return "";
  const auto& [file, error] = *notBuilt.begin();
  return "not run: " + file + (error.rfind("does not link", 0) == 0 ? " " : " does not compile: ") + error;
}

// The task file that kept the check's program from being made ("" if it was made).
std::string notBuiltFile(const Build& build, const Check& check) {
  const auto& notBuilt = build.notBuiltFor(check);
  return notBuilt.empty() ? "" : notBuilt.begin()->first;
}

// Runs one check in a child of its own.
void runCheck(const Options& o, const Build& build, CheckResult& result) {
  const Check& check = *result.check;
  result.reason = notBuiltReason(build, check);
  if (!result.reason.empty()) {
    result.notCompiled = notBuiltFile(build, check);
    return;
  }
  const RunFolders folders = makeRunFolders(o, fs::path(o.work) / check.name);
  if (check.probe.empty())
    runScript(o, build, check, folders, result);
  else
    runProbe(o, build, check, folders, result);
  result.passed = result.reason.empty() && result.failures.empty();
}

// The submission's runs that timed out: once they took kHangSecondsPerBuild in one build, that
// build's remaining checks are not run, and once kHangSecondsPerGrade of wall time per thread in
// all (--jobs: builds at once), none is, so that a program that hangs in every check costs a few
// timeouts (2 of the default 10 s a build), not one per check, and about 40 s of wall time however
// many builds run at once. With two at once, the grade's budget is the four builds' own: a build
// that does not hang is never stopped by the others' timeouts, and which checks run does not
// depend on which thread was first.
// A run that timed out is measured a little short of its limit (the supervisor's clock starts
// after the grader's), so two timeouts of 10 s can add up to 19.98 s: the budgets allow for it.
constexpr double kHangSecondsPerBuild = 20;
constexpr double kHangSecondsPerGrade = 40;
constexpr double kClockSlack = 0.5;

// Builds run on threads of their own (--jobs): every member is read and changed under `lock`.
struct Hangs {
  explicit Hangs(size_t threads) : gradeBudget(kHangSecondsPerGrade * static_cast<double>(threads)) {}
  double gradeBudget;
  std::map<int, std::vector<std::string>> byBuild;  // the checks that timed out
  std::map<int, double> secondsByBuild;
  double seconds = 0;
  size_t total = 0;
  mutable std::mutex lock;

  void note(const Build& build, const CheckResult& r) {
    if (!r.timedOut) return;
    const std::lock_guard<std::mutex> hold(lock);
    byBuild[build.task].push_back(r.check->name);
    secondsByBuild[build.task] += r.seconds;
    seconds += r.seconds;
    ++total;
  }
  // Why the build's next check is not run, or "".
  std::string stop(const Build& build) const {
    const std::lock_guard<std::mutex> hold(lock);
    const auto found = byBuild.find(build.task);
    if (found != byBuild.end() && secondsByBuild.at(build.task) >= kHangSecondsPerBuild - kClockSlack) {
      std::string names;
      for (const auto& name : found->second) names += (names.empty() ? "" : ", ") + name;
      return "not run: the program of this build timed out in " + std::to_string(found->second.size()) + " checks (" +
             names + "); its other checks are not run";
    }
    if (seconds >= gradeBudget - kClockSlack)
      return "not run: the submission's programs timed out in " + std::to_string(total) +
             " checks; no more checks are run";
    return "";
  }
};

// The finished scripts' lines of a batch's summary (front/headless/batchsummary.h), by script.
std::map<std::string, BatchScriptLine> readBatchSummary(const std::string& path) {
  std::map<std::string, BatchScriptLine> lines;
  for (BatchScriptLine& line : readBatchScriptLines(outputOf(path))) lines.emplace(line.script, std::move(line));
  return lines;
}

// A finished script's reason for failing, as its run alone would give it, without the grader's folders.
std::string batchFailure(const Options& o, const Check& check, const RunFolders& folders, const std::string& program,
                         const BatchScriptLine& line, const fs::path& outputs) {
  if (line.status == BatchStatus::Passed) return "";
  const int exitStatus = batchExitStatus(line.status);
  const std::string what = exitStatus < 0 ? std::string("stopped (") + batchStatusWord(line.status) + ")"
                                          : "exit status " + std::to_string(exitStatus);
  const std::string err = lastLine(outputOf(outputs / "stderr.txt"));
  return withoutGraderPaths(err.empty() ? what : what + ": " + err, o, check, folders, program);
}

// Runs the script checks `group` (one build, one set of options and limits) as one `asst4-headless
// --batch` in one confined child, so that the context and the shaders are made once. When the child
// ends inside a script (a crash, an exit, the time limit), the scripts before it are judged; that
// one is run alone in a child of its own (or, if it had the batch's whole time to itself, it timed
// out), and a new batch runs the rest. A script that stopped with an error the batch survived runs
// alone too, for its own reason.
void runBatches(const Options& o, const Build& build, const std::vector<CheckResult*>& group, Hangs& hangs,
                std::atomic<int>& batches) {
  size_t next = 0;
  while (next < group.size()) {
    const std::string stop = hangs.stop(build);
    if (!stop.empty()) {
      for (; next < group.size(); ++next) group[next]->reason = stop;
      return;
    }
    if (next + 1 == group.size()) {
      runCheck(o, build, *group[next]);
      hangs.note(build, *group[next++]);
      continue;
    }
    const RunFolders folders = makeRunFolders(o, fs::path(o.work) / ("batch-" + std::to_string(++batches)));
    const Check& first = *group[next]->check;
    const fs::path out = folders.run / "out";
    std::vector<std::string> argv{build.headless, "--out-dir", out.string()};
    argv.insert(argv.end(), first.options.begin(), first.options.end());
    argv.push_back("--batch");
    for (size_t i = next; i < group.size(); ++i) {
      const fs::path script = folders.input / (group[i]->check->name + ".txt");
      writeFile(script.string(), childScript(*group[i]->check, false));
      argv.push_back(script.string());
    }
    const SandboxResult r = runSubmission(o, first, argv, folders);
    const auto summary = readBatchSummary((folders.run / "stdout.txt").string());
    for (; next < group.size(); ++next) {  // the scripts it finished, in order
      CheckResult& result = *group[next];
      const auto line = summary.find(result.check->name);
      if (line == summary.end()) break;
      if (line->second.status != BatchStatus::Passed && line->second.status != BatchStatus::Failed) {
        // It stopped with an error inside the batch's process (an exception, say std::bad_alloc at
        // the memory limit), which the batch survives: alone, it gets the reason of its own run.
        runCheck(o, build, result);
        hangs.note(build, result);
        continue;
      }
      const fs::path outputs = out / result.check->name;
      result.seconds = line->second.milliseconds / 1000;
      result.confinement = confinementName(r.confinement);
      result.reason = batchFailure(o, *result.check, folders, build.headless, line->second, outputs);
      judgeScript(o, *result.check, outputs, result);
      result.passed = result.reason.empty() && result.failures.empty();
    }
    if (next == group.size()) return;
    CheckResult& ended = *group[next++];  // the script the child ended in
    if (r.end == SandboxResult::End::TimedOut && ended.check == &first) {
      ended.timedOut = true;
      ended.confinement = confinementName(r.confinement);
      ended.seconds = r.seconds;
      ended.reason = r.describe();
    } else {
      runCheck(o, build, ended);
    }
    hangs.note(build, ended);
  }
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
  if (o.uid == 0 || o.gid == 0)
    throw std::invalid_argument("--sandbox-user: the programs under test must not run as root");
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
  if (problem.empty()) {
    std::cerr << "asst4-grade: confinement: " << confinementLevels().describe() << "\n";
    // The uid level's child sees the machine's files as "others": the expected files, which this
    // grader makes, are locked away here; the checks and the reference's sources are the
    // installation's to lock (grading/instructor/grading.md, "Locking files down").
    if (confinementLevels().best == Confinement::Uid) {
      fs::create_directories(o.expected);
      lockDownForSandbox(o.expected);
    }
    return true;
  }
  std::cerr << "asst4-grade: cannot confine the programs under test: " << problem << ".\n";
  if (sandboxBuilt())
    std::cerr << "Grade on Linux with bubblewrap installed, or pass --unconfined to run them with limits only (only "
                 "for code you trust).\n";
  else
    std::cerr << "Pass --unconfined to grade your own code with limits only (make check does), or grade submissions "
                 "with an asst4-grade built from the instructor's tree, which has the sandbox.\n";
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

// The rubric of --rubric, else rubric.txt beside the first folder of checks, else the built-in one.
Rubric rubricFor(const Options& o) {
  if (!o.rubric.empty()) return loadRubric(o.rubric);
  if (!o.checkFolders.empty()) {
    fs::path folder = fs::absolute(o.checkFolders.front()).lexically_normal();
    if (folder.filename().empty()) folder = folder.parent_path();  // "public/" is "public"
    const fs::path beside = folder.parent_path() / "rubric.txt";
    if (fs::is_regular_file(beside)) return loadRubric(beside.string());
  }
  return builtInRubric();
}

// The builds the checks run on: --build N=DIR for Task N's checks, else the programs of --headless
// and --probe.
std::vector<Build> loadBuilds(Options& o) {
  std::vector<Build> builds;
  for (const auto& spec : o.builds) builds.push_back(readBuild(spec));
  if (!o.headless.empty() || !o.probe.empty()) {
    if (o.headless.empty() || o.probe.empty()) throw CheckError("--headless and --probe go together");
    Build b;
    b.headless = fs::absolute(o.headless).string();
    b.probe = fs::absolute(o.probe).string();
    b.about = "the programs " + b.headless + " and " + b.probe;
    b.notBuilt = readNotBuilt(o.notBuilt);
    b.notBuiltProbe = b.notBuilt;
    builds.push_back(b);
  }
  return builds;
}

const Build& buildFor(const std::vector<Build>& builds, const Check& check) {
  for (const auto& b : builds)
    if (b.task == check.task) return b;
  for (const auto& b : builds)
    if (b.task == 0) return b;
  throw CheckError("no build for Task " + std::to_string(check.task) + "'s checks (" + check.name + "): give --build " +
                   std::to_string(check.task) + "=DIR, or --headless and --probe");
}

// Runs one build's checks: the probes one child each, the script checks one batch child per set of
// options and limits.
void runBuild(const Options& o, const std::vector<Build>& builds, const Build& build, std::vector<CheckResult>& results,
              Hangs& hangs, std::atomic<int>& batches) {
  std::vector<std::pair<std::string, std::vector<CheckResult*>>> groups;  // in the checks' order
  for (auto& r : results) {
    if (&buildFor(builds, *r.check) != &build) continue;
    // Probes, checks of a build that was not made, and every check of the window program (which
    // replays one script a run: no --batch) run one child each.
    if (!r.check->probe.empty() || !notBuiltReason(build, *r.check).empty() || o.display) {
      const std::string stop = hangs.stop(build);
      if (stop.empty())
        runCheck(o, build, r);
      else
        r.reason = stop;
      hangs.note(build, r);
      continue;
    }
    std::ostringstream key;
    for (const auto& option : r.check->options) key << option << ' ';
    key << '\n' << r.check->timeoutSeconds << '\n';
    for (const auto& limit : r.check->limits) key << limit << ' ';
    auto group = std::find_if(groups.begin(), groups.end(), [&](const auto& g) { return g.first == key.str(); });
    if (group == groups.end()) group = groups.insert(groups.end(), {key.str(), {}});
    group->second.push_back(&r);
  }
  for (const auto& group : groups) runBatches(o, build, group.second, hangs, batches);
}

// Runs every check on its build, o.jobs builds at once (each on a thread of its own, its checks one
// after another; the build with the most checks first). Each thread writes only its own build's
// results. The window program's checks (--display) run one at a time, as one window at a time is
// what the display is sure to take.
// `results` holds one result per check (its check and build set); the grader's own failure
// (an exception) leaves the results of the checks run before it, and is thrown again at the end.
void runAll(const Options& o, const std::vector<Build>& builds, std::vector<CheckResult>& results) {
  std::atomic<int> batches{0};
  std::vector<const Build*> order;
  std::map<const Build*, size_t> checksOf;
  for (const auto& r : results) ++checksOf[&buildFor(builds, *r.check)];
  for (const auto& b : builds) order.push_back(&b);
  std::stable_sort(order.begin(), order.end(),
                   [&](const Build* a, const Build* b) { return checksOf[a] > checksOf[b]; });
  const size_t threads =
      std::max<size_t>(1, o.display ? 1 : std::min(order.size(), static_cast<size_t>(std::max(1, o.jobs))));
  Hangs hangs(threads);
  std::atomic<size_t> next{0};
  std::mutex failure;
  std::exception_ptr first;
  auto work = [&] {
    for (size_t i; (i = next++) < order.size();) {
      try {
        runBuild(o, builds, *order[i], results, hangs, batches);
      } catch (...) {
        const std::lock_guard<std::mutex> hold(failure);
        if (!first) first = std::current_exception();
      }
    }
  };
  std::vector<std::thread> pool;
  for (size_t t = 1; t < threads; ++t) pool.emplace_back(work);
  work();
  for (auto& t : pool) t.join();
  if (first) std::rethrow_exception(first);
}

// Runs every check and writes the report: kAllPassed, kSomeFailed, or kGraderFailed when the
// grader failed on the way (the report then holds the checks run before, and the error). Throws
// (bad input) only before the first check runs.
int gradeAll(Options& o, const std::vector<Check>& checks, const Rubric& rubric) {
  if (o.out.empty()) throw CheckError("grading needs --out");
  const std::vector<Build> builds = loadBuilds(o);
  for (const auto& c : checks) buildFor(builds, c);
  if (!announceConfinement(o)) return kBadInput;
  GradeReport report;
  report.rubric = rubric;
  report.confined = !o.unconfined;
  report.identityOnly = !o.unconfined && confinementLevels().best == Confinement::Uid;
  report.notes = o.notes;
  report.couldSee = o.couldSee;
  report.publicOnly = std::none_of(checks.begin(), checks.end(), [](const Check& c) { return !c.isPublic; });
  o.othersSeeFiles = report.identityOnly;
  for (const auto& b : builds) {
    report.notBuilt.insert(b.notBuilt.begin(), b.notBuilt.end());
    report.notBuilt.insert(b.notBuiltProbe.begin(), b.notBuiltProbe.end());
  }
  ReportFolder folder(o.out, o.othersSeeFiles);
  o.out = folder.path();
  o.reportFiles = folder.staging();
  o.report = &folder;
  if (o.work.empty()) o.work = (fs::path(o.reportFiles) / "runs").string();  // OUT/runs once committed
  o.work = fs::absolute(o.work).string();
  if (o.othersSeeFiles) {  // the runs pass through it to their own folders; nobody lists it
    fs::create_directories(o.work);
    fs::permissions(o.work, fs::perms::owner_all | fs::perms::group_exec | fs::perms::others_exec);
  }
  report.results.resize(checks.size());
  for (size_t i = 0; i < checks.size(); ++i) {
    report.results[i].check = &checks[i];
    report.results[i].build = buildFor(builds, checks[i]).about;
  }
  try {
    for (const auto& c : checks) ensureExpected(o, c);
    makeShaderCache(o, checks);
    runAll(o, builds, report.results);
  } catch (const std::exception& e) {
    report.graderError = e.what();
    for (auto& r : report.results)
      if (!r.passed && r.reason.empty() && r.failures.empty())
        r.reason = "not run: the grader failed before this check";
  }
  int passed = 0;
  for (const auto& r : report.results) {
    passed += r.passed ? 1 : 0;
    std::cout << (r.passed ? "pass " : "FAIL ") << "task " << r.check->task << " " << r.check->name << "\n";
  }
  try {
    folder.commit(report);
  } catch (const std::exception& e) {
    std::cerr << "asst4-grade: " << e.what() << "\n";
    return kGraderFailed;
  }
  if (!report.graderError.empty()) {
    std::cerr << "asst4-grade: the grader failed: " << report.graderError << "\n(the report in " << o.out
              << " says so)\n";
    return kGraderFailed;
  }
  const Summary summary = summarize(report.results, report.rubric);
  for (const auto& p : summary.parts)
    std::cout << "part " << p.part->name << " (Task " << p.part->task << "): " << p.score << " of " << p.part->points
              << " points, " << p.passed << " of " << p.total << " checks passed\n";
  std::cout << "score " << summary.score << " / 100"
            << (report.publicOnly ? " from the public checks only (a grade runs more checks of each task)" : "") << ": "
            << passed << " of " << report.results.size() << " checks passed; report in " << o.out << "/report.md\n";
  return passed == static_cast<int>(report.results.size()) ? kAllPassed : kSomeFailed;
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  CLI::App cli("asst4-grade: run the check suite against a submission's built programs");
  cli.add_option("--checks", o.checkFolders, "folders of *.check files (a folder named private holds private checks)")
      ->required();
  cli.add_option("--headless", o.headless,
                 "the submission's asst4-headless (or asst4 with --display), for the checks without a --build");
  cli.add_flag("--display", o.display,
               "--headless is the window program, asst4, which replays each check in a window on DISPLAY "
               "(needs --unconfined: a confined run sees no X server)");
  cli.add_option("--probe", o.probe, "the submission's asst4-probe");
  cli.add_option("--reference", o.reference, "the reference asst4-headless, to make missing expected files");
  cli.add_option("--expected", o.expected, "the reference's files for state and image expectations")->required();
  cli.add_option("--out", o.out, "where report.md, report.json and failed frames go");
  cli.add_option("--work", o.work, "scratch folder for the runs (default OUT/runs)");
  cli.add_option("--not-built", o.notBuilt, "FILE<TAB>first error lines for task files that do not compile");
  cli.add_option("--build", o.builds,
                 "N=DIR: Task N's checks run on DIR's asst4-headless and asst4-probe (DIR/about.txt says what it "
                 "is built from, DIR/not-built.txt which files did not compile); repeatable");
  cli.add_option("--rubric", o.rubric,
                 "the rubric: each task's parts and their points (default: rubric.txt beside the first --checks "
                 "folder, else the handout's weights, one part per task)");
  cli.add_option("--signatures", o.signatures,
                 "the seeded mistakes' signatures (SIGNATURES/MISTAKE/what.txt and MISTAKE/CHECK/ outputs): a failed "
                 "check whose outputs are a mistake's is said to be what happens when it is made");
  cli.add_option("--keep-outputs", o.keepOutputs,
                 "copy each failed check's outputs into DIR/CHECK/ (how signatures are made)");
  cli.add_option("--only", o.only, "run only checks whose name contains this (or one of several, comma-separated)");
  cli.add_option("--timeout", o.timeout, "seconds per check, overriding the checks' own limits");
  cli.add_flag("--make-expected", o.makeExpected, "only make the expected files with --reference");
  cli.add_option("--limit", o.limits,
                 "NAME=VALUE over every check's limits: wall, cpu (seconds), memory, file (bytes, K/M/G), "
                 "processes, files (open files); repeatable");
  cli.add_flag("--unconfined", o.unconfined,
               "run the programs under test with limits only: no private file system view, no network namespace, "
               "not as another user. For your own code, or where confinement is not available");
  cli.add_option("--shader-cache", o.shaderCache,
                 "a folder for Mesa's shader cache: made by the reference's runs (with --reference) if it is not "
                 "made yet, then copied into each run of the submission's programs, which skip compiling shaders");
  cli.add_option("--note", o.notes, "a line for the top of the report (repeatable)");
  cli.add_option(
      "--could-see", o.couldSee,
      "what the programs under test could see, for the report (default: what the confinement level shows them)");
  cli.add_option("--jobs", o.jobs, "builds whose checks run at the same time (default 2)")->check(CLI::Range(1, 64));
  std::string user;
  cli.add_option("--sandbox-user", user,
                 "UID:GID the programs under test run as when the grader is root (default: a uid of its own per run)");
  try {
    cli.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return cli.exit(e) == 0 ? 0 : kBadInput;
  }
  try {
    parseUser(user, o);
    if (o.display && !o.unconfined) throw std::invalid_argument("--display needs --unconfined");
    SandboxLimits ignored;
    for (const auto& limit : o.limits) setSandboxLimit(ignored, limit);
  } catch (const std::invalid_argument& e) {
    std::cerr << "asst4-grade: " << e.what() << "\n";
    return kBadInput;
  }
  try {
    std::vector<Check> checks = loadAllChecks(o);
    const Rubric rubric = rubricFor(o);
    assignParts(rubric, checks,
                o.only.empty() && !o.makeExpected &&
                    std::any_of(checks.begin(), checks.end(), [](const Check& c) { return !c.isPublic; }));
    // The children run in folders of their own: every path they are given is absolute.
    o.expected = fs::absolute(o.expected).string();
    if (!o.shaderCache.empty()) o.shaderCache = fs::absolute(o.shaderCache).string();
    if (!o.reference.empty()) o.reference = fs::absolute(o.reference).string();
    if (!o.makeExpected) return gradeAll(o, checks, rubric);
    if (o.reference.empty()) throw CheckError("--make-expected needs --reference");
    for (const auto& c : checks) ensureExpected(o, c);
    makeShaderCache(o, checks);
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "asst4-grade: " << e.what() << "\n";
    return kBadInput;
  }
}
