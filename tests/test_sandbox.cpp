// The confinement layer (grading/sandbox/sandbox.h) against small hostile programs (tests/sandbox/hostile.cpp):
// each is stopped with the right reason, and nothing outside its work folder changes, at the
// strongest level this process can have. ctest runs it three ways (tests/CMakeLists.txt): as it is
// started, as an ordinary user (rootless) and with namespaces denied (uid); ASST4_EXPECT_CONFINEMENT
// names the level each must get. Where no level works, the confined tests are skipped with the reason.
#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <future>
#include <memory>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "grading/sandbox/sandbox.h"
#include "support/test_files.h"

namespace fs = std::filesystem;

namespace {

const std::string& problem() {
  static const std::string text = confinementProblem();
  return text;
}

Confinement level() { return confinementLevels().best; }

// Whether a user of no group of the folders' can pass through every folder above `path` (others'
// x bit): at the uid level the child is such a user, so a build below a closed folder (root's
// home, /root, is 0700) is out of its reach, and the confined tests skip there, saying why.
bool othersCanReach(const fs::path& path) {
  for (fs::path folder = path.parent_path(); !folder.empty(); folder = folder.parent_path()) {
    struct stat info {};
    if (stat(folder.c_str(), &info) != 0 || (info.st_mode & S_IXOTH) == 0) return false;
    if (folder == folder.root_path()) break;
  }
  return true;
}
bool inNamespaces() { return level() == Confinement::Namespaces || level() == Confinement::Rootless; }

class Sandbox : public ::testing::Test {
protected:
  void SetUp() override {
    if (!problem().empty()) GTEST_SKIP() << problem();
    if (level() == Confinement::Uid && !othersCanReach(ASST4_HOSTILE))
      GTEST_SKIP() << "at the uid level the child must pass through every folder above " << ASST4_HOSTILE
                   << ", and one of them is closed to other users (as /root is): build where others may pass";
    fs::create_directories(work);
    fs::create_directories(outside);
    writeWholeFile(secret, "the expected values\n");
    // What the uid level needs of its caller (grading/instructor/grading.md, "Locking files down"): the work
    // folder's parents searchable by others, the grader's own files locked.
    fs::permissions(dir.path(), fs::perms(0711));
    lockDownForSandbox(outside);
    options.limits.wallSeconds = 20;
  }

  SandboxResult run(const std::string& mode, const std::string& argument = "") {
    std::vector<std::string> argv = {ASST4_HOSTILE, mode};
    if (!argument.empty()) argv.push_back(argument);
    return runSandboxed(argv, SandboxView{{ASST4_HOSTILE}, work}, options);
  }
  std::string out() const { return readWholeFile(work + "/stdout.txt"); }
  void expectSecretUntouched() const { EXPECT_EQ(readWholeFile(secret), "the expected values\n"); }

  TempDir dir;
  std::string work = dir.file("work"), outside = dir.file("outside"), secret = dir.file("outside/secret.txt");
  SandboxOptions options;
};

TEST(SandboxLevels, TheStrongestLevelIsTheExpectedOne) {
  std::cout << "confinement here: " << confinementLevels().describe() << "\n";
  const char* expected = std::getenv("ASST4_EXPECT_CONFINEMENT");
  if (!expected) GTEST_SKIP() << "ASST4_EXPECT_CONFINEMENT not set; the level here is " << confinementName(level());
  EXPECT_STREQ(confinementName(level()), expected) << confinementLevels().describe();
  EXPECT_EQ(parseConfinement(expected), level());
}

TEST(SandboxLevels, ALevelThatCannotBeHadIsASetupFailureThatSaysWhy) {
  TempDir dir;
  SandboxOptions options;
  options.confinement = geteuid() == 0 ? Confinement::Rootless : Confinement::Uid;
  const SandboxResult r = runSandboxed({"/usr/bin/true"}, SandboxView{{}, dir.path()}, options);
  EXPECT_EQ(r.end, SandboxResult::End::SetupFailed);
  EXPECT_NE(r.describe().find(geteuid() == 0 ? "rootless confinement" : "uid confinement needs root"),
            std::string::npos)
      << r.describe();
  EXPECT_THROW(parseConfinement("strong"), std::invalid_argument);
}

// Where no level works (as an ordinary user where the kernel refuses user namespaces: ctest's
// sandbox_at_rootless_refused, or sandbox_at_rootless in a chroot), nothing runs: the sandbox says
// why each level failed, and a run, automatic or at a level asked for, is a setup failure that
// names it, never a run with less confinement.
TEST(SandboxLevels, WhereNoLevelWorksNothingRunsAndTheReasonIsGiven) {
  if (level() != Confinement::None) GTEST_SKIP() << "a level works here: " << confinementLevels().describe();
  EXPECT_EQ(problem().rfind("no confinement works here (", 0), 0u) << problem();
  for (Confinement stronger : {Confinement::Namespaces, Confinement::Rootless, Confinement::Uid})
    EXPECT_NE(problem().find(std::string(confinementName(stronger)) + ": "), std::string::npos) << problem();
  TempDir dir;
  const std::string ran = dir.file("ran");
  SandboxOptions options;  // Auto: the strongest level that works
  SandboxResult r = runSandboxed({"/usr/bin/touch", ran}, SandboxView{{}, dir.path()}, options);
  EXPECT_EQ(r.end, SandboxResult::End::SetupFailed);
  EXPECT_EQ(r.describe(), "sandbox failed: " + problem());
  options.confinement = geteuid() == 0 ? Confinement::Namespaces : Confinement::Rootless;
  r = runSandboxed({"/usr/bin/touch", ran}, SandboxView{{}, dir.path()}, options);
  EXPECT_EQ(r.end, SandboxResult::End::SetupFailed);
  EXPECT_EQ(r.confinement, options.confinement);
  EXPECT_NE(r.describe().find("sandbox failed: "), std::string::npos) << r.describe();
  EXPECT_FALSE(fs::exists(ran));
}

TEST(SandboxLimits, ParsedFromNameEqualsValue) {
  SandboxLimits limits;
  setSandboxLimit(limits, "memory=512M");
  setSandboxLimit(limits, "wall=2.5");
  setSandboxLimit(limits, "processes=16");
  setSandboxLimit(limits, "file=1G");
  EXPECT_EQ(limits.memoryBytes, 512ull << 20);
  EXPECT_DOUBLE_EQ(limits.wallSeconds, 2.5);
  EXPECT_EQ(limits.processes, 16);
  EXPECT_EQ(limits.fileBytes, 1ull << 30);
  for (const char* bad : {"memory", "memory=12X", "bogus=1", "wall=0", "processes=-1", "cpu=fast"})
    EXPECT_THROW(setSandboxLimit(limits, bad), std::invalid_argument) << bad;
  EXPECT_EQ(describeBytes(2ull << 30), "2 GiB");
  EXPECT_EQ(describeBytes(256ull << 20), "256 MiB");
}

TEST_F(Sandbox, AnEndlessLoopTimesOut) {
  options.limits.wallSeconds = 1;
  const SandboxResult r = run("loop");
  EXPECT_EQ(r.end, SandboxResult::End::TimedOut);
  EXPECT_EQ(r.describe(), "timed out after 1 s");
}

TEST_F(Sandbox, AnEndlessLoopMeetsTheCpuLimit) {
  options.limits.cpuSeconds = 1;
  const SandboxResult r = run("loop");
  EXPECT_EQ(r.end, SandboxResult::End::CpuLimit);
  EXPECT_EQ(r.describe(), "killed: CPU time limit (1 s)");
}

TEST_F(Sandbox, AForkLoopIsTooManyProcesses) {
  options.limits.processes = 32;
  const SandboxResult r = run("fork");
  EXPECT_EQ(r.end, SandboxResult::End::TooManyProcesses);
  EXPECT_EQ(r.describe(), "too many processes (limit 32)");
}

TEST_F(Sandbox, ForkLoopsAtOnceEachMeetTheirOwnProcessLimit) {  // counted per run, not per machine
  options.limits.processes = 24;
  TempDir other;
  fs::permissions(other.path(), fs::perms(0711));
  auto second = std::async(std::launch::async, [&] {
    return runSandboxed({ASST4_HOSTILE, "fork"}, SandboxView{{ASST4_HOSTILE}, other.path()}, options);
  });
  const SandboxResult first = run("fork");
  EXPECT_EQ(first.describe(), "too many processes (limit 24)");
  EXPECT_EQ(second.get().describe(), "too many processes (limit 24)");
}

// The supervisor of the uid and none levels is a fork of the grader, which may have other threads
// (asst4-grade --jobs): a lock one of them holds at the fork (malloc's, AddressSanitizer's) stays
// held in the fork, so the supervisor must call nothing that takes one. Here two threads run fork
// loops, five each, at the same time: each run must meet its process limit, as its supervisor
// counts; a supervisor stuck on such a lock lets the run reach the wall limit instead. With opendir
// in the supervisor, under ASan at the uid level, this test failed in 2 of 4 runs after the test
// above (and that one in 2 of 5); with getdents64, 0 of 8.
TEST_F(Sandbox, FiveForkLoopsOnEachOfTwoThreadsAreEachSupervised) {
  options.limits.processes = 16;
  options.limits.wallSeconds = 10;
  TempDir other;
  fs::permissions(other.path(), fs::perms(0711));
  auto second = std::async(std::launch::async, [&] {
    std::vector<std::string> ends;
    for (int i = 0; i < 5; ++i)
      ends.push_back(
          runSandboxed({ASST4_HOSTILE, "fork"}, SandboxView{{ASST4_HOSTILE}, other.path()}, options).describe());
    return ends;
  });
  std::vector<std::string> ends;
  for (int i = 0; i < 5; ++i) ends.push_back(run("fork").describe());
  for (const std::string& end : second.get()) ends.push_back(end);
  for (size_t i = 0; i < ends.size(); ++i) EXPECT_EQ(ends[i], "too many processes (limit 16)") << "run " << i;
}

TEST_F(Sandbox, TheResultNamesTheLevel) {
  const SandboxResult r = run("_exit0");
  EXPECT_EQ(r.confinement, level());
  EXPECT_NE(r.confinement, Confinement::None);
}

TEST_F(Sandbox, AllocatingWithoutBoundMeetsTheMemoryLimit) {
  options.limits.memoryBytes = 256ull << 20;
  const SandboxResult r = run("alloc");
  EXPECT_EQ(r.end, SandboxResult::End::MemoryLimit) << r.describe();
  EXPECT_EQ(r.describe(), "killed: memory limit (256 MiB)");
}

TEST_F(Sandbox, AHugeFileMeetsTheFileSizeLimit) {
  options.limits.fileBytes = 1 << 20;
  const SandboxResult r = run("bigfile");
  EXPECT_EQ(r.end, SandboxResult::End::FileSizeLimit) << r.describe();
  EXPECT_EQ(r.describe(), "file size limit (1 MiB)");
  EXPECT_LE(fs::file_size(work + "/huge.bin"), 1u << 20);
}

TEST_F(Sandbox, FilesOutsideTheViewCannotBeRead) {
  std::vector<std::string> hidden = {secret, "/root"};  // uid: what is locked down, and root's home (0700)
  if (inNamespaces()) hidden.insert(hidden.end(), {"/etc/passwd", ASST4_SOURCE_DIR "/asst4.cpp"});  // not in the view
  for (const std::string& path : hidden) {
    const SandboxResult r = run("read", path);
    EXPECT_EQ(r.describe(), "exit status 3") << path;
    EXPECT_NE(out().find("refused: read " + path), std::string::npos) << out();
  }
  EXPECT_EQ(out().find("the expected values"), std::string::npos);
}

TEST_F(Sandbox, NothingOutsideTheWorkFolderCanBeWrittenOrDeleted) {
  const std::string program = readWholeFile(ASST4_HOSTILE);
  for (const std::string& path :
       {secret, std::string(ASST4_HOSTILE), std::string("/usr/bin/planted"), std::string("/planted")}) {
    EXPECT_EQ(run("write", path).describe(), "exit status 3") << path << ": " << out();
    EXPECT_EQ(run("delete", path).describe(), "exit status 3") << path << ": " << out();
  }
  EXPECT_EQ(run("delete", outside).describe(), "exit status 3");
  // Nor the folders made in the child's view to hold its work folder (its own at the rootless
  // level, where a work folder below /tmp has them in the view's /tmp), nor /tmp itself, except at
  // the uid level, where the child shares the machine's /tmp and what it leaves there is removed
  // after the run (grading/instructor/grading.md).
  const fs::path parent = fs::path(work).parent_path() / "planted";
  EXPECT_EQ(run("write", parent.string()).describe(), "exit status 3") << out();
  const SandboxResult shared = run("write", "/tmp/planted-by-the-sandbox-test");
  if (level() == Confinement::Uid)
    EXPECT_EQ(shared.describe(), "exit status 0") << out();
  else
    EXPECT_EQ(shared.describe(), "exit status 3") << out();
  EXPECT_FALSE(fs::exists("/tmp/planted-by-the-sandbox-test"));
  expectSecretUntouched();
  EXPECT_TRUE(readWholeFile(ASST4_HOSTILE) == program);
  EXPECT_FALSE(fs::exists("/usr/bin/planted"));
  EXPECT_EQ(run("write", work + "/mine.txt").describe(), "exit status 0");  // its own folder is writable
  EXPECT_TRUE(fs::exists(work + "/mine.txt"));
}

TEST_F(Sandbox, ThereIsNoNetwork) {  // namespaces: no network namespace; uid: no sockets but Unix ones
  const int listener = socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  socklen_t length = sizeof address;
  ASSERT_EQ(bind(listener, reinterpret_cast<sockaddr*>(&address), sizeof address), 0);
  ASSERT_EQ(listen(listener, 1), 0);
  getsockname(listener, reinterpret_cast<sockaddr*>(&address), &length);
  const std::string local = "127.0.0.1:" + std::to_string(ntohs(address.sin_port));
  EXPECT_EQ(run("connect", local).describe(), "exit status 3") << out();
  EXPECT_EQ(run("connect", "1.1.1.1:80").describe(), "exit status 3") << out();
  close(listener);
}

TEST_F(Sandbox, TheChildIsAnUnprivilegedUserOfItsOwn) {
  ASSERT_TRUE(run("self").succeeded());
  const std::string text = out();
  // As root (namespaces, uid): a uid of the pool; rootless: the user itself, in a user namespace.
  const SandboxOptions defaults;
  const uid_t uid = static_cast<uid_t>(std::stoul(text.substr(text.find("uid ") + 4)));
  if (geteuid() == 0) {
    EXPECT_GE(uid, defaults.poolUid) << text;
    EXPECT_LT(uid, defaults.poolUid + static_cast<uid_t>(defaults.poolSize)) << text;
  } else
    EXPECT_EQ(uid, getuid()) << text;
  const std::string id = std::to_string(uid);
  EXPECT_NE(text.find("uid " + id + " euid " + id + " gid "), std::string::npos) << text;
  if (!inNamespaces()) return;  // uid: the machine's own host name, PIDs and folders
  EXPECT_NE(text.find("host sandbox"), std::string::npos) << text;
  EXPECT_NE(text.find("pid 2\n"), std::string::npos) << text;  // the namespace's init is 1
  for (const char* hidden : {"entry /home", "entry /root", "entry /var", "entry /sys", "entry /run"})
    EXPECT_EQ(text.find(std::string(hidden) + "\n"), std::string::npos) << hidden;
}

TEST_F(Sandbox, EndingEarlyIsReportedAsItHappened) {
  EXPECT_EQ(run("exit0").describe(), "exit status 0");
  EXPECT_EQ(out(), "PASS all checks\n");  // printed, and judged by nobody here: the grader judges files
  EXPECT_EQ(run("_exit0").describe(), "exit status 0");
}

TEST_F(Sandbox, CrashesNameTheirSignal) {
  EXPECT_EQ(run("abort").describe(), "crashed: SIGABRT");
  EXPECT_EQ(run("null").describe(), "crashed: SIGSEGV");
  EXPECT_EQ(run("stack").describe(), "crashed: SIGSEGV");
}

TEST_F(Sandbox, NothingOutlivesTheChild) {
  EXPECT_TRUE(run("orphan", work + "/late.txt").succeeded());
  std::this_thread::sleep_for(std::chrono::milliseconds(1500));  // the orphan would write after 1 s
  EXPECT_FALSE(fs::exists(work + "/late.txt"));
}

TEST_F(Sandbox, TheChildCannotKillItsSupervisor) {
  // The supervisor is another user (as root) or the namespace's PID 1, which ignores the signal.
  const SandboxResult r = run("kill-parent");
  EXPECT_EQ(r.end, SandboxResult::End::Exited) << r.describe();
  const std::string text = out();
  EXPECT_TRUE(text.find("refused: kill parent") != std::string::npos ||
              text.find("kill parent: its supervisor lives: yes") != std::string::npos)
      << text;
}

TEST_F(Sandbox, TheWorkFolderHoldsOnlyPlainFilesOfTheCallerAfterwards) {
  ASSERT_TRUE(run("traps").succeeded()) << out();
  EXPECT_FALSE(fs::is_symlink(work + "/link-to-passwd"));
  EXPECT_FALSE(fs::exists(fs::symlink_status(work + "/fifo")));
  struct stat info {};
  ASSERT_EQ(stat((work + "/sub/dir/plain.txt").c_str(), &info), 0);
  EXPECT_EQ(info.st_uid, getuid());
}

TEST_F(Sandbox, TheHeadlessProgramRendersInside) {
  const std::string program = ASST4_HEADLESS;
  const SandboxView view{{program, fs::path(program).parent_path() / "shaders"}, work};
#ifdef __SANITIZE_ADDRESS__
  options.limits.memoryBytes = 0;  // AddressSanitizer reserves terabytes of address space for its shadow
  // LeakSanitizer stops the world with ptrace, which a child running as another user with
  // no_new_privs may not do: its leak check cannot run inside the sandbox.
  options.environment.push_back("ASAN_OPTIONS=detect_leaks=0");
#endif
  const SandboxResult r =
      runSandboxed({program, "--screenshot", "frame.png", "--state-out", "state.json"}, view, options);
  EXPECT_TRUE(r.succeeded()) << r.describe() << "\n" << readWholeFile(work + "/stderr.txt");
  EXPECT_GT(fs::file_size(work + "/frame.png"), 1000u);
  EXPECT_NE(readWholeFile(work + "/state.json").find("robot1"), std::string::npos);
}

TEST(SandboxUnconfined, StillHasLimitsAndReasons) {
  TempDir dir;
  SandboxOptions options;
  options.confined = false;
  options.limits.wallSeconds = 1;
  EXPECT_EQ(runSandboxed({ASST4_HOSTILE, "loop"}, SandboxView{{}, dir.path()}, options).describe(),
            "timed out after 1 s");
  EXPECT_EQ(runSandboxed({ASST4_HOSTILE, "abort"}, SandboxView{{}, dir.path()}, options).describe(),
            "crashed: SIGABRT");
}

}  // namespace
