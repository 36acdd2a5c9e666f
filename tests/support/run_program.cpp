#include "run_program.hpp"

#include <program/json_codec.hpp>

#include <fcntl.h>
#include <gtest/gtest.h>
#include <poll.h>
#include <sys/resource.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <iostream>
#include <cstring>

#include "test_paths.hpp"

namespace ctl_test {

ProgramResult run_program(const std::string& program, const std::vector<std::string>& args,
                          double timeout_seconds) {
  RunLimits limits;
  limits.timeout_seconds = timeout_seconds;
  return run_program(program, args, limits);
}

ProgramResult run_program(const std::string& program, const std::vector<std::string>& args, const RunLimits& limits) {
  const double timeout_seconds = limits.timeout_seconds * kSanitizerSlowdown;
  const auto start = std::chrono::steady_clock::now();
  ProgramResult result;
  int out_pipe[2], err_pipe[2];
  if (pipe(out_pipe) != 0 || pipe(err_pipe) != 0) {
    result.err = "run_program: pipe failed";
    return result;
  }
  const pid_t pid = fork();
  if (pid < 0) {
    result.err = "run_program: fork failed";
    return result;
  }
  if (pid == 0) {
    // A session of its own: its own process group (killed whole), and no controlling terminal, so
    // it cannot push input into the terminal it was started from (TIOCSTI) or read from it.
    setsid();
    const rlimit no_core{0, 0};
    setrlimit(RLIMIT_CORE, &no_core);
    if (limits.max_memory_bytes > 0) {
      const rlimit memory{limits.max_memory_bytes, limits.max_memory_bytes};
      setrlimit(RLIMIT_AS, &memory);
    }
    if (!limits.working_dir.empty() && chdir(limits.working_dir.c_str()) != 0) {
      std::fprintf(stderr, "run_program: cannot enter %s: %s\n", limits.working_dir.c_str(), std::strerror(errno));
      _exit(126);
    }
    const int null_in = open("/dev/null", O_RDONLY);
    dup2(null_in, STDIN_FILENO);
    dup2(out_pipe[1], STDOUT_FILENO);
    dup2(err_pipe[1], STDERR_FILENO);
    for (int fd = STDERR_FILENO + 1, last = static_cast<int>(sysconf(_SC_OPEN_MAX)); fd < last && fd < 65536; ++fd) close(fd);
    std::vector<char*> argv;
    argv.push_back(const_cast<char*>(program.c_str()));
    for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    execv(program.c_str(), argv.data());
    std::fprintf(stderr, "run_program: cannot execute %s: %s\n", program.c_str(), std::strerror(errno));
    _exit(127);
  }

  close(out_pipe[1]);
  close(err_pipe[1]);
  auto kill_child = [pid] {
    kill(-pid, SIGKILL);
    kill(pid, SIGKILL);
  };
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_seconds);
  const auto halfway = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_seconds / 2.0);
  bool noted = limits.still_running.empty();
  pollfd fds[2] = {{out_pipe[0], POLLIN, 0}, {err_pipe[0], POLLIN, 0}};
  int open_fds = 2;
  char buffer[65536];
  while (open_fds > 0) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
    if (left.count() <= 0) {
      result.timed_out = true;
      kill_child();
      break;
    }
    const auto to_half = std::chrono::duration_cast<std::chrono::milliseconds>(halfway - std::chrono::steady_clock::now());
    if (!noted && to_half.count() <= 0) {
      std::cerr << limits.still_running << std::endl;
      noted = true;
    }
    const auto wait = noted ? left : std::min(left, to_half + std::chrono::milliseconds(1));
    if (poll(fds, 2, static_cast<int>(wait.count())) < 0) break;
    for (int i = 0; i < 2; ++i) {
      if (fds[i].fd < 0 || !(fds[i].revents & (POLLIN | POLLHUP | POLLERR))) continue;
      const ssize_t n = read(fds[i].fd, buffer, sizeof buffer);
      if (n <= 0) {
        close(fds[i].fd);
        fds[i].fd = -1;
        --open_fds;
      } else {
        (i == 0 ? result.out : result.err).append(buffer, static_cast<size_t>(n));
        if (result.out.size() + result.err.size() > limits.max_output_bytes) {
          result.output_exceeded = true;
          kill_child();
          open_fds = 0;
          break;
        }
      }
    }
  }
  for (auto& fd : fds)
    if (fd.fd >= 0) close(fd.fd);
  // The child may have closed its output and still run: wait for it, within the same deadline.
  int status = 0;
  for (;;) {
    const pid_t w = waitpid(pid, &status, WNOHANG);
    if (w == pid || w < 0) break;
    if (std::chrono::steady_clock::now() >= deadline) {
      result.timed_out = true;
      kill_child();
      waitpid(pid, &status, 0);
      break;
    }
    usleep(2000);
  }
  // Whatever it started and left behind in its group goes with it.
  if (kill(-pid, 0) == 0) {
    result.left_running = true;
    kill(-pid, SIGKILL);
  }
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (WIFEXITED(status) && !result.timed_out && !result.output_exceeded) result.exit_code = WEXITSTATUS(status);
  if (WIFSIGNALED(status)) result.signal = WTERMSIG(status);
  return result;
}

std::string program_path(const std::string& name) { return bin_dir() + "/" + name; }

nlohmann::json run_json(const std::string& name, const std::vector<std::string>& extra_args,
                        double timeout_seconds) {
  std::vector<std::string> args{"--json"};
  args.insert(args.end(), extra_args.begin(), extra_args.end());
  const ProgramResult r = run_program(program_path(name), args, timeout_seconds);
  if (r.exit_code != 0) {
    ADD_FAILURE() << name << " --json exited with " << r.exit_code << " (signal " << r.signal
                  << (r.timed_out ? ", timed out" : "") << "): " << r.err;
    return nlohmann::json::object();
  }
  try {
    nlohmann::json j = nlohmann::json::parse(r.out);
    program::restore_non_finite(j);  // null + "<key>_status" back to NaN / ±Inf (json_codec.hpp)
    return j;
  } catch (const std::exception& e) {
    ADD_FAILURE() << name << " --json printed something that is not JSON: " << e.what() << "\n" << r.out.substr(0, 500);
    return nlohmann::json::object();
  }
}

}  // namespace ctl_test
