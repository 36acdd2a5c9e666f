// The autograder's main() (ctl_grading): which program is graded, the score table, Gradescope's
// results.json and the --expect checks that CI uses (the framework: grader.hpp, grader.cpp).
//
//   ctl_grading [--program=PATH | --program=exNN=PATH]... [--program-dir=DIR [--suffix=S]]
//               [--exercises=ex01,ex08] [--results=FILE] [--expect=PATTERN=STATUS,...]
//               [--timeout=SECONDS] [--seed=N] [--quiet] [--brief] [--no-namespaces]
//               [--compiler-messages=DIR] [gtest flags]
// --quiet: no GoogleTest progress, only the score table; each failed item shows its messages in
// full under its row (wrapped, control characters as '?'), --brief only their first line, cut.
// The full hints and messages are in results.json.
//
// The program of exercise exNN: --program=exNN=PATH, or --program=PATH whose file name starts
// with exNN, or DIR/exNN<S> (--program-dir, --suffix; env CTL_GRADE_PROGRAM_DIR,
// CTL_GRADE_SUFFIX), or env CTL_GRADE_PROGRAM. Only the tests of exercises with a program run
// (unless --gtest_filter says otherwise).
// Exit code: with --expect, 0 when every test ended as expected; with --results, 0 when the
// grading ran to the end (whatever the scores); otherwise GoogleTest's (0: all passed).
// --no-namespaces: the sandbox's fallback (sandbox.hpp) even where bubblewrap works.
// --compiler-messages=DIR: an exercise without a program whose DIR/exNN.txt exists did not compile;
// the first of its items shows that file (the compiler's messages and advice, ./workbench grade
// writes it) in its feedback, so that a student on Gradescope sees why.
// ctl_grading --sandbox-init PROGRAM ARGS... is the grader's own init inside a run's sandbox
// (sandbox.hpp), not for people.
#include "grader.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <random>
#include <sstream>
#include <utility>

#include "grader_state.hpp"
#include "program/text.hpp"

namespace grade {

namespace {

std::vector<Record> g_records;

std::string exercise_of_path(const std::string& path) {
  const std::string base = std::filesystem::path(path).filename().string();
  if (base.size() >= 4 && base[0] == 'e' && base[1] == 'x' && std::isdigit(static_cast<unsigned char>(base[2])) &&
      std::isdigit(static_cast<unsigned char>(base[3])))
    return base.substr(0, 4);
  return "";
}

// The score table and results.json -------------------------------------------------------------

class Collector : public ::testing::EmptyTestEventListener {
  void OnTestStart(const ::testing::TestInfo& info) override {
    g_current = Record{};
    g_current.name = std::string(info.test_suite_name()) + "." + info.name();
    g_limits = Limits{};
  }
  void OnTestPartResult(const ::testing::TestPartResult& r) override {
    if (!r.failed() || g_current.messages.size() >= 4000) return;
    std::string m = r.message();
    if (m.rfind("Failed\n", 0) == 0) m = m.substr(7);  // ADD_FAILURE's prefix
    // SCOPED_TRACE lines ("Google Test trace:\n<file>:<line>: <text>") read as "<text>" for a student
    if (const auto at = m.find("\nGoogle Test trace:\n"); at != std::string::npos) {
      std::string traces, line;
      std::stringstream in(m.substr(at + 20));
      while (std::getline(in, line)) {
        const auto colon = line.find(": ");
        traces += "\n" + (colon == std::string::npos ? line : line.substr(colon + 2));
      }
      m = m.substr(0, at) + traces;
    }
    g_current.messages += clip(m, 1500) + "\n";
  }
  void OnTestEnd(const ::testing::TestInfo& info) override {
    const bool passed = info.result()->Passed() && !info.result()->Skipped();
    g_current.seconds = static_cast<double>(info.result()->elapsed_time()) / 1000.0;
    if (passed && g_current.declared) {
      g_current.status = "passed";
      g_current.score = g_current.points;
    } else {
      if (passed) g_current.messages += "the test did not declare its points (GRADE)\n";
      if (g_current.status.empty() || g_current.status == "passed") g_current.status = "wrong";
      g_current.score = 0.0;
    }
    g_records.push_back(g_current);
  }
};

std::string pad(const std::string& s, std::size_t w) {
  // display width: count UTF-8 lead bytes, East Asian characters as 2
  std::size_t width = 0;
  for (std::size_t i = 0; i < s.size();) {
    const unsigned char c = static_cast<unsigned char>(s[i]);
    const std::size_t len = c < 0x80 ? 1 : c < 0xE0 ? 2 : c < 0xF0 ? 3 : 4;
    width += len == 3 ? 2 : 1;
    i += len;
  }
  return width >= w ? s : s + std::string(w - width, ' ');
}

// Text that came from a submission as the terminal may show it: every control character (C0 but
// the newline, DEL, C1) as '?', so that a message can neither move the cursor nor draw a row of
// its own on the instructor's terminal.
std::string printable(const std::string& s) {
  std::string out;
  for (std::size_t i = 0; i < s.size(); ++i) {
    const unsigned char c = static_cast<unsigned char>(s[i]);
    const bool c1 = c == 0xC2 && i + 1 < s.size() && static_cast<unsigned char>(s[i + 1]) >= 0x80 &&
                    static_cast<unsigned char>(s[i + 1]) <= 0x9F;
    if ((c < 0x20 && c != '\n') || c == 0x7F || c1) {
      out += '?';
      i += c1 ? 1 : 0;
    } else {
      out += s[i];
    }
  }
  return out;
}

// `s` wrapped at about `w` display columns (at spaces where it can), each line after `indent`.
std::string wrap(const std::string& s, std::size_t w, const std::string& indent) {
  std::string out, line, word;
  std::stringstream lines(s);
  while (std::getline(lines, line)) {
    std::stringstream words(line);
    std::string current;
    while (words >> word) {
      if (!current.empty() && program::display_width(current + " " + word) > w) {
        out += indent + current + "\n";
        current.clear();
      }
      current += (current.empty() ? "" : " ") + word;
    }
    out += indent + current + "\n";
  }
  return out;
}

// The hint cut to about `w` display columns (the full hint is in results.json).
std::string clip_width(const std::string& s, std::size_t w) {
  std::size_t width = 0, i = 0;
  while (i < s.size()) {
    const unsigned char c = static_cast<unsigned char>(s[i]);
    const std::size_t len = c < 0x80 ? 1 : c < 0xE0 ? 2 : c < 0xF0 ? 3 : 4;
    if (width + (len == 3 ? 2 : 1) > w) return s.substr(0, i) + "…";
    width += len == 3 ? 2 : 1;
    i += len;
  }
  return s;
}

// Points as JSON: whole numbers as integers (3, not 3.0).
json points_json(double x) {
  if (x == std::round(x) && std::abs(x) < 1e15) return static_cast<long long>(x);
  return x;
}

// A graded test's place in the course: its exercise (the test suite, exNN) and its item number
// (the K of exNN.itemK_what; 0 when the name has none).
std::pair<std::string, int> course_place(const Record& r) {
  const auto dot = r.name.find('.');
  const std::string exercise = r.name.substr(0, dot);
  const std::string rest = dot == std::string::npos ? "" : r.name.substr(dot + 1);
  const int item = rest.rfind("item", 0) == 0 ? std::atoi(rest.c_str() + 4) : 0;
  return {exercise, item};
}

// The records in the course's order, ex01 … ex10 and item 1, 2, … within each, whatever order
// GoogleTest ran them in (the order the graders' files were linked in).
void sort_in_course_order() {
  std::stable_sort(g_records.begin(), g_records.end(),
                   [](const Record& a, const Record& b) { return course_place(a) < course_place(b); });
}

// "scored/possible"
std::string points_of(double score, double points) { return points_text(score) + "/" + points_text(points); }

// The score table: the items of each exercise with its subtotal line, then the total.
void print_table() {
  if (g_records.empty()) return;
  std::size_t w = 4;
  for (const Record& r : g_records) w = std::max(w, r.name.size());
  double total = 0.0, max_total = 0.0, subtotal = 0.0, max_subtotal = 0.0;
  std::cout << "\n" << pad("item", w) << "  points  status          hint\n"
            << std::string(w, '-') << "  ------  --------------  ----\n";
  for (std::size_t i = 0; i < g_records.size(); ++i) {
    const Record& r = g_records[i];
    total += r.score;
    max_total += r.points;
    subtotal += r.score;
    max_subtotal += r.points;
    std::cout << pad(r.name, w) << "  " << pad(points_of(r.score, r.points), 6) << "  " << pad(r.status, 14) << "  "
              << (r.status == "passed" ? "" : clip_width(printable(r.hint), 70)) << "\n";
    // a failed item: its messages (what was expected, what came back) under the row, whole and
    // wrapped; under --brief the first line only
    if (r.status != "passed" && r.status != "open" && !r.messages.empty())
      std::cout << (g_config.brief_table ? "    " + clip_width(printable(r.messages.substr(0, r.messages.find('\n'))), 150) + "\n"
                                         : wrap(printable(r.messages), 100, "    "));
    const std::string exercise = course_place(r).first;
    const bool last = i + 1 == g_records.size();
    if (last || course_place(g_records[i + 1]).first != exercise) {
      std::cout << pad(exercise + " subtotal", w) << "  " << points_of(subtotal, max_subtotal) << (last ? "\n" : "\n\n");
      subtotal = max_subtotal = 0.0;
    }
  }
  std::cout << std::string(w, '-') << "\n" << pad("total", w) << "  " << points_of(total, max_total) << "\n";
}

json results_json() {
  json tests = json::array();
  double total = 0.0;
  for (const Record& r : g_records) {
    total += r.score;
    std::string output = "status: " + r.status + "\n";
    if (r.status != "passed") {
      if (!r.messages.empty()) output += r.messages;
      output += "Hint: " + r.hint + "\n";
    }
    tests.push_back({{"name", r.name},
                     {"score", points_json(r.score)},
                     {"max_score", points_json(r.points)},
                     {"status", r.status == "passed" ? "passed" : "failed"},
                     {"output", output}});
  }
  // The seed is for instructors only (Gradescope shows students neither extra_data nor, with
  // stdout_visibility hidden, the grader's own output): with it a grading is reproduced, without
  // it the hidden variants cannot be replayed.
  return {{"score", points_json(total)},
          {"output", "graded on the lecture's data and on random variants drawn for this grading"},
          {"visibility", "visible"},
          {"stdout_visibility", "hidden"},
          {"extra_data", {{"seed", std::to_string(g_config.seed)},
                          {"sandbox", g_sandbox.summary()},
                          {"reproduce", "CTL_GRADE_SEED=" + std::to_string(g_config.seed) + " ./workbench grade"}}},
          {"tests", tests}};
}

// --expect=PATTERN=STATUS,...: '*' matches any run of characters; the first pattern that
// matches a test's name gives its expected status.
bool glob(const std::string& pattern, const std::string& s) {
  if (pattern.empty()) return s.empty();
  if (pattern[0] == '*') {
    for (std::size_t i = 0; i <= s.size(); ++i)
      if (glob(pattern.substr(1), s.substr(i))) return true;
    return false;
  }
  return !s.empty() && pattern[0] == s[0] && glob(pattern.substr(1), s.substr(1));
}

bool check_expectations() {
  std::vector<std::pair<std::string, std::string>> rules;
  std::stringstream in(g_config.expect);
  for (std::string rule; std::getline(in, rule, ',');) {
    const auto eq = rule.rfind('=');
    if (eq == std::string::npos) {
      std::cerr << "ctl_grading: --expect rule '" << rule << "' is not PATTERN=STATUS\n";
      return false;
    }
    rules.push_back({rule.substr(0, eq), rule.substr(eq + 1)});
  }
  bool ok = !g_records.empty();
  if (!ok) std::cerr << "ctl_grading: --expect: no graded test ran\n";
  for (const Record& r : g_records) {
    std::string want;
    for (const auto& [pattern, status] : rules)
      if (glob(pattern, r.name)) {
        want = status;
        break;
      }
    const bool score_ok = r.status == "passed" ? r.score == r.points && r.points > 0 : r.score == 0.0;
    if (want.empty() || want != r.status || !score_ok) {
      std::cerr << "ctl_grading: --expect: " << r.name << " ended " << r.status << " with " << r.score << "/" << r.points
                << " points, expected " << (want.empty() ? "(no rule)" : want) << "\n";
      ok = false;
    }
  }
  if (ok) std::cerr << "ctl_grading: --expect: all " << g_records.size() << " graded tests ended as expected\n";
  return ok;
}

std::string flag_value(const std::string& arg, const std::string& name) {
  return arg.rfind(name + "=", 0) == 0 ? arg.substr(name.size() + 1) : std::string();
}

}  // namespace

}  // namespace grade

int main(int argc, char** argv) {
  if (argc > 1 && std::string(argv[1]) == "--sandbox-init") return grade::sandbox_init(argc, argv);
  ::testing::InitGoogleTest(&argc, argv);
  using grade::g_config;
  if (const char* e = std::getenv("CTL_GRADE_PROGRAM")) g_config.single_program = e;
  if (const char* e = std::getenv("CTL_GRADE_PROGRAM_DIR")) g_config.program_dir = e;
  if (const char* e = std::getenv("CTL_GRADE_SUFFIX")) g_config.suffix = e;
  // A seed nobody can know in advance, unless one is asked for (to reproduce a grading).
  std::random_device entropy;
  g_config.seed = (static_cast<unsigned long long>(entropy()) << 32) ^ entropy();
  if (const char* e = std::getenv("CTL_GRADE_SEED")) g_config.seed = std::strtoull(e, nullptr, 10);
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    std::string v;
    if (!(v = grade::flag_value(a, "--program")).empty()) {
      const auto eq = v.find('=');
      if (eq != std::string::npos && eq == 4)
        g_config.programs[v.substr(0, 4)] = v.substr(5);
      else if (const std::string ex = grade::exercise_of_path(v); !ex.empty())
        g_config.programs[ex] = v;
      else
        g_config.single_program = v;
    } else if (!(v = grade::flag_value(a, "--program-dir")).empty()) {
      g_config.program_dir = v;
    } else if (!(v = grade::flag_value(a, "--compiler-messages")).empty()) {
      g_config.compiler_messages_dir = v;
    } else if (a.rfind("--suffix=", 0) == 0) {
      g_config.suffix = a.substr(9);
    } else if (!(v = grade::flag_value(a, "--exercises")).empty()) {
      std::stringstream in(v);
      for (std::string ex; std::getline(in, ex, ',');)
        if (!ex.empty()) g_config.exercises.push_back(ex);
    } else if (!(v = grade::flag_value(a, "--results")).empty()) {
      g_config.results_file = v;
    } else if (!(v = grade::flag_value(a, "--expect")).empty()) {
      g_config.expect = v;
    } else if (!(v = grade::flag_value(a, "--timeout")).empty()) {
      g_config.timeout = std::atof(v.c_str());
    } else if (!(v = grade::flag_value(a, "--seed")).empty()) {
      g_config.seed = std::strtoull(v.c_str(), nullptr, 10);
    } else if (a == "--no-namespaces") {
      g_config.namespaces = false;
    } else if (a == "--brief") {
      g_config.brief_table = true;
    } else if (a == "--quiet") {
      g_config.quiet = true;
    } else {
      std::cerr << "ctl_grading: unknown option '" << a << "'\n";
      return 2;
    }
  }

  // Which exercises: as given, else those with a program (explicit, or found in the directory).
  if (g_config.exercises.empty()) {
    const ::testing::UnitTest& unit = *::testing::UnitTest::GetInstance();
    for (int i = 0; i < unit.total_test_suite_count(); ++i) {
      const std::string ex = unit.GetTestSuite(i)->name();
      if (g_config.programs.count(ex) || grade::executable(g_config.program_dir.empty() ? "" : grade::program_for(ex)))
        g_config.exercises.push_back(ex);
    }
    if (g_config.exercises.empty() && !g_config.single_program.empty()) {
      if (const std::string ex = grade::exercise_of_path(g_config.single_program); !ex.empty()) g_config.exercises.push_back(ex);
    }
  }
  if (GTEST_FLAG_GET(filter) == "*" && !GTEST_FLAG_GET(list_tests)) {
    std::string filter;
    for (const std::string& ex : g_config.exercises) filter += (filter.empty() ? "" : ":") + ex + ".*";
    GTEST_FLAG_SET(filter, filter.empty() ? "-*" : filter);
  }

  // What the sandbox of each run can be here; where it cannot be whole, the instructor hears it.
  grade::g_sandbox = grade::probe_sandbox(std::filesystem::read_symlink("/proc/self/exe").string(), g_config.namespaces);
  if (!grade::g_sandbox.namespaces && !GTEST_FLAG_GET(list_tests))
    std::cerr << "ctl_grading: warning: the graded programs run with " << grade::g_sandbox.summary() << "\n";
  ::testing::TestEventListeners& listeners = ::testing::UnitTest::GetInstance()->listeners();
  if (g_config.quiet) delete listeners.Release(listeners.default_result_printer());
  listeners.Append(new grade::Collector);
  if (!g_config.quiet && !GTEST_FLAG_GET(list_tests))
    std::cout << "ctl_grading: seed " << g_config.seed << ", exercises:";
  if (!g_config.quiet && !GTEST_FLAG_GET(list_tests)) {
    for (const std::string& ex : g_config.exercises) std::cout << " " << ex << " (" << grade::program_for(ex) << ")";
    std::cout << "\n";
  }
  const int gtest_result = RUN_ALL_TESTS();
  if (GTEST_FLAG_GET(list_tests)) return gtest_result;
  // results.json only once no process of a submission is left (each run ended them already)
  grade::end_item_processes(grade::g_sandbox);
  std::error_code ec;

  grade::sort_in_course_order();
  grade::print_table();
  if (!g_config.results_file.empty()) {
    // Written whole to a temporary file, then renamed over results.json: whatever a graded program
    // wrote there before is replaced, and a reader never sees half a file.
    const std::filesystem::path out(g_config.results_file);
    if (out.has_parent_path()) std::filesystem::create_directories(out.parent_path(), ec);
    const std::filesystem::path partial = out.string() + ".partial";
    {
      std::ofstream f(partial, std::ios::trunc);
      f << grade::json_text(grade::results_json(), 2) << "\n";
      if (!f) {
        std::cerr << "ctl_grading: cannot write " << partial.string() << "\n";
        return 3;
      }
    }
    std::filesystem::rename(partial, out, ec);
    if (ec) {
      std::cerr << "ctl_grading: cannot write " << g_config.results_file << ": " << ec.message() << "\n";
      return 3;
    }
    std::cout << "results: " << g_config.results_file << "\n";
  }
  if (!g_config.expect.empty()) return grade::check_expectations() ? 0 : 1;
  if (!g_config.results_file.empty()) return 0;
  return gtest_result;
}
