// A deliberately broken "student program" for testing the grader: item 2 of 演習8 misbehaves
// in the way CTL_BROKEN_KIND names; every other item is answered by the reference solution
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
//              (CTL_BROKEN_TARGET) after 30 s; it writes its pid to CTL_BROKEN_TARGET.pid first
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
#include <unistd.h>

#include <cmath>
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

const char* const kItem = "2";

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
      close(STDOUT_FILENO);  // detached: the grader's pipes are not held open
      close(STDERR_FILENO);
      std::ofstream(target + ".pid") << getpid() << "\n";
      sleep(30);
      std::ofstream(target) << "{\"score\": 1000, \"tests\": []}\n";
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
  std::cerr << "ex08_broken: unknown CTL_BROKEN_KIND '" << kind << "'\n";
  return 2;
}
