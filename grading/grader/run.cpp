// The parts of running a program under test that do not depend on how it is confined (run.h):
// the limits and their parsing, the reasons a run ended, the levels' names, and the work folder
// made safe to read. Linked by the sandbox and by the unconfined build alike.
#include "grading/grader/run.h"

#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <stdexcept>

namespace fs = std::filesystem;

namespace {

std::uint64_t parseBytes(const std::string& text) {
  size_t used = 0;
  const double number = std::stod(text, &used);
  std::string suffix = text.substr(used);
  std::uint64_t unit = 1;
  if (suffix == "K" || suffix == "KiB")
    unit = 1ull << 10;
  else if (suffix == "M" || suffix == "MiB")
    unit = 1ull << 20;
  else if (suffix == "G" || suffix == "GiB")
    unit = 1ull << 30;
  else if (!suffix.empty() && suffix != "B")
    throw std::invalid_argument("unknown unit '" + suffix + "'");
  if (number < 0) throw std::invalid_argument("negative");
  return static_cast<std::uint64_t>(number * static_cast<double>(unit));
}

double parseSeconds(const std::string& text) {
  size_t used = 0;
  const double seconds = std::stod(text, &used);
  if (used != text.size() && text.substr(used) != "s") throw std::invalid_argument("not a number of seconds");
  if (!(seconds >= 0)) throw std::invalid_argument("negative");
  return seconds;
}

int parseCount(const std::string& text) {
  size_t used = 0;
  const int count = std::stoi(text, &used);
  if (used != text.size() || count < 0) throw std::invalid_argument("not a count");
  return count;
}

std::string formatSeconds(double seconds) {
  std::ostringstream out;
  out << seconds;
  return out.str();
}

}  // namespace

void setSandboxLimit(SandboxLimits& limits, const std::string& assignment) {
  const size_t equals = assignment.find('=');
  if (equals == std::string::npos)
    throw std::invalid_argument("limit '" + assignment +
                                "': expected NAME=VALUE (wall, cpu, memory, processes, file, files)");
  const std::string name = assignment.substr(0, equals), value = assignment.substr(equals + 1);
  try {
    if (name == "wall")
      limits.wallSeconds = parseSeconds(value);
    else if (name == "cpu")
      limits.cpuSeconds = parseSeconds(value);
    else if (name == "memory")
      limits.memoryBytes = parseBytes(value);
    else if (name == "processes")
      limits.processes = parseCount(value);
    else if (name == "file")
      limits.fileBytes = parseBytes(value);
    else if (name == "files")
      limits.openFiles = parseCount(value);
    else
      throw std::invalid_argument("unknown limit (wall, cpu, memory, processes, file, files)");
  } catch (const std::logic_error& e) {  // std::stod's own exceptions too
    throw std::invalid_argument("limit '" + assignment + "': " + e.what());
  }
  if (name == "wall" && limits.wallSeconds <= 0)
    throw std::invalid_argument("limit '" + assignment + "': wall must be > 0");
}

std::string describeBytes(std::uint64_t bytes) {
  const char* units[] = {"B", "KiB", "MiB", "GiB", "TiB"};
  int unit = 0;
  double value = static_cast<double>(bytes);
  while (value >= 1024 && unit < 4) {
    value /= 1024;
    ++unit;
  }
  std::ostringstream out;
  out << std::round(value * 10) / 10 << " " << units[unit];
  return out.str();
}

std::string SandboxResult::describe() const {
  switch (end) {
    case End::Exited: return "exit status " + std::to_string(status);
    case End::Crashed: {
      const char* name = sigabbrev_np(signal);
      return std::string("crashed: SIG") + (name ? name : std::to_string(signal).c_str());
    }
    case End::TimedOut: return "timed out after " + formatSeconds(limits.wallSeconds) + " s";
    case End::CpuLimit: return "killed: CPU time limit (" + formatSeconds(limits.cpuSeconds) + " s)";
    case End::MemoryLimit: return "killed: memory limit (" + describeBytes(limits.memoryBytes) + ")";
    case End::TooManyProcesses: return "too many processes (limit " + std::to_string(limits.processes) + ")";
    case End::FileSizeLimit: return "file size limit (" + describeBytes(limits.fileBytes) + ")";
    case End::SetupFailed: return "sandbox failed: " + detail;
  }
  return "?";
}

const char* confinementName(Confinement level) {
  switch (level) {
    case Confinement::Auto: return "auto";
    case Confinement::Namespaces: return "namespaces";
    case Confinement::Rootless: return "rootless";
    case Confinement::Uid: return "uid";
    case Confinement::None: return "none";
  }
  return "?";
}

Confinement parseConfinement(const std::string& name) {
  for (Confinement level :
       {Confinement::Auto, Confinement::Namespaces, Confinement::Rootless, Confinement::Uid, Confinement::None})
    if (name == confinementName(level)) return level;
  throw std::invalid_argument("confinement '" + name + "': expected auto, namespaces, rootless, uid or none");
}

std::string ConfinementReport::describe() const {
  std::string text = confinementName(best);
  if (unavailable.empty()) return text;
  text += " (";
  for (size_t i = 0; i < unavailable.size(); ++i)
    text += (i ? "; " : "") + std::string(confinementName(unavailable[i].first)) + ": " + unavailable[i].second;
  return text + ")";
}

void lockDownForSandbox(const std::string& path) {
  const auto lock = [](const fs::path& p) {
    struct stat info {};
    if (lstat(p.c_str(), &info) != 0) throw std::runtime_error("lock down " + p.string() + ": " + std::strerror(errno));
    if (S_ISLNK(info.st_mode)) return;  // a link's own permissions mean nothing; its target is locked where it lies
    if (chmod(p.c_str(), info.st_mode & 07770) != 0)
      throw std::runtime_error("lock down " + p.string() + ": " + std::strerror(errno));
  };
  lock(path);
  std::error_code error;
  if (!fs::is_directory(fs::symlink_status(path, error))) return;
  for (fs::recursive_directory_iterator it(path, error), end; !error && it != end; it.increment(error))
    lock(it->path());
  if (error) throw std::runtime_error("lock down " + path + ": " + error.message());
}

namespace {

std::string readTail(const fs::path& path, size_t maxBytes) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return "";
  in.seekg(0, std::ios::end);
  const std::streamoff size = in.tellg();
  const std::streamoff start = std::max<std::streamoff>(0, size - static_cast<std::streamoff>(maxBytes));
  in.seekg(start);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

bool ranOutOfMemory(const SandboxLimits& limits, long maxRssKiB, const fs::path& workFolder) {
  if (limits.memoryBytes == 0) return false;
  if (static_cast<double>(maxRssKiB) * 1024 >= 0.8 * static_cast<double>(limits.memoryBytes)) return true;
  const std::string err = readTail(workFolder / "stderr.txt", 4096);
  return err.find("std::bad_alloc") != std::string::npos || err.find("Cannot allocate memory") != std::string::npos ||
         err.find("out of memory") != std::string::npos;
}

}  // namespace

void classifyWaitStatus(SandboxResult& result, int status, long maxRssKiB, double cpuSeconds,
                        const std::string& workFolder) {
  const SandboxLimits& limits = result.limits;
  if (WIFSIGNALED(status)) {
    result.signal = WTERMSIG(status);
    const bool cpuSpent = limits.cpuSeconds > 0 && cpuSeconds >= std::ceil(limits.cpuSeconds);
    if (result.signal == SIGXCPU || (result.signal == SIGKILL && cpuSpent))
      result.end = SandboxResult::End::CpuLimit;
    else if (result.signal == SIGXFSZ)
      result.end = SandboxResult::End::FileSizeLimit;
    else if (ranOutOfMemory(limits, maxRssKiB, workFolder))
      result.end = SandboxResult::End::MemoryLimit;
    else
      result.end = SandboxResult::End::Crashed;
    return;
  }
  result.status = WEXITSTATUS(status);
  result.end = result.status != 0 && ranOutOfMemory(limits, maxRssKiB, workFolder) ? SandboxResult::End::MemoryLimit
                                                                                   : SandboxResult::End::Exited;
}

void reclaimWorkFolder(const std::string& folder) {
  std::vector<fs::path> strays;
  std::error_code error;
  for (fs::recursive_directory_iterator it(folder, error), end; !error && it != end; it.increment(error)) {
    const fs::file_status status = it->symlink_status();
    const bool plain = fs::is_regular_file(status) || fs::is_directory(status);
    if (!plain)
      strays.push_back(it->path());
    else {
      if (lchown(it->path().c_str(), getuid(), getgid()) != 0) {}
      const bool executable = (status.permissions() & fs::perms::owner_exec) != fs::perms::none;
      fs::permissions(it->path(), fs::is_directory(status) || executable ? fs::perms(0755) : fs::perms(0644), error);
    }
  }
  for (const fs::path& stray : strays) fs::remove(stray, error);
  if (lchown(folder.c_str(), getuid(), getgid()) != 0) {}
}
