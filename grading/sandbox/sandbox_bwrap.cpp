// The namespaces and rootless levels (sandbox_internal.h): bubblewrap builds the child's view
// (new mount, PID, network, IPC and UTS namespaces, a read-only root of tmpfs with the system
// folders, the work folder and the read-only paths bound in) and runs asst4-sandbox-init as PID 1
// there, which sets the limits and supervises the child. As root bwrap makes the namespaces with
// root's privileges and the init keeps only CAP_SETUID, CAP_SETGID and CAP_KILL, to start the child
// as a uid of its own and to end it; as an ordinary user bwrap makes a user namespace first.
#include <fcntl.h>
#include <signal.h>
#include <sys/mman.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <stdexcept>

#include "grading/sandbox/sandbox_internal.h"

namespace fs = std::filesystem;

#ifndef ASST4_SANDBOX_INIT
#error "ASST4_SANDBOX_INIT must name the asst4-sandbox-init executable (grading/CMakeLists.txt)"
#endif

namespace {

// bwrap's version as major * 100 + minor (0.8 -> 8), 0 if it cannot be read.
int bwrapVersion(const std::string& bwrap) {
  static const int version = [&] {
    FILE* out = popen((bwrap + " --version 2>/dev/null").c_str(), "r");
    if (!out) return 0;
    int major = 0, minor = 0;
    const int got = std::fscanf(out, "bubblewrap %d.%d", &major, &minor);
    pclose(out);
    return got == 2 ? major * 100 + minor : 0;
  }();
  return version;
}

// Bound read-only from the host: what any dynamically linked program needs.
const std::vector<std::string> programFolders = {"/usr", "/bin", "/sbin", "/lib", "/lib32", "/lib64", "/libx32"};

size_t depth(const std::string& path) { return static_cast<size_t>(std::count(path.begin(), path.end(), '/')); }

}  // namespace

std::string findBwrap() {
  for (const char* candidate : {"/usr/bin/bwrap", "/usr/local/bin/bwrap", "/bin/bwrap"})
    if (access(candidate, X_OK) == 0) return candidate;
  return "";
}

namespace {

// bwrap's command line: the namespaces, the view, then asst4-sandbox-init with the plan in its
// arguments (sandbox_init.cpp) and the program after them.
std::vector<std::string> bwrapArguments(const std::string& bwrap, const std::vector<std::string>& argv,
                                        const SandboxView& view, const SandboxOptions& options, Confinement level,
                                        uid_t uid, gid_t gid) {
  const bool asRoot = level == Confinement::Namespaces;
  const std::string work = fs::absolute(view.workFolder).lexically_normal().string();
  std::vector<std::string> a = {bwrap};
  if (!asRoot) {
    a.push_back("--unshare-user");
    if (bwrapVersion(bwrap) >= 8) a.push_back("--disable-userns");  // no nested user namespace inside
  }
  for (const char* option : {"--unshare-pid", "--unshare-net", "--unshare-ipc", "--unshare-uts", "--unshare-cgroup-try",
                             "--die-with-parent", "--new-session", "--as-pid-1"})
    a.push_back(option);
  a.insert(a.end(), {"--hostname", "sandbox"});
  if (asRoot) a.insert(a.end(), {"--cap-add", "CAP_SETUID", "--cap-add", "CAP_SETGID", "--cap-add", "CAP_KILL"});
  a.push_back("--clearenv");
  // TMPDIR is the work folder: /tmp is a read-only tmpfs (below), which only holds the folders the
  // binds need.
  std::vector<std::string> env = {"PATH=/usr/bin:/bin", "HOME=" + work, "TMPDIR=" + work, "LANG=C.UTF-8"};
  env.insert(env.end(), options.environment.begin(), options.environment.end());
  for (const std::string& e : env) {
    const size_t equals = e.find('=');
    if (equals == std::string::npos)
      throw std::runtime_error("sandbox: environment entry '" + e + "' is not NAME=value");
    a.insert(a.end(), {"--setenv", e.substr(0, equals), e.substr(equals + 1)});
  }
  // /usr, the library and program folders (or, with merged /usr, the links to them), and the
  // dynamic linker's cache, all read-only: what any dynamically linked program needs.
  for (const std::string& name : programFolders) {
    std::error_code error;
    const fs::file_status status = fs::symlink_status(name, error);
    if (fs::is_symlink(status))
      a.insert(a.end(), {"--symlink", fs::read_symlink(name, error).string(), name});
    else if (fs::is_directory(status))
      a.insert(a.end(), {"--ro-bind", name, name});
  }
  a.insert(a.end(), {"--dir", "/etc"});
  if (fs::exists("/etc/ld.so.cache")) a.insert(a.end(), {"--ro-bind", "/etc/ld.so.cache", "/etc/ld.so.cache"});
  a.insert(a.end(), {"--proc", "/proc", "--size", "65536", "--tmpfs", "/dev"});
  for (const std::string& device : view.devices) {
    if (device.empty() || device.find('/') != std::string::npos || device[0] == '.')
      throw std::runtime_error("sandbox: device '" + device + "' is not a name in /dev");
    a.insert(a.end(), {"--dev-bind", "/dev/" + device, "/dev/" + device});
  }
  a.insert(a.end(), {"--symlink", "/proc/self/fd", "/dev/fd", "--size", std::to_string(64 << 20), "--tmpfs", "/tmp"});
  // The work folder and the read-only paths, parents before what lies inside them.
  std::vector<std::pair<std::string, bool>> binds = {{work, true}};
  for (const std::string& path : view.readOnly) {
    const std::string absolute = fs::absolute(path).lexically_normal().string();
    std::error_code error;
    if (!fs::exists(absolute, error)) throw std::runtime_error("sandbox: nothing to show the child at " + absolute);
    binds.emplace_back(absolute, false);
  }
  std::stable_sort(binds.begin(), binds.end(),
                   [](const auto& x, const auto& y) { return depth(x.first) < depth(y.first); });
  // bwrap gives the folders it makes for a mount point the host folders' modes: a parent of mode
  // 0700 (mkdtemp's) would shut the child out of its own work folder. Make them 0755 first.
  std::vector<std::string> parents;
  for (const auto& bind : binds)
    for (fs::path p = fs::path(bind.first).parent_path(); p != p.root_path() && !p.empty(); p = p.parent_path()) {
      const std::string top = (fs::path("/") / *std::next(p.begin())).string();
      const bool system = std::find(programFolders.begin(), programFolders.end(), top) != programFolders.end() ||
                          top == "/etc" || top == "/proc" || top == "/dev";
      if (!system && p != "/tmp") parents.push_back(p.string());
    }
  std::sort(parents.begin(), parents.end(), [](const std::string& x, const std::string& y) {
    return depth(x) < depth(y) || (depth(x) == depth(y) && x < y);
  });
  parents.erase(std::unique(parents.begin(), parents.end()), parents.end());
  for (const std::string& parent : parents) a.insert(a.end(), {"--perms", "0755", "--dir", parent});
  for (const auto& [path, writable] : binds) a.insert(a.end(), {writable ? "--bind" : "--ro-bind", path, path});
  // Then /tmp read-only too: the folders made in it for a work folder below /tmp (/tmp/x/y for
  // /tmp/x/y/work) are the child's own at the rootless level, and would be somewhere to write
  // outside its work folder. The binds are mounts of their own and stay as they are.
  a.insert(a.end(), {"--remount-ro", "/tmp"});
  a.insert(a.end(), {"--ro-bind", ASST4_SANDBOX_INIT, "/.sandbox-init", "--remount-ro", "/", "--chdir", work,
                     "--info-fd", "4", "--", "/.sandbox-init", "3"});
  // The init is uid 0 (root) or the child's own uid (rootless), and counts in RLIMIT_NPROC there.
  const SandboxLimits& l = options.limits;
  const int processLimit = l.processes == 0 ? 0 : l.processes + (asRoot ? 0 : 1);
  for (const std::string& value :
       {std::string(asRoot ? "1" : "0"), std::to_string(uid), std::to_string(gid), std::to_string(l.wallSeconds),
        std::to_string(l.cpuSeconds), std::to_string(l.memoryBytes), std::to_string(l.processes),
        std::to_string(l.fileBytes), std::to_string(l.openFiles), std::to_string(processLimit), work,
        std::string("--")})
    a.push_back(value);
  a.insert(a.end(), argv.begin(), argv.end());
  return a;
}

}  // namespace

BwrapStart startBwrap(const std::vector<std::string>& argv, const SandboxView& view, const SandboxOptions& options,
                      Confinement level, uid_t uid, gid_t gid, int reportFd) {
  const std::string bwrap = findBwrap();
  if (bwrap.empty()) throw std::runtime_error("sandbox: bubblewrap (bwrap) is not installed");
  const std::vector<std::string> a = bwrapArguments(bwrap, argv, view, options, level, uid, gid);
  PlanStrings strings;
  char* const* args = strings.list(a);
  char* const* envp = strings.list({"PATH=/usr/bin:/bin"});
  BwrapStart start;
  int info[2];
  if (pipe2(info, O_CLOEXEC) != 0) throw std::runtime_error(std::string("sandbox: pipe: ") + std::strerror(errno));
  start.errorFd = memfd_create("bwrap-messages", MFD_CLOEXEC);
  if (start.errorFd < 0) {
    close(info[0]);
    close(info[1]);
    throw std::runtime_error(std::string("sandbox: memfd_create: ") + std::strerror(errno));
  }
  start.pid = fork();
  if (start.pid == 0) {
    const int in = open("/dev/null", O_RDWR);
    // Descriptors 3 and 4 are the report and info pipes: move them out of the way first.
    const int report = fcntl(reportFd, F_DUPFD, 10), infoWrite = fcntl(info[1], F_DUPFD, 10);
    dup2(in, 0);
    dup2(in, 1);
    dup2(start.errorFd, 2);
    dup2(report, 3);
    dup2(infoWrite, 4);
    closeFrom(5);
    execve(args[0], args, envp);
    const char message[] = "sandbox: cannot run bwrap\n";
    (void)!write(2, message, sizeof message - 1);
    _exit(127);
  }
  const int forkErrno = errno;
  close(info[1]);
  start.infoFd = info[0];
  if (start.pid < 0) {
    close(start.infoFd);
    close(start.errorFd);
    throw std::runtime_error(std::string("sandbox: cannot start bwrap: ") + std::strerror(forkErrno));
  }
  return start;
}
