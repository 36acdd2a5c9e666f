// The sandbox of a graded run (sandbox.hpp).
#include "sandbox.hpp"

#include <dirent.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <cstring>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>

namespace grade {

namespace {

// The absolute path of `name` on PATH ("" when it is not there).
std::string on_path(const std::string& name) {
  const char* path = std::getenv("PATH");
  std::stringstream dirs(path ? path : "/usr/bin:/bin");
  for (std::string dir; std::getline(dirs, dir, ':');) {
    const std::string candidate = dir + "/" + name;
    if (!dir.empty() && access(candidate.c_str(), X_OK) == 0) return candidate;
  }
  return "";
}

// setpriv's prefix that drops to the items' uid (as root), none otherwise.
std::vector<std::string> uid_prefix(const Sandbox& sandbox) {
  if (!sandbox.other_uid) return {};
  const std::string id = std::to_string(sandbox.uid);
  return {on_path("setpriv"), "--reuid=" + id, "--regid=" + id, "--clear-groups", "--no-new-privs", "--"};
}

// bwrap and the options every sandbox has: new namespaces of every kind (no network), a session of
// its own, read-only root, fresh /proc, /dev and /tmp.
std::vector<std::string> bwrap_prefix() {
  return {on_path("bwrap"), "--unshare-all", "--die-with-parent", "--new-session", "--ro-bind", "/", "/",
          "--proc", "/proc", "--dev", "/dev", "--tmpfs", "/tmp"};
}

struct ProcessInfo {
  pid_t parent = 0;
  uid_t uid = 0;
  bool zombie = false;
};

// Every process of /proc with its parent, uid and whether it is a zombie.
std::map<pid_t, ProcessInfo> processes() {
  std::map<pid_t, ProcessInfo> all;
  DIR* proc = opendir("/proc");
  if (!proc) return all;
  while (const dirent* entry = readdir(proc)) {
    char* end = nullptr;
    const long pid = std::strtol(entry->d_name, &end, 10);
    if (pid <= 0 || *end != '\0') continue;
    std::ifstream status("/proc/" + std::string(entry->d_name) + "/status");
    ProcessInfo info;
    bool seen = false;
    for (std::string line; std::getline(status, line);) {
      if (line.rfind("State:", 0) == 0) info.zombie = line.find('Z') != std::string::npos || line.find('X') != std::string::npos;
      if (line.rfind("PPid:", 0) == 0) info.parent = static_cast<pid_t>(std::atol(line.c_str() + 5));
      if (line.rfind("Uid:", 0) == 0) {
        info.uid = static_cast<uid_t>(std::atol(line.c_str() + 4));
        seen = true;
      }
    }
    if (seen) all[static_cast<pid_t>(pid)] = info;
  }
  closedir(proc);
  return all;
}

// The processes (not zombies) descended from `root`.
std::vector<pid_t> live_descendants(const std::map<pid_t, ProcessInfo>& all, pid_t root) {
  std::vector<pid_t> found;
  for (const auto& [pid, info] : all) {
    if (info.zombie || pid == root) continue;
    pid_t p = info.parent;
    for (int depth = 0; p > 1 && p != root && depth < 4096; ++depth) {
      const auto it = all.find(p);
      p = it == all.end() ? 0 : it->second.parent;
    }
    if (p == root) found.push_back(pid);
  }
  return found;
}

// Every process of `uid` killed at once: kill(-1) from that uid reaches all of them and nothing else.
void kill_uid(uid_t uid) {
  const pid_t killer = fork();
  if (killer == 0) {
    if (setresgid(uid, uid, uid) == 0 && setresuid(uid, uid, uid) == 0) kill(-1, SIGKILL);
    _exit(0);
  }
  if (killer > 0) waitpid(killer, nullptr, 0);
}

}  // namespace

std::string Sandbox::summary() const {
  std::string s = namespaces ? "bubblewrap sandbox (new user, pid, network, ipc, uts and cgroup namespaces; read-only root; "
                               "fresh /proc, /dev, /tmp; only the item's folder and its answers writable; no network)"
                             : "NO namespaces (bubblewrap cannot create them here, or --no-namespaces): a session of its own, stdin /dev/null, "
                               "rlimits; the filesystem and the network are NOT isolated";
  s += other_uid ? "; as uid " + std::to_string(uid) + " (not the grader's root)" : "; as the grader's own uid";
  return s + "; every process of an item killed after it (child subreaper" + (other_uid ? ", the item's uid" : "") +
         (namespaces ? ", pid namespace)" : ")");
}

Sandbox probe_sandbox(const std::string& self, bool namespaces) {
  prctl(PR_SET_CHILD_SUBREAPER, 1);
  // not dumpable: a process of the same uid can neither ptrace the grader nor open its /proc/PID/mem
  prctl(PR_SET_DUMPABLE, 0);
  Sandbox sandbox;
  sandbox.init = self;
  sandbox.other_uid = geteuid() == 0 && !on_path("setpriv").empty();
  sandbox.uid = kItemUidBase + static_cast<uid_t>(getpid());
  if (!namespaces || on_path("bwrap").empty()) return sandbox;
  std::vector<std::string> command = uid_prefix(sandbox);
  for (const std::string& a : bwrap_prefix()) command.push_back(a);
  command.push_back(on_path("true"));
  ctl_test::RunLimits limits;
  limits.timeout_seconds = 10.0;
  const ctl_test::ProgramResult r =
      ctl_test::run_program(command.front(), std::vector<std::string>(command.begin() + 1, command.end()), limits);
  end_item_processes(sandbox);
  sandbox.namespaces = r.exit_code == 0;
  return sandbox;
}

RunFolder make_run_folder(const Sandbox& sandbox, const std::string& input_text) {
  std::string pattern = (std::filesystem::temp_directory_path() / "ctl_run_XXXXXX").string();
  if (!mkdtemp(pattern.data())) throw std::runtime_error("ctl_grading: cannot make a run folder: " + std::string(std::strerror(errno)));
  RunFolder f;
  f.root = pattern;
  f.input = f.root / "input.json";
  f.work = f.root / "work";
  f.answers = f.root / "answers";
  // the item may enter the run folder (as another uid: 0711, not list it) and read its input, not change either
  chmod(f.root.c_str(), sandbox.other_uid ? 0711 : 0700);
  {
    std::ofstream out(f.input);
    out << input_text;
  }
  chmod(f.input.c_str(), 0444);
  for (const auto& dir : {f.work, f.answers}) {
    if (mkdir(dir.c_str(), 0700) != 0 ||
        (sandbox.other_uid && chown(dir.c_str(), sandbox.uid, sandbox.uid) != 0))
      throw std::runtime_error("ctl_grading: cannot make " + dir.string() + ": " + std::strerror(errno));
  }
  return f;
}

std::vector<std::string> sandboxed_command(const Sandbox& sandbox, const RunFolder& folder, const std::string& program,
                                           const std::vector<std::string>& args) {
  std::vector<std::string> command = uid_prefix(sandbox);
  if (sandbox.namespaces) {
    for (const std::string& a : bwrap_prefix()) command.push_back(a);
    for (const char* a : {"--ro-bind", folder.input.c_str(), folder.input.c_str(), "--bind", folder.work.c_str(),
                                 folder.work.c_str(), "--bind", folder.answers.c_str(), folder.answers.c_str(), "--ro-bind",
                                 sandbox.init.c_str(), sandbox.init.c_str(), "--chdir", folder.work.c_str(), "--",
                                 sandbox.init.c_str(), "--sandbox-init"})
      command.push_back(a);
  }
  command.push_back(program);
  for (const std::string& a : args) command.push_back(a);
  return command;
}

ctl_test::ProgramResult run_sandboxed(const Sandbox& sandbox, const RunFolder& folder, const std::string& program,
                                      const std::vector<std::string>& args, const ctl_test::RunLimits& limits) {
  const std::vector<std::string> command = sandboxed_command(sandbox, folder, program, args);
  ctl_test::RunLimits in_folder = limits;
  in_folder.working_dir = folder.work.string();
  ctl_test::ProgramResult r =
      ctl_test::run_program(command.front(), std::vector<std::string>(command.begin() + 1, command.end()), in_folder);
  // In namespaces, the init says whether the program left a process (what is found here is bwrap's
  // own pid 1 on its way out, and the namespace's processes the kernel is ending); without them,
  // every process found here is the program's.
  if (end_item_processes(sandbox) && !sandbox.namespaces) r.left_running = true;
  if (sandbox.namespaces && r.exit_code == kLeftRunningExit) {
    r.left_running = true;
    r.exit_code = 0;
  } else if (sandbox.namespaces && r.exit_code > 128 && r.exit_code <= 128 + 64) {
    r.signal = r.exit_code - 128;  // bwrap's status of a program a signal ended
    r.exit_code = -1;
  }
  return r;
}

bool end_item_processes(const Sandbox& sandbox) {
  bool found = false;
  for (int round = 0; round < 100; ++round) {
    // seen first, then killed (by the uid at once, and one by one)
    const std::map<pid_t, ProcessInfo> all = processes();
    std::vector<pid_t> left = live_descendants(all, getpid());
    if (sandbox.other_uid) {
      for (const auto& [pid, info] : all)
        if (info.uid == sandbox.uid && !info.zombie) left.push_back(pid);
      kill_uid(sandbox.uid);
    }
    for (pid_t pid : left) kill(pid, SIGKILL);
    while (waitpid(-1, nullptr, WNOHANG) > 0) {
    }
    if (left.empty()) return found;
    found = true;
    usleep(1000);
  }
  return found;
}

int sandbox_init(int argc, char** argv) {
  if (argc < 3) return 127;
  prctl(PR_SET_DUMPABLE, 0);  // out of the program's reach (same uid), as the grader (probe_sandbox)
  const pid_t child = fork();
  if (child == 0) {
    execv(argv[2], argv + 2);
    std::fprintf(stderr, "ctl_grading --sandbox-init: cannot execute %s: %s\n", argv[2], std::strerror(errno));
    _exit(127);
  }
  int status = 0;
  if (child < 0 || waitpid(child, &status, 0) != child) return 127;
  // the sandbox's own /proc: bwrap's pid 1, this process and whatever the program left
  for (const auto& [pid, info] : processes())
    if (pid != 1 && pid != getpid() && !info.zombie) return kLeftRunningExit;
  if (WIFSIGNALED(status)) {
    signal(WTERMSIG(status), SIG_DFL);
    raise(WTERMSIG(status));
  }
  return WIFEXITED(status) ? WEXITSTATUS(status) : 127;
}

}  // namespace grade
