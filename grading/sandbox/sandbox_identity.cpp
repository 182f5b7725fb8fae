// The sandbox's identities (sandbox_internal.h): a uid of the pool per run, held by a lock file
// in a folder only root can write, so that two runs at once never share a uid (the process count
// and "kill every process of the uid" rely on it); and the lock-down of files the uid level's
// child must not reach.
#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <thread>

#include "grading/sandbox/sandbox_internal.h"

namespace fs = std::filesystem;

namespace {

// /run/asst4-sandbox (or /tmp/asst4-sandbox-locks where /run cannot hold it), root's own, mode 0700.
std::string lockFolder() {
  std::string folder = "/run/asst4-sandbox";
  if (mkdir(folder.c_str(), 0700) != 0 && errno != EEXIST) {
    folder = "/tmp/asst4-sandbox-locks";
    if (mkdir(folder.c_str(), 0700) != 0 && errno != EEXIST)
      throw std::runtime_error("sandbox: cannot make " + folder + ": " + std::strerror(errno));
  }
  struct stat info {};
  if (lstat(folder.c_str(), &info) != 0 || !S_ISDIR(info.st_mode) || info.st_uid != 0 || (info.st_mode & 0077) != 0)
    throw std::runtime_error("sandbox: " + folder + " is not a folder of root's with mode 0700");
  return folder;
}

int openLock(const std::string& folder, uid_t uid) {
  const std::string path = folder + "/uid-" + std::to_string(uid) + ".lock";
  const int fd = open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC | O_NOFOLLOW, 0600);
  if (fd < 0) throw std::runtime_error("sandbox: cannot open " + path + ": " + std::strerror(errno));
  return fd;
}

}  // namespace

UidLease::UidLease(const SandboxOptions& options) {
  const std::string folder = lockFolder();
  if (options.uid != 0) {  // exactly this uid: wait for it
    uid = options.uid;
    gid = options.gid != 0 ? options.gid : options.uid;
    lockFd_ = openLock(folder, uid);
    flock(lockFd_, LOCK_EX);
  } else {
    const int size = std::max(1, options.poolSize);
    const int first = static_cast<int>(getpid() % size);
    for (int i = 0; i < size && lockFd_ < 0; ++i) {
      const uid_t candidate = options.poolUid + static_cast<uid_t>((first + i) % size);
      const int fd = openLock(folder, candidate);
      if (flock(fd, LOCK_EX | LOCK_NB) == 0) {
        lockFd_ = fd;
        uid = candidate;
      } else
        close(fd);
    }
    if (lockFd_ < 0) {  // every uid busy: wait for one
      uid = options.poolUid + static_cast<uid_t>(first);
      lockFd_ = openLock(folder, uid);
      flock(lockFd_, LOCK_EX);
    }
    gid = uid;
  }
  endEveryTaskOf(uid);  // what an earlier grader, killed mid-run, left behind
  removeLeftoversOf(uid);
}

UidLease::~UidLease() {
  if (lockFd_ >= 0) close(lockFd_);  // closing releases the lock
}

void endEveryTaskOf(uid_t uid) {
  for (int attempt = 0; attempt < 500; ++attempt) {
    if (countTasks(TaskCount::User, uid, 1) == 0) return;
    killUser(uid);
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
}

void removeLeftoversOf(uid_t uid) {
  for (const char* shared : {"/tmp", "/var/tmp", "/dev/shm"}) {
    std::error_code error;
    for (fs::directory_iterator it(shared, error), end; !error && it != end; it.increment(error)) {
      struct stat info {};
      if (lstat(it->path().c_str(), &info) == 0 && info.st_uid == uid) {
        std::error_code ignored;
        fs::remove_all(it->path(), ignored);
      }
    }
  }
}
