// SPDX-License-Identifier: MIT
// The one child-process runner (child_process.hpp): posix_spawn, then poll on its pipes.
#include "rotviz/app/base/child_process.hpp"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <filesystem>

#include "rotviz/app/base/errors.hpp"

extern char** environ;

namespace rotviz::app {
namespace {

constexpr std::size_t kKeptErrors = 16384;

/// SIGTERM to the child's group, SIGKILL after 1 s, and what it left running in its group goes too.
void stop_group(pid_t pid) {
  kill(-pid, SIGTERM);
  for (int k = 0; k < 100; ++k) {
    if (waitpid(pid, nullptr, WNOHANG) == pid) {
      kill(-pid, SIGKILL);
      return;
    }
    usleep(10000);
  }
  kill(-pid, SIGKILL);
  waitpid(pid, nullptr, 0);
}

/// posix_spawn with stderr (and, with read_stdout, stdout) to the write ends of the pipes.
pid_t spawn(const std::vector<std::string>& args, const ChildOptions& o, int err_fd, int out_fd) {
  std::vector<char*> argv;
  for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, err_fd, STDERR_FILENO);
  if (out_fd >= 0) posix_spawn_file_actions_adddup2(&actions, out_fd, STDOUT_FILENO);
  posix_spawnattr_t attr;
  posix_spawnattr_init(&attr);
  if (o.own_group) {
    sigset_t defaults;
    sigemptyset(&defaults);
    sigaddset(&defaults, SIGINT);
    sigaddset(&defaults, SIGTERM);
    posix_spawnattr_setsigdefault(&attr, &defaults);
    posix_spawnattr_setpgroup(&attr, 0);
    posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETPGROUP | POSIX_SPAWN_SETSIGDEF);
  }
  pid_t pid = 0;
  const int spawned = posix_spawn(&pid, argv[0], &actions, &attr, argv.data(), environ);
  posix_spawnattr_destroy(&attr);
  posix_spawn_file_actions_destroy(&actions);
  if (spawned != 0) throw EnvironmentError("cannot start " + args[0] + ": " + std::strerror(spawned));
  return pid;
}

}  // namespace

std::string ChildResult::last_line() const {
  std::string text = errors;
  while (!text.empty() && (text.back() == '\n' || text.back() == '\r' || text.back() == ' ')) text.pop_back();
  return text.substr(text.find_last_of('\n') == std::string::npos ? 0 : text.find_last_of('\n') + 1);
}

ChildResult run_program(const std::vector<std::string>& args, const ChildOptions& o) {
  using Clock = std::chrono::steady_clock;
  int err_pipe[2], out_pipe[2] = {-1, -1};
  if (pipe2(err_pipe, O_CLOEXEC) != 0) throw EnvironmentError("cannot start " + args[0] + ": pipe: " + std::strerror(errno));
  if (o.read_stdout && pipe2(out_pipe, O_CLOEXEC) != 0) {
    close(err_pipe[0]);
    close(err_pipe[1]);
    throw EnvironmentError("cannot start " + args[0] + ": pipe: " + std::strerror(errno));
  }
  pid_t pid = 0;
  try {
    pid = spawn(args, o, err_pipe[1], out_pipe[1]);
  } catch (...) {
    for (const int fd : {err_pipe[0], err_pipe[1], out_pipe[0], out_pipe[1]})
      if (fd >= 0) close(fd);
    throw;
  }
  close(err_pipe[1]);
  if (out_pipe[1] >= 0) close(out_pipe[1]);
  ChildResult result;
  pollfd fds[2] = {{err_pipe[0], POLLIN, 0}, {out_pipe[0], POLLIN, 0}};
  int open_pipes = out_pipe[0] >= 0 ? 2 : 1;
  auto last_heard = Clock::now();
  char buffer[4096];
  while (open_pipes > 0) {
    if (const int sig = o.stop_signal ? o.stop_signal->load() : 0; sig != 0) {
      result.stopped_by = sig;
      break;
    }
    if (o.stall_seconds > 0 && Clock::now() - last_heard > std::chrono::seconds(o.stall_seconds)) {
      result.stalled = true;
      break;
    }
    const int ready = poll(fds, 2, o.stop_signal || o.stall_seconds > 0 ? 100 : -1);
    if (ready < 0 && errno != EINTR) break;
    for (pollfd& p : fds) {
      if (p.fd < 0 || (p.revents & (POLLIN | POLLHUP | POLLERR)) == 0) continue;
      const ssize_t got = read(p.fd, buffer, sizeof buffer);
      if (got < 0 && errno == EINTR) continue;
      if (got <= 0) {
        close(p.fd);
        p.fd = -1;
        --open_pipes;
        continue;
      }
      last_heard = Clock::now();
      if (p.fd == err_pipe[0]) {
        result.errors.append(buffer, static_cast<std::size_t>(got));
        if (result.errors.size() > kKeptErrors) result.errors.erase(0, result.errors.size() - kKeptErrors);
      }
    }
  }
  for (const pollfd& p : fds)
    if (p.fd >= 0) close(p.fd);
  if (result.stopped_by != 0 || result.stalled) {
    if (o.own_group) stop_group(pid);
    else {
      kill(pid, SIGKILL);
      waitpid(pid, nullptr, 0);
    }
    result.status = 128 + SIGTERM;
    return result;
  }
  int status = 0;
  while (waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) throw EnvironmentError("waiting for " + args[0] + " failed");
  }
  result.status = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  return result;
}

ChildResult run_self(const std::vector<std::string>& args) {
  std::error_code ec;
  const std::string self = std::filesystem::read_symlink("/proc/self/exe", ec).string();
  if (ec) throw EnvironmentError("cannot find this rotviz executable (/proc/self/exe): " + ec.message());
  std::vector<std::string> argv{self};
  argv.insert(argv.end(), args.begin(), args.end());
  return run_program(argv);
}

}  // namespace rotviz::app
