// SPDX-License-Identifier: GPL-3.0-or-later
// Runs a program and captures its standard output, standard error and exit status, for tests
// of the command line. POSIX only (posix_spawn + poll, so neither pipe can fill up and block).
#pragma once

#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <string>
#include <vector>

#include <poll.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

extern char** environ;

namespace cablecell::testing {

struct ProcessResult {
  int exit_code = -1;  // the exit status; 128 + signal number when killed by a signal
  std::string out;
  std::string err;
};

// args[0] is the program path (no PATH search). `input` is written to its standard input.
inline ProcessResult run_process(const std::vector<std::string>& args, const std::string& input = {}) {
  if (args.empty()) throw std::invalid_argument("run_process: no program");
  int out_pipe[2], err_pipe[2], in_pipe[2];
  if (pipe(out_pipe) != 0 || pipe(err_pipe) != 0 || pipe(in_pipe) != 0) {
    throw std::runtime_error(std::string("run_process: pipe: ") + std::strerror(errno));
  }
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, in_pipe[0], STDIN_FILENO);
  posix_spawn_file_actions_adddup2(&actions, out_pipe[1], STDOUT_FILENO);
  posix_spawn_file_actions_adddup2(&actions, err_pipe[1], STDERR_FILENO);
  for (int fd : {in_pipe[0], in_pipe[1], out_pipe[0], out_pipe[1], err_pipe[0], err_pipe[1]}) {
    posix_spawn_file_actions_addclose(&actions, fd);
  }
  std::vector<char*> argv;
  for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  pid_t pid = 0;
  const int spawned = posix_spawn(&pid, args[0].c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  close(in_pipe[0]);
  close(out_pipe[1]);
  close(err_pipe[1]);
  if (spawned != 0) {
    close(in_pipe[1]);
    close(out_pipe[0]);
    close(err_pipe[0]);
    throw std::runtime_error("run_process: cannot start " + args[0] + ": " + std::strerror(spawned));
  }
  if (!input.empty()) {
    // Small inputs only: larger ones would need to be interleaved with the reads below.
    [[maybe_unused]] const auto written = write(in_pipe[1], input.data(), input.size());
  }
  close(in_pipe[1]);

  ProcessResult result;
  pollfd fds[2] = {{out_pipe[0], POLLIN, 0}, {err_pipe[0], POLLIN, 0}};
  std::string* sinks[2] = {&result.out, &result.err};
  int open_count = 2;
  char buffer[65536];
  while (open_count > 0) {
    if (poll(fds, 2, -1) < 0) {
      if (errno == EINTR) continue;
      break;
    }
    for (int i = 0; i < 2; ++i) {
      if (fds[i].fd < 0 || (fds[i].revents & (POLLIN | POLLHUP | POLLERR)) == 0) continue;
      const auto n = read(fds[i].fd, buffer, sizeof buffer);
      if (n > 0) {
        sinks[i]->append(buffer, static_cast<std::size_t>(n));
      } else if (n == 0 || errno != EINTR) {
        close(fds[i].fd);
        fds[i].fd = -1;
        --open_count;
      }
    }
  }
  int status = 0;
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  if (WIFEXITED(status)) {
    result.exit_code = WEXITSTATUS(status);
  } else if (WIFSIGNALED(status)) {
    result.exit_code = 128 + WTERMSIG(status);
  }
  return result;
}

// The `cablecell` under test (CABLECELL_BINARY, set by tests/CMakeLists.txt) with `args`.
// (Appended, not inserted at the front: GCC 12 sees a null dereference in vector::insert at begin.)
inline ProcessResult run_cablecell(const std::vector<std::string>& args, const std::string& input = {}) {
  std::vector<std::string> command{CABLECELL_BINARY};
  command.insert(command.end(), args.begin(), args.end());
  return run_process(command, input);
}

}  // namespace cablecell::testing
