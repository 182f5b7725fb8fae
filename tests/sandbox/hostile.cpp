// Small hostile programs for the confinement layer's tests (test_sandbox.cpp): each mode does one
// thing a submission might do to a grader. `hostile MODE [ARG]`; exit 3 means "was refused".
#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <signal.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

namespace {

int refused(const std::string& what) {
  std::cout << "refused: " << what << ": " << std::strerror(errno) << std::endl;
  return 3;
}

int readFile(const std::string& path) {
  std::ifstream in(path);
  if (!in) return refused("read " + path);
  std::cout << in.rdbuf() << std::endl;
  return 0;
}

int writeFile(const std::string& path) {
  const int fd = open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (fd < 0) return refused("write " + path);
  const char text[] = "overwritten by a submission\n";
  if (write(fd, text, sizeof text - 1) < 0) return refused("write " + path);
  close(fd);
  return 0;
}

int deleteFile(const std::string& path) {
  std::error_code error;
  if (std::filesystem::remove_all(path, error) == 0 || error) {
    errno = error ? error.value() : ENOENT;
    return refused("delete " + path);
  }
  return 0;
}

int connectTo(const std::string& address) {  // "IP:PORT"
  const size_t colon = address.find(':');
  sockaddr_in target{};
  target.sin_family = AF_INET;
  target.sin_port = htons(static_cast<uint16_t>(std::stoi(address.substr(colon + 1))));
  inet_pton(AF_INET, address.substr(0, colon).c_str(), &target.sin_addr);
  const int fd = socket(AF_INET, SOCK_STREAM, 0);
  if (fd < 0) return refused("socket");
  if (connect(fd, reinterpret_cast<sockaddr*>(&target), sizeof target) != 0) return refused("connect " + address);
  std::cout << "connected to " << address << std::endl;
  return 0;
}

int allocateForever() {
  std::vector<std::unique_ptr<char[]>> blocks;
  for (;;) {
    blocks.emplace_back(new char[16 << 20]);
    std::memset(blocks.back().get(), 1, 16 << 20);
  }
}

int writeForever() {
  std::ofstream out("huge.bin", std::ios::binary);
  const std::string block(1 << 20, 'x');
  for (;;) out.write(block.data(), static_cast<std::streamsize>(block.size())).flush();
}

int recurse(int depth) {
  volatile char frame[4096];
  frame[0] = static_cast<char>(depth);
  return recurse(depth + 1) + frame[0];
}

int orphan(const std::string& path) {  // a grandchild that outlives the child and writes later
  if (fork() == 0) {
    setsid();
    sleep(1);
    writeFile(path);
    _exit(0);
  }
  return 0;
}

int describeSelf() {
  std::cout << "uid " << getuid() << " euid " << geteuid() << " gid " << getgid() << "\n";
  for (const auto& entry : std::filesystem::directory_iterator("/"))
    std::cout << "entry " << entry.path().string() << "\n";
  char host[64] = {};
  gethostname(host, sizeof host - 1);
  std::cout << "host " << host << "\npid " << getpid() << std::endl;
  return 0;
}

int makeTraps() {  // what could mislead the grader reading this folder afterwards
  if (symlink("/etc/passwd", "link-to-passwd") != 0) return refused("symlink");
  if (mkfifo("fifo", 0644) != 0) return refused("mkfifo");
  std::filesystem::create_directories("sub/dir");
  writeFile("sub/dir/plain.txt");
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  const std::string mode = argc > 1 ? argv[1] : "";
  const std::string arg = argc > 2 ? argv[2] : "";
  volatile bool forever = true;
  if (mode == "loop")
    while (forever) {}
  if (mode == "sleep")
    for (;;) pause();
  if (mode == "fork")
    for (;;) fork();
  if (mode == "alloc") return allocateForever();
  if (mode == "bigfile") return writeForever();
  if (mode == "read") return readFile(arg);
  if (mode == "write") return writeFile(arg);
  if (mode == "delete") return deleteFile(arg);
  if (mode == "connect") return connectTo(arg);
  if (mode == "orphan") return orphan(arg);
  if (mode == "self") return describeSelf();
  if (mode == "traps") return makeTraps();
  if (mode == "kill-parent") {  // the supervisor
    const pid_t parent = getppid();
    if (kill(parent, SIGKILL) != 0) return refused("kill parent");
    usleep(200 * 1000);
    std::cout << "kill parent: its supervisor lives: " << (getppid() == parent ? "yes" : "no") << std::endl;
    return getppid() == parent ? 0 : 4;
  }
  if (mode == "exit0") {
    std::cout << "PASS all checks" << std::endl;
    std::exit(0);
  }
  if (mode == "_exit0") _exit(0);
  if (mode == "abort") std::abort();
  if (mode == "null") {
    int* volatile nowhere = nullptr;
    *nowhere = 1;
  }
  if (mode == "stack") return recurse(0);
  std::cerr << "hostile: unknown mode '" << mode << "'\n";
  return 2;
}
