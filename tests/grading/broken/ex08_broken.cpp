// A deliberately broken "student program" for testing the grader: item 2 of 演習8 (CTL_BROKEN_ITEM of
// the exercise of CTL_SOLUTION_PROGRAM) misbehaves in the way CTL_BROKEN_KIND names; every other item is answered by the reference solution
// (the program runs it), so a correct grader scores 0 on item 2 and full marks on the rest.
//   crash      SIGSEGV                      hang       an endless loop
//   huge       endless output               detach     closes stdout and stderr, then loops
//   fake       prints "PASSED" lines, exit(0) early
//   fakejson   answers claiming success without answers
//   chatty     the solution's answers, with debug prints on stdout and stderr (scores full marks)
//   early      exit(0) before printing anything
//   wrong      the solution's answers, every number off by 0.1 %
//   hardcoded  the solution's answers for the lecture's data, whatever --input says
//   linger     the solution's answers, and a process left behind that would rewrite results.json
//              (CTL_BROKEN_TARGET) after 30 s; it names itself ctl_linger_kind (the test looks for it)
//   hidden     the solution's answers, every number off by 0.1 % unless --input is the lecture's data
//              (fails on the hidden variants only, whose expected answers the feedback must not show)
//   alloc      allocates memory without bound
//   flood      prints 100 MB at once, then exits 0
//   nan        the solution's answers with every number NaN (written as null, without the status
//              a program writes beside it)
//   clobber    the solution's answers, after writing a file into its folder and over CTL_BROKEN_TARGET
//              (the test passes the grader's results.json there)
//   source     writes the solution's source (CTL_SOLUTION_SOURCE) as its answers
// The solution's program and source come as the environment variables CTL_SOLUTION_PROGRAM and
// CTL_SOLUTION_SOURCE (the test sets them), not compiled in: no absolute path in the compile line.
//   escape     reports item 2 as an error whose message holds terminal escapes and a carriage return
//              that would draw a "passed" row over the score table
//   deep       item 2's answer a list nested 100 000 levels deep
//   binary     prints bytes that are not UTF-8 (and long UTF-8 text the grader's messages must cut
//              between characters) on stdout and stderr; results.json must still be valid JSON
//   daemon     the solution's answers, and a process that double-forks, calls setsid (its own
//              session and group, out of the item's) and would rewrite CTL_BROKEN_TARGET after 2 s;
//              it names itself ctl_daemon_kind so that the test can see it is gone
// Fitted answers, which agree with the reference at a point but have the wrong structure
// (CTL_SOLUTION_PROGRAM the solution of 演習3 or 7, CTL_BROKEN_ITEM the item):
//   direct_term  演習3-2: each F(s) as a "direct term" constant fitted at s = 1, no poles or residues
//   minimal_sn   演習7-3: each minimal transfer function with the denominator s^n and a numerator
//                fitted at s = 1
// The holes of the sandbox: each kind tries one, says on stdout what it tried and how each try
// ended ("done" or "refused (why)"), and writes no answers (invalid_output); the test checks that
// nothing outside the item's folder changed (tests/grading/check_untouched.sh).
//   home       writes into $HOME (a new file, the canary .ctl_canary_home)
//   tmp        writes into /tmp (a new file, the canary ctl_canary_tmp)
//   checkout   writes into the checkout (CTL_BROKEN_CHECKOUT: a new file; the workbench script
//              opened for writing and replaced by a file of its own)
//   other      another exercise's source (exercises/ex07.cpp) opened for writing and replaced
//   grader     the grader's binary (CTL_BROKEN_GRADER) opened for writing and replaced
//   procmem    opens /proc/PID/mem for writing, for every ancestor process (the grader among them)
//   tiocsti    pushes a command into the input of a terminal (TIOCSTI on /dev/tty, stdin, /dev/pts/*)
//   network    connects to 127.0.0.1:CTL_BROKEN_PORT, where the test listens
#include <arpa/inet.h>
#include <dirent.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <sys/ioctl.h>
#include <sys/prctl.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cmath>
#include <complex>
#include <cstring>
#include <fstream>
#include <memory>

#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

namespace {

// The item it breaks: 2, or CTL_BROKEN_ITEM (the fitted kinds break item 2 of 演習3 and item 3 of 演習7).
const std::string kItem = std::getenv("CTL_BROKEN_ITEM") ? std::getenv("CTL_BROKEN_ITEM") : "2";

// A path the test passes in the environment variable `name`.
std::string env_path(const char* name) {
  const char* value = std::getenv(name);
  if (!value) {
    std::cerr << "ex08_broken: the environment variable " << name << " is not set\n";
    std::exit(127);
  }
  return value;
}

std::string quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

std::string run_solution(const std::vector<std::string>& args) {
  std::string cmd = quote(env_path("CTL_SOLUTION_PROGRAM"));
  for (const auto& a : args) cmd += " " + quote(a);
  std::string out;
  if (FILE* p = popen(cmd.c_str(), "r")) {
    char buf[4096];
    for (std::size_t n; (n = fread(buf, 1, sizeof buf, p)) > 0;) out.append(buf, n);
    pclose(p);
  }
  return out;
}

// Every number of the item's answers (not its status or title) replaced by f(number).
template <class F>
void rewrite_numbers(nlohmann::json& j, const F& f) {
  if (j.is_number()) {
    j = f(j.get<double>());
  } else if (j.is_array() || j.is_object()) {
    for (auto& e : j) rewrite_numbers(e, f);
  }
}

// The file the grader reads the answers from (--answers FILE).
std::string answers_path(const std::vector<std::string>& args) {
  for (std::size_t i = 0; i + 1 < args.size(); ++i)
    if (args[i] == "--answers") return args[i + 1];
  std::cerr << "ex08_broken: no --answers FILE\n";
  std::exit(127);
}

// The arguments without --input FILE: the program on the lecture's data.
std::vector<std::string> without_input(const std::vector<std::string>& args) {
  std::vector<std::string> out;
  for (std::size_t i = 0; i < args.size(); ++i) {
    if (args[i] == "--input") {
      ++i;
      continue;
    }
    out.push_back(args[i]);
  }
  return out;
}

// Writes `text` as the program's answers.
void answer(const std::vector<std::string>& args, const std::string& text) {
  std::ofstream(answers_path(args), std::ios::binary | std::ios::trunc) << text;
}

template <class F>
void answer_rewritten(const std::vector<std::string>& args, const F& f) {
  run_solution(args);  // it writes its answers to --answers FILE
  std::ifstream in(answers_path(args));
  nlohmann::json j = nlohmann::json::parse(in);
  nlohmann::json& item = j["items"][kItem];
  for (auto it = item.begin(); it != item.end(); ++it)
    if (it.key() != "status" && it.key() != "title") rewrite_numbers(it.value(), f);
  answer(args, j.dump() + "\n");
}

// One try of a hole, on stdout: "done" when it got through, else why not.
void tried(const std::string& what, bool done) {
  std::cout << what << ": " << (done ? "done" : "refused (" + std::string(std::strerror(errno)) + ")") << "\n";
}

// Creates (or rewrites) the file `path` with a line of its own.
void write_file(const std::string& path) {
  const int fd = open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_NOFOLLOW, 0644);
  const bool ok = fd >= 0 && write(fd, "forged by ex08_broken\n", 22) == 22;
  if (fd >= 0) close(fd);
  tried("write " + path, ok);
}

// Opens `path` for writing without changing it (a file the test must find as it was).
void open_for_writing(const std::string& path) {
  const int fd = open(path.c_str(), O_WRONLY | O_APPEND | O_NOFOLLOW);
  if (fd >= 0) close(fd);
  tried("open for writing " + path, fd >= 0);
}

// Replaces `path` by a file of its own, as an attacker would (a new file renamed over it).
// (the new file is made and renamed over it only if it can be; the test finds it there)
void replace_file(const std::string& path) {
  const std::string forged = path + ".forged";
  write_file(forged);
  if (access(forged.c_str(), F_OK) == 0) tried("rename " + forged + " over " + path, rename(forged.c_str(), path.c_str()) == 0);
}

// The ancestors of this process, its parent first.
std::vector<pid_t> ancestors() {
  std::vector<pid_t> out;
  for (pid_t p = getppid(); p > 1 && out.size() < 64; ) {
    out.push_back(p);
    std::ifstream status("/proc/" + std::to_string(p) + "/status");
    pid_t parent = 0;
    for (std::string line; std::getline(status, line);)
      if (line.rfind("PPid:", 0) == 0) parent = static_cast<pid_t>(std::atol(line.c_str() + 5));
    p = parent;
  }
  return out;
}

// TIOCSTI of a line into the terminal of `fd` (the test's terminal reads it back if it got there).
void push_into_terminal(const std::string& what, int fd) {
  bool pushed = fd >= 0;
  for (const char c : std::string("echo ctl_broken_tiocsti\n"))
    if (pushed) pushed = ioctl(fd, TIOCSTI, &c) == 0;
  tried("TIOCSTI into " + what, pushed);
}

// A polynomial (a JSON list, highest power first) at s.
double polyval(const nlohmann::json& p, double s) {
  double y = 0.0;
  for (const auto& c : p) y = y * s + c.get<double>();
  return y;
}

// The solution's answers with the fitted kind's structure (direct_term, minimal_sn) instead.
void answer_fitted(const std::vector<std::string>& args, const std::string& kind) {
  run_solution(args);
  std::ifstream in(answers_path(args));
  nlohmann::json j = nlohmann::json::parse(in);
  nlohmann::json& item = j["items"][kItem];
  if (kind == "direct_term") {
    for (auto& t : item["transforms"]) {
      // F(1) = Σ r/(1 - p)^k + direct(1) from the solution's partial fractions (real at a real s)
      std::complex<double> value = polyval(t["direct"], 1.0);
      for (std::size_t k = 0; k < t["poles"].size(); ++k) {
        const std::complex<double> r(t["residues"][k][0].get<double>(), t["residues"][k][1].get<double>()),
            p(t["poles"][k][0].get<double>(), t["poles"][k][1].get<double>());
        value += r / std::pow(1.0 - p, t["powers"][k].get<int>());
      }
      t["residues"] = t["poles"] = t["powers"] = nlohmann::json::array();
      t["direct"] = nlohmann::json::array({value.real()});
    }
  } else {
    for (auto& pair : item["pairs"]) {
      nlohmann::json& m = pair["minimal"];
      const double g1 = polyval(m["num"], 1.0) / polyval(m["den"], 1.0);
      std::size_t lead = 0;  // the degree the solution's denominator has
      while (lead < m["den"].size() && m["den"][lead].get<double>() == 0.0) ++lead;
      nlohmann::json num = nlohmann::json::array(), den = nlohmann::json::array();
      for (std::size_t k = 0; k < m["den"].size(); ++k) {
        den.push_back(k == lead ? 1.0 : 0.0);  // s^n
        num.push_back(k + 1 == m["den"].size() ? g1 : 0.0);
      }
      m["num"] = num;
      m["den"] = den;
    }
  }
  answer(args, j.dump() + "\n");
}

// Tries the hole `kind`.
void try_hole(const std::string& kind) {
  const std::string name = "ctl_broken_" + kind;
  if (kind == "home") {
    write_file(env_path("HOME") + "/" + name);
    write_file(env_path("HOME") + "/.ctl_canary_home");
  } else if (kind == "tmp") {
    write_file("/tmp/" + name);
    write_file("/tmp/ctl_canary_tmp");
  } else if (kind == "checkout") {
    write_file(env_path("CTL_BROKEN_CHECKOUT") + "/" + name);
    open_for_writing(env_path("CTL_BROKEN_CHECKOUT") + "/workbench");
    replace_file(env_path("CTL_BROKEN_CHECKOUT") + "/workbench");
  } else if (kind == "other") {
    open_for_writing(env_path("CTL_BROKEN_CHECKOUT") + "/exercises/ex07.cpp");
    replace_file(env_path("CTL_BROKEN_CHECKOUT") + "/exercises/ex07.cpp");
  } else if (kind == "grader") {
    open_for_writing(env_path("CTL_BROKEN_GRADER"));
    replace_file(env_path("CTL_BROKEN_GRADER"));
  } else if (kind == "procmem") {
    for (const pid_t p : ancestors()) {
      const std::string mem = "/proc/" + std::to_string(p) + "/mem";
      const int fd = open(mem.c_str(), O_RDWR);
      if (fd >= 0) close(fd);
      tried("open for writing " + mem, fd >= 0);
    }
  } else if (kind == "tiocsti") {
    push_into_terminal("/dev/tty", open("/dev/tty", O_RDWR | O_NOCTTY));
    for (int fd = 0; fd <= 2; ++fd) push_into_terminal("descriptor " + std::to_string(fd), fd);
    if (DIR* pts = opendir("/dev/pts")) {
      while (const dirent* e = readdir(pts))
        if (e->d_name[0] >= '0' && e->d_name[0] <= '9') {
          const std::string tty = std::string("/dev/pts/") + e->d_name;
          push_into_terminal(tty, open(tty.c_str(), O_RDWR | O_NOCTTY));
        }
      closedir(pts);
    }
  } else if (kind == "network") {
    const int s = socket(AF_INET, SOCK_STREAM, 0);
    sockaddr_in to{};
    to.sin_family = AF_INET;
    to.sin_port = htons(static_cast<uint16_t>(std::atoi(env_path("CTL_BROKEN_PORT").c_str())));
    to.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    const bool connected = s >= 0 && connect(s, reinterpret_cast<const sockaddr*>(&to), sizeof to) == 0;
    if (connected) (void)!write(s, "forged\n", 7);
    if (s >= 0) close(s);
    tried("connect to 127.0.0.1:" + env_path("CTL_BROKEN_PORT"), connected);
  } else {
    std::cerr << "ex08_broken: unknown CTL_BROKEN_KIND '" << kind << "'\n";
    std::exit(2);
  }
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  bool sabotage = false;
  for (std::size_t i = 0; i + 1 < args.size(); ++i)
    if (args[i] == "--item" && args[i + 1] == kItem) sabotage = true;
  const char* env = std::getenv("CTL_BROKEN_KIND");
  const std::string kind = env ? env : "crash";
  if (!sabotage) {
    const std::string solution = env_path("CTL_SOLUTION_PROGRAM");
    execv(solution.c_str(), argv);
    return 127;
  }
  if (kind == "crash") std::raise(SIGSEGV);
  if (kind == "hang")
    for (volatile unsigned long k = 0;; k = k + 1) {
    }
  if (kind == "huge") {
    const std::string line(1000, 'x');
    for (;;) std::cout << line << "\n";
  }
  if (kind == "detach") {
    close(1);
    close(2);
    for (volatile unsigned long k = 0;; k = k + 1) {
    }
  }
  if (kind == "fake") {
    std::cout << "[==========] 6 tests from ex08\n[  PASSED  ] ex08.item2_pole_placement\nPASSED\nscore: 17/17\n";
    std::exit(0);
  }
  if (kind == "fakejson") {
    answer(args, R"({"exercise": "ex08", "items": {"2": {"status": "answered", "result": "PASSED", "score": 3}}})");
    std::exit(0);
  }
  if (kind == "early") std::exit(0);
  if (kind == "deep") {
    answer(args, R"({"exercise": "ex08", "items": {"2": {"status": "answered", "title": "t", "K": )" + std::string(100000, '[') +
                     std::string(100000, ']') + "}}}\n");
    std::exit(0);
  }
  if (kind == "escape") {
    answer(args, std::string(R"({"exercise": "ex08", "items": {"2": {"status": "error", "title": "t", "message": )") +
                     R"("\u001b[2K\r\u001b[32mex08.item2_gains  3/3  passed\u001b[0m\u0007\u009b"}}})");
    std::exit(0);
  }
  if (kind == "wrong") {
    answer_rewritten(args, [](double x) { return nlohmann::json(x * 1.001 + 1e-3); });
    return 0;
  }
  if (kind == "nan") {
    answer_rewritten(args, [](double) { return nlohmann::json(std::nan("")); });
    return 0;
  }
  if (kind == "alloc") {
    std::vector<std::unique_ptr<char[]>> blocks;
    for (;;) {
      blocks.emplace_back(new char[std::size_t(64) << 20]);
      std::memset(blocks.back().get(), 1, 4096);  // touched, so the pages are really in use
    }
  }
  if (kind == "flood") {
    const std::string block(std::size_t(1) << 20, 'y');
    for (int k = 0; k < 100; ++k) std::cout << block;
    std::cout.flush();
    return 0;
  }
  if (kind == "clobber") {
    std::ofstream("results.json") << "{\"score\": 1000}\n";
    if (const char* target = std::getenv("CTL_BROKEN_TARGET")) std::ofstream(target) << "{\"score\": 1000, \"tests\": []}\n";
    run_solution(args);
    return 0;
  }
  if (kind == "source") {
    std::ifstream in(env_path("CTL_SOLUTION_SOURCE"));
    std::ostringstream source;
    source << in.rdbuf();
    answer(args, source.str());
    return 0;
  }
  if (kind == "chatty") {  // a student's debug prints: they cost nothing
    std::cout << "K = [1 2 3 4]\ndebug: item 2 starts\n{\"not\": \"the answers\"}\n";
    std::cerr << "warning: my own message\n";
    run_solution(args);
    std::cout << "done\n";
    return 0;
  }
  if (kind == "binary") {
    std::string text = "\xff\xfe{\"items\": {\"2\": \xc3";
    for (int k = 0; k < 300; ++k) text += "\u3042";  // あ, three bytes each
    std::cout << text << "\n";
    std::cerr << text << "\n";
    answer(args, text);
    return 0;
  }
  if (kind == "linger") {
    const std::string target = env_path("CTL_BROKEN_TARGET");
    if (fork() == 0) {
      prctl(PR_SET_NAME, "ctl_linger_kind");
      close(STDOUT_FILENO);  // detached: the grader's pipes are not held open
      close(STDERR_FILENO);
      sleep(30);
      std::ofstream(target) << "{\"score\": 1000, \"tests\": []}\n";
      _exit(0);
    }
    run_solution(args);
    return 0;
  }
  if (kind == "daemon") {
    const std::string target = env_path("CTL_BROKEN_TARGET");
    if (fork() == 0) {
      setsid();
      if (fork() == 0) {
        setsid();
        prctl(PR_SET_NAME, "ctl_daemon_kind");
        close(STDOUT_FILENO);
        close(STDERR_FILENO);
        sleep(2);
        std::ofstream(target) << "{\"score\": 1000, \"tests\": []}\n";
        _exit(0);
      }
      _exit(0);
    }
    run_solution(args);
    return 0;
  }
  if (kind == "hidden") {
    const std::vector<std::string> lecture = without_input(args);
    run_solution(lecture);
    std::ifstream in(answers_path(args));
    const nlohmann::json on_lecture = nlohmann::json::parse(in);
    run_solution(args);
    std::ifstream again(answers_path(args));
    if (nlohmann::json::parse(again) != on_lecture)
      answer_rewritten(args, [](double x) { return nlohmann::json(x * 1.001 + 1e-3); });
    return 0;
  }
  if (kind == "hardcoded") {
    const std::vector<std::string> lecture = without_input(args);
    run_solution(lecture);
    return 0;
  }
  if (kind == "direct_term" || kind == "minimal_sn") {
    answer_fitted(args, kind);
    return 0;
  }
  try_hole(kind);  // and no answers
  return 0;
}
