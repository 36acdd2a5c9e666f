#pragma once
// The sandbox every graded run goes in (grader.cpp's run_item): what the machine allows, probed once
// when the grader starts, and the command line, folders and clean-up of one run.
//
// With namespaces (bubblewrap works: `bwrap --ro-bind / / true` succeeds): the program runs under
//   bwrap --unshare-all --die-with-parent --new-session --ro-bind / / --proc /proc --dev /dev
//         --tmpfs /tmp, its input read-only, its working folder and its answers folder writable,
// that is new user, pid, network (none), ipc, uts and cgroup namespaces, a read-only root, fresh
// /proc, /dev and /tmp; the grader's own inside-the-sandbox init (ctl_grading --sandbox-init)
// starts it as pid 2 and, when it ends, says whether it left processes (the whole pid namespace
// dies with bwrap's pid 1 anyway).
// Without them: setsid, stdin from /dev/null, rlimits (run_program) and, as root, another uid;
// nothing else.
// As root, in both cases, the program runs as the sandbox's uid (setpriv --reuid --regid
// --clear-groups --no-new-privs outside bwrap: a real unprivileged uid of the machine, not only one
// mapped inside a user namespace, so that a file the sandbox failed to protect is still out of its
// reach, and no setuid program raises it back): kItemUidBase + the grader's pid, a uid no account
// has and no other grading running at the same time has (ctest -j), so every process with it is
// this grading's item's.
// After every run, every process the item started is killed: the grader is a child subreaper
// (orphans of the item are re-parented to it, whatever setsid they called), so it kills all its
// descendants, and as root every process of the items' uid (kill(-1) from that uid).
#include <sys/types.h>

#include <filesystem>
#include <string>
#include <vector>

#include "run_program.hpp"

namespace grade {

// The uids of graded runs when the grader runs as root: kItemUidBase + the grader's pid (and the
// same gid), above the ranges systemd hands to containers (to 0x6FFFFFFF) and below 2^31.
constexpr uid_t kItemUidBase = 0x70000000;

// What the grader can enforce on this machine.
struct Sandbox {
  bool namespaces = false;  // bubblewrap can create its namespaces here
  bool other_uid = false;   // the grader is root: items run as uid (and gid)
  uid_t uid = 0;
  std::string init;         // the grader's own executable (its --sandbox-init)
  // What is enforced, in one sentence (for stderr and the instructor-only part of results.json).
  std::string summary() const;
};

// Probes the machine (a run of bwrap with the sandbox's options, as the items' uid when root) and makes
// the grader a child subreaper, and not dumpable (no process of its uid can ptrace it or write its
// memory through /proc/PID/mem). `self`: the grader's executable; `namespaces` false: the fallback
// even where bubblewrap works (ctl_grading --no-namespaces, which the tests of the fallback use).
Sandbox probe_sandbox(const std::string& self, bool namespaces);

// The folders of one run, in a folder of its own made by mkdtemp (0711, the grader's): the input
// (read-only, the grader's), the working folder and the answers folder (the item's, 0700).
struct RunFolder {
  std::filesystem::path root, input, work, answers;
};
// Makes the folders of one run with `input_text` as its input; throws std::runtime_error when it cannot.
RunFolder make_run_folder(const Sandbox& sandbox, const std::string& input_text);

// The command line of `program args` in the sandbox, in `folder`.
std::vector<std::string> sandboxed_command(const Sandbox& sandbox, const RunFolder& folder, const std::string& program,
                                           const std::vector<std::string>& args);

// Runs the sandboxed command; the result as if the program itself had run: a signal that ended it
// as signal, and left_running also when it left processes inside the sandbox or outside it (they
// are all killed before this returns: end_item_processes).
ctl_test::ProgramResult run_sandboxed(const Sandbox& sandbox, const RunFolder& folder, const std::string& program,
                                      const std::vector<std::string>& args, const ctl_test::RunLimits& limits);

// Kills every process the last run left: the grader's descendants and, as root, the processes of
// the items' uid. True when there was one.
bool end_item_processes(const Sandbox& sandbox);

// ctl_grading --sandbox-init PROGRAM ARGS...: inside the sandbox, runs the program and exits with
// its status, or kLeftRunningExit when another process of the sandbox still runs after it ended.
int sandbox_init(int argc, char** argv);
constexpr int kLeftRunningExit = 86;

}  // namespace grade
