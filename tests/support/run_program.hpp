#pragma once
// Runs a program as a child process with a time limit and captures what it prints. Used by the
// program tests and the grader: whatever the child does (crash, hang, garbage), the test process
// survives and decides.
#include <cstddef>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace ctl_test {

struct ProgramResult {
  int exit_code = -1;       // exit status, or -1 when killed by a signal / timed out
  int signal = 0;           // the signal that ended it (0 if none)
  bool timed_out = false;
  bool output_exceeded = false;  // killed because stdout + stderr exceeded the cap
  bool left_running = false;     // a process it started was still running when it ended (killed)
  double seconds = 0.0;          // wall time until the child ended (or was killed)
  std::string out, err;     // captured stdout and stderr (at most the cap)
};

// Limits of one run: the time limit and a cap on what the child may print (stdout and stderr
// together); beyond either the child (and its process group) is killed with SIGKILL. The child
// never writes core files; with max_memory_bytes its allocations beyond the limit fail. In a
// sanitizer build (./workbench test --sanitize) every time limit is kSanitizerSlowdown times
// longer: the children are sanitized too and run 5-15 times slower (the capstone's swing-up
// design: 2 s, 28 s under AddressSanitizer and UBSan).
#if defined(__SANITIZE_ADDRESS__)
constexpr double kSanitizerSlowdown = 8.0;
#else
constexpr double kSanitizerSlowdown = 1.0;
#endif
struct RunLimits {
  double timeout_seconds = 60.0;
  std::size_t max_output_bytes = std::size_t(64) << 20;
  std::size_t max_memory_bytes = 0;  // address space of the child (RLIMIT_AS); 0: no limit
  std::string working_dir;           // the child's current directory (empty: the caller's)
  std::string still_running;         // printed on std::cerr once half the time limit has passed
};

// Runs `program` (a path) with `args` in a session and process group of its own (no controlling
// terminal, stdin from /dev/null, no descriptor of ours but stdout and stderr); kills it after
// `timeout_seconds`, and when it ends kills every process of its group that is left.
ProgramResult run_program(const std::string& program, const std::vector<std::string>& args,
                          double timeout_seconds = 60.0);
ProgramResult run_program(const std::string& program, const std::vector<std::string>& args, const RunLimits& limits);

// Path of a built program: CTL_BIN_DIR/<name>.
std::string program_path(const std::string& name);

// Runs program --json (plus extra args) and parses stdout as one JSON object. Fails the current
// test (ADD_FAILURE) and returns an empty object when the run or the parse fails.
nlohmann::json run_json(const std::string& name, const std::vector<std::string>& extra_args = {},
                        double timeout_seconds = 60.0);

}  // namespace ctl_test
