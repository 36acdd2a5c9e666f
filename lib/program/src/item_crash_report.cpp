#include "item_crash_report.hpp"

#include <dlfcn.h>
#include <execinfo.h>
#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstring>

namespace exercise {
namespace {

constexpr int kSignals[] = {SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGABRT};
char g_heading[512];            // "\n<program>: item K (<section>) crashed: "
bool g_active = false;
struct sigaction g_previous[sizeof kSignals / sizeof kSignals[0]];
alignas(16) char g_alternate_stack[1 << 16];  // a stack overflow is reported too

void say(const char* s) {
  for (std::size_t n = std::strlen(s); n > 0;) {
    const ssize_t w = write(STDERR_FILENO, s, n);
    if (w <= 0) return;
    s += w;
    n -= static_cast<std::size_t>(w);
  }
}

const char* signal_text(int sig) {
  switch (sig) {
    case SIGSEGV: return "segmentation fault (SIGSEGV): memory outside what the program owns, e.g. an index out of range";
    case SIGBUS: return "bus error (SIGBUS)";
    case SIGFPE: return "arithmetic exception (SIGFPE), e.g. an integer division by zero";
    case SIGILL: return "illegal instruction (SIGILL)";
    default: return "abort (SIGABRT), e.g. a failed assertion";
  }
}

// The frames of the main executable as file offsets, in hexadecimal, for addr2line.
int executable_offsets(char (*text)[24], int max) {
  void* frames[64];
  const int n = backtrace(frames, 64);
  Dl_info self{};
  if (dladdr(reinterpret_cast<void*>(&executable_offsets), &self) == 0) return 0;
  int count = 0;
  for (int i = 0; i < n && count < max; ++i) {
    Dl_info info{};
    if (dladdr(frames[i], &info) == 0 || info.dli_fbase != self.dli_fbase) continue;
    const auto offset = reinterpret_cast<unsigned long>(frames[i]) - reinterpret_cast<unsigned long>(info.dli_fbase) - 1;
    std::snprintf(text[count++], sizeof text[0], "0x%lx", offset);
  }
  return count;
}

// Runs addr2line on the offsets (with the frames inlined into them) and prints the lines that
// name a file and line of the program's own sources ("f at exercises/ex08.cpp:12").
void print_source_lines() {
  char offsets[48][24];
  const int n = executable_offsets(offsets, 48);
  int out[2];
  if (n == 0 || pipe(out) != 0) return;
  const pid_t pid = fork();
  if (pid < 0) return;
  if (pid == 0) {
    dup2(out[1], STDOUT_FILENO);
    const int null_err = open("/dev/null", O_WRONLY);
    if (null_err >= 0) dup2(null_err, STDERR_FILENO);
    // The crashed program's file: /proc/self/exe would be addr2line's own once it runs.
    char exe[64];
    std::snprintf(exe, sizeof exe, "/proc/%d/exe", static_cast<int>(getppid()));
    const char* argv[64] = {"addr2line", "-e", exe, "-f", "-C", "-i", "-p"};
    int k = 7;
    for (int i = 0; i < n; ++i) argv[k++] = offsets[i];
    argv[k] = nullptr;
    execvp("addr2line", const_cast<char* const*>(argv));
    _exit(127);
  }
  close(out[1]);
  char buffer[8192], line[1024];
  std::size_t used = 0;
  bool any = false;
  for (ssize_t r; (r = read(out[0], buffer, sizeof buffer)) > 0;) {
    for (ssize_t i = 0; i < r; ++i) {
      if (buffer[i] != '\n' && used + 1 < sizeof line) {
        line[used++] = buffer[i];
        continue;
      }
      line[used] = '\0';
      used = 0;
      // A frame with a line of the program's own sources: not one without (":?", "??:"), nor a
      // header of the system (Eigen's, the standard library's) that a frame was inlined from.
      const char* where = std::strstr(line, " at ");
      const std::size_t length = std::strlen(line);
      if (where && !std::strstr(where, " at ??:") && !(length > 2 && std::strcmp(line + length - 2, ":?") == 0) &&
          std::strncmp(where + 4, "/usr/", 5) != 0) {
        // "f(args) at file:12" or " (inlined by) f(args) at file:12" -> "file:12 (in f)"
        *const_cast<char*>(where) = '\0';
        char* name = line;
        if (const char* inlined = std::strstr(name, "(inlined by) ")) name = const_cast<char*>(inlined) + 13;
        if (char* args = std::strchr(name, '(')) *args = '\0';
        say(any ? "\n  called from " : "\n  at ");
        say(where + 4);
        say(" (in ");
        say(name);
        say(")");
        any = true;
      }
    }
  }
  close(out[0]);
  int status = 0;
  waitpid(pid, &status, 0);
}

void on_fatal_signal(int sig) {
  say(g_heading);
  say(signal_text(sig));
  print_source_lines();
  say("\n");
  signal(sig, SIG_DFL);
  raise(sig);
}

}  // namespace

ItemCrashReport::ItemCrashReport(const std::string& program, const std::string& item, const std::string& section) {
  std::snprintf(g_heading, sizeof g_heading, "\n%s: item %s (%s) crashed: ", program.c_str(), item.c_str(), section.c_str());
  if (g_active) return;
  void* warm[1];
  backtrace(warm, 1);  // loads the unwinder now, not inside the handler
  stack_t alternate{};
  alternate.ss_sp = g_alternate_stack;
  alternate.ss_size = sizeof g_alternate_stack;
  sigaltstack(&alternate, nullptr);
  struct sigaction action {};
  action.sa_handler = on_fatal_signal;
  action.sa_flags = SA_ONSTACK | SA_RESETHAND;
  sigemptyset(&action.sa_mask);
  for (std::size_t i = 0; i < sizeof kSignals / sizeof kSignals[0]; ++i) sigaction(kSignals[i], &action, &g_previous[i]);
  g_active = true;
}

ItemCrashReport::~ItemCrashReport() {
  for (std::size_t i = 0; i < sizeof kSignals / sizeof kSignals[0]; ++i) sigaction(kSignals[i], &g_previous[i], nullptr);
  g_active = false;
}

}  // namespace exercise
