// Kills a part's writer while it writes: watches a folder (inotify) for the first part
// temporary created there (NAME.PID-N.tmp.exr, renderer/core/temporary_file.h), sends its
// writer, the PID in its name, SIGKILL at once and prints the temporary's name. The writer
// has then created the temporary but not yet renamed it to the part, and what it leaves is
// what a node that loses a task mid-write leaves.
//
// Usage: mapray_kill_writer DIR SECONDS
// Exit status: 0 killed, 1 nothing created in time, 2 bad arguments or a failed watch.
#include <poll.h>
#include <signal.h>
#include <sys/inotify.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <regex>
#include <string>

namespace {

// The writer's PID in a part temporary's name, or 0 if `name` is not one.
pid_t writer_of(const std::string& name) {
  static const std::regex temporary(R"(.*\.([0-9]+)-[0-9]+\.tmp\.exr)");
  std::smatch match;
  if (!std::regex_match(name, match, temporary)) return 0;
  return pid_t(std::strtol(match[1].str().c_str(), nullptr, 10));
}

// Reads the events waiting on `fd`; kills the writer of the first temporary among them and
// returns its name ("" if there is none).
std::string kill_first_writer(int fd) {
  alignas(inotify_event) char buffer[64 * 1024];
  const ssize_t bytes = read(fd, buffer, sizeof buffer);
  for (ssize_t at = 0; at < bytes;) {
    const auto* event = reinterpret_cast<const inotify_event*>(buffer + at);
    at += ssize_t(sizeof(inotify_event) + event->len);
    const std::string name = event->len ? event->name : "";
    if (const pid_t pid = writer_of(name); pid > 0 && kill(pid, SIGKILL) == 0) return name;
  }
  return "";
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: %s DIR SECONDS\n", argv[0]);
    return 2;
  }
  const int fd = inotify_init1(IN_CLOEXEC);
  if (fd < 0 || inotify_add_watch(fd, argv[1], IN_CREATE) < 0) {
    std::fprintf(stderr, "%s: cannot watch: %s\n", argv[1], std::strerror(errno));
    return 2;
  }
  std::printf("watching\n");
  std::fflush(stdout);
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(std::atoi(argv[2]));
  while (std::chrono::steady_clock::now() < deadline) {
    pollfd watch{fd, POLLIN, 0};
    if (poll(&watch, 1, 100) <= 0) continue;
    const std::string killed = kill_first_writer(fd);
    if (!killed.empty()) {
      std::printf("%s\n", killed.c_str());
      return 0;
    }
  }
  std::fprintf(stderr, "%s: no part temporary created in %s s\n", argv[1], argv[2]);
  return 1;
}
