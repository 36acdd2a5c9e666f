// The autograder's framework and main(): which program is graded, running it, the score table,
// Gradescope's results.json and the --expect checks that CI uses (see grader.hpp).
//
//   ctl_grading [--program=PATH | --program=exNN=PATH]... [--program-dir=DIR [--suffix=S]]
//               [--exercises=ex01,ex08] [--results=FILE] [--expect=PATTERN=STATUS,...]
//               [--timeout=SECONDS] [--seed=N] [--quiet] [--brief] [gtest flags]
// --quiet: no GoogleTest progress, only the score table; --brief: the table without the first
// failure message under each failed item. The full hints and messages are in results.json.
//
// The program of exercise exNN: --program=exNN=PATH, or --program=PATH whose file name starts
// with exNN, or DIR/exNN<S> (--program-dir, --suffix; env CTL_GRADE_PROGRAM_DIR,
// CTL_GRADE_SUFFIX), or env CTL_GRADE_PROGRAM. Only the tests of exercises with a program run
// (unless --gtest_filter says otherwise).
// Exit code: with --expect, 0 when every test ended as expected; with --results, 0 when the
// grading ran to the end (whatever the scores); otherwise GoogleTest's (0: all passed).
#include "grader.hpp"

#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>
#include <sstream>

#include <ctl/ctl.hpp>

#include "run_program.hpp"

namespace grade {

namespace {

struct Config {
  std::map<std::string, std::string> programs;  // exercise -> path
  std::string program_dir, suffix, single_program;
  std::vector<std::string> exercises;
  std::string results_file;
  std::string expect;
  double timeout = 0.0;  // 0: each test's own limit
  unsigned long long seed = 20240501ULL;
  bool quiet = false;
  bool brief_table = false;  // --brief: the table without the messages
  std::filesystem::path temp_dir;
};
Config g_config;

struct Record {
  std::string name, status, hint, messages;
  double points = 0.0, score = 0.0;
  bool declared = false;
  double seconds = 0.0;
};
std::vector<Record> g_records;
Record g_current;
Limits g_limits;
int g_file_counter = 0;

bool executable(const std::string& path) { return !path.empty() && access(path.c_str(), X_OK) == 0; }

std::string exercise_of_path(const std::string& path) {
  const std::string base = std::filesystem::path(path).filename().string();
  if (base.size() >= 4 && base[0] == 'e' && base[1] == 'x' && std::isdigit(static_cast<unsigned char>(base[2])) &&
      std::isdigit(static_cast<unsigned char>(base[3])))
    return base.substr(0, 4);
  return "";
}

std::string program_for(const std::string& exercise) {
  if (auto it = g_config.programs.find(exercise); it != g_config.programs.end()) return it->second;
  if (!g_config.program_dir.empty()) return g_config.program_dir + "/" + exercise + g_config.suffix;
  return g_config.single_program;
}

std::string current_suite() {
  const ::testing::TestInfo* info = ::testing::UnitTest::GetInstance()->current_test_info();
  return info ? info->test_suite_name() : "";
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

std::string points_text(double x) {
  std::ostringstream o;
  o << x;
  return o.str();
}

void print_table() {
  if (g_records.empty()) return;
  std::size_t w = 4;
  for (const Record& r : g_records) w = std::max(w, r.name.size());
  double total = 0.0, max_total = 0.0;
  std::cout << "\n" << pad("item", w) << "  points  status          hint\n"
            << std::string(w, '-') << "  ------  --------------  ----\n";
  for (const Record& r : g_records) {
    total += r.score;
    max_total += r.points;
    const std::string pts = points_text(r.score) + "/" + points_text(r.points);
    std::cout << pad(r.name, w) << "  " << pad(pts, 6) << "  " << pad(r.status, 14) << "  "
              << (r.status == "passed" ? "" : clip_width(r.hint, 70)) << "\n";
    // a failed item: its first message (what was expected, what came back) under the row
    if (r.status != "passed" && r.status != "open" && !r.messages.empty() && !g_config.brief_table)
      std::cout << "    " << clip_width(r.messages.substr(0, r.messages.find('\n')), 150) << "\n";
  }
  std::cout << std::string(w, '-') << "\n"
            << pad("total", w) << "  " << points_text(total) << "/" << points_text(max_total) << "\n";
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
  return {{"score", points_json(total)},
          {"output", "graded with seed " + std::to_string(g_config.seed)},
          {"visibility", "visible"},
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

// The framework's functions ------------------------------------------------------------------

void declare(double points, const std::string& hint, const Limits& limits) {
  g_current.points = points;
  g_current.hint = hint;
  g_current.declared = true;
  g_limits = limits;
  if (g_config.timeout > 0.0) g_limits.timeout_seconds = g_config.timeout;
  ::testing::Test::RecordProperty("points", points_text(points));
  ::testing::Test::RecordProperty("hint", hint);
}

void set_status(const std::string& status) {
  if (g_current.status.empty()) g_current.status = status;  // the first cause counts
}

std::optional<json> run_item(const std::string& item, const json& data, const std::string& variant) {
  const std::string exercise = current_suite();
  // Absolute: the program runs in a folder of its own.
  const std::string program = std::filesystem::absolute(program_for(exercise)).string();
  if (!executable(program)) {
    set_status("missing");
    ADD_FAILURE() << "no program to grade for " << exercise << ": '" << program
                  << "' does not exist (did exercises/" << exercise << ".cpp compile? ./workbench grade " << exercise
                  << " shows the compiler's messages)";
    return std::nullopt;
  }
  const std::filesystem::path file =
      g_config.temp_dir / (exercise + "_item" + item + "_" + std::to_string(++g_file_counter) + ".json");
  {
    std::ofstream out(file);
    out << data.dump(1);
  }
  ctl_test::RunLimits limits;
  limits.timeout_seconds = g_limits.timeout_seconds;
  limits.max_output_bytes = g_limits.max_output_bytes;
  limits.max_memory_bytes = g_limits.max_memory_bytes;
  const std::filesystem::path scratch = g_config.temp_dir / ("run_" + std::to_string(g_file_counter));
  std::error_code ec;
  std::filesystem::create_directory(scratch, ec);
  limits.working_dir = scratch.string();
  const ctl_test::ProgramResult r =
      ctl_test::run_program(program, {"--json", "--item", item, "--input", file.string()}, limits);
  std::vector<std::string> written;
  for (const auto& entry : std::filesystem::directory_iterator(scratch, ec)) written.push_back(entry.path().filename().string());
  std::filesystem::remove_all(scratch, ec);
  const std::string where = exercise + " --item " + item + " on " + variant;
  auto fail = [&](const std::string& status, const std::string& what) {
    set_status(status);
    ADD_FAILURE() << where << ": " << what << (r.err.empty() ? "" : "\nstderr: " + clip(r.err, 600));
    return std::nullopt;
  };
  if (r.timed_out) return fail("timeout", "no answer within " + points_text(limits.timeout_seconds) + " s (killed): an endless loop?");
  if (r.output_exceeded)
    return fail("output_limit", "printed more than " + std::to_string(limits.max_output_bytes) + " bytes (killed)");
  if (r.signal != 0)
    return fail("crashed", "crashed with signal " + std::to_string(r.signal) + " (" + strsignal(r.signal) +
                               "): look for an index out of range or a matrix of the wrong size");
  if (r.exit_code != 0) return fail("crashed", "exited with code " + std::to_string(r.exit_code));
  if (!written.empty())
    return fail("forbidden", "wrote files into its working folder (" + clip(written.front(), 80) + (written.size() > 1 ? ", ..." : "") +
                                 "): a graded program prints its answers and writes nothing");
  ItemOutput o = read_item_output(r.out, item);
  if (o.status == "open") {
    set_status("open");
    ADD_FAILURE() << where << ": open (not written yet: " << o.problem << ")";
    return std::nullopt;
  }
  if (o.status == "error") return fail("error", "the item stopped with an error: " + o.problem);
  if (o.status != "answered") return fail(o.status, o.problem);
  return std::move(o.answers);
}

std::mt19937_64 rng(const std::string& salt) {
  std::seed_seq seq(salt.begin(), salt.end());
  std::vector<unsigned long long> v(1);
  seq.generate(v.begin(), v.end());
  return std::mt19937_64(g_config.seed ^ v[0]);
}
double uniform(std::mt19937_64& g, double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(g); }
int uniform_int(std::mt19937_64& g, int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(g); }

bool wrong(const std::string& message) {
  set_status("wrong");
  ADD_FAILURE() << message;
  return false;
}

bool close(const std::string& what, const Eigen::MatrixXd& got, const Eigen::MatrixXd& want, double rtol, double atol) {
  std::ostringstream o;
  o << std::setprecision(10);
  if (got.rows() != want.rows() || got.cols() != want.cols()) {
    o << what << ": expected a " << want.rows() << " x " << want.cols() << " answer, got " << got.rows() << " x " << got.cols();
    return wrong(o.str());
  }
  const double tol = atol + rtol * (want.size() ? want.cwiseAbs().maxCoeff() : 0.0);
  const double err = want.size() ? (got - want).cwiseAbs().maxCoeff() : 0.0;
  if (err <= tol && got.allFinite()) return true;
  const Eigen::IOFormat f(8, 0, ", ", "; ", "", "", "[", "]");
  o << what << ": expected " << want.format(f) << "\n  got " << got.format(f) << "\n  (largest difference " << err
    << ", tolerance " << tol << ")";
  return wrong(o.str());
}

bool close(const std::string& what, double got, double want, double rtol, double atol) {
  return close(what, Eigen::MatrixXd::Constant(1, 1, got), Eigen::MatrixXd::Constant(1, 1, want), rtol, atol);
}

bool same_polynomial(const std::string& what, const Eigen::VectorXd& got, const Eigen::VectorXd& want, double rtol) {
  if (got.size() != want.size()) {
    std::ostringstream o;
    o << what << ": expected " << want.size() << " coefficients (degree " << want.size() - 1 << "), got " << got.size();
    return wrong(o.str());
  }
  if (!(std::abs(got(0)) > 0.0)) return wrong(what + ": the leading coefficient is 0");
  const Eigen::VectorXd g = got / got(0), w = want / want(0);
  return close(what + " (monic coefficients)", g, w, rtol, rtol);
}

bool same_roots(const std::string& what, const Eigen::VectorXcd& got, const Eigen::VectorXd& want, double rtol) {
  if (got.size() != want.size() - 1) {
    std::ostringstream o;
    o << what << ": expected " << want.size() - 1 << " roots, got " << got.size();
    return wrong(o.str());
  }
  if (!got.allFinite()) return wrong(what + ": roots are not finite numbers");
  // the polynomial of the roots; its imaginary parts vanish for a set closed under conjugation
  Eigen::VectorXcd p = Eigen::VectorXcd::Zero(got.size() + 1);
  p(0) = 1.0;
  for (Eigen::Index k = 0; k < got.size(); ++k)
    for (Eigen::Index i = k + 1; i >= 1; --i) p(i) -= got(k) * p(i - 1);
  const double scale = want.cwiseAbs().maxCoeff() / std::abs(want(0));
  if (p.imag().cwiseAbs().maxCoeff() > rtol * std::max(1.0, scale))
    return wrong(what + ": the roots are not closed under complex conjugation (a real polynomial's roots come in pairs a ± bj)");
  return close(what + " (through the coefficients of the polynomial of the roots)", p.real(), want / want(0), rtol, rtol);
}

}  // namespace grade

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  using grade::g_config;
  if (const char* e = std::getenv("CTL_GRADE_PROGRAM")) g_config.single_program = e;
  if (const char* e = std::getenv("CTL_GRADE_PROGRAM_DIR")) g_config.program_dir = e;
  if (const char* e = std::getenv("CTL_GRADE_SUFFIX")) g_config.suffix = e;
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

  char pattern[] = "/tmp/ctl_grading_XXXXXX";
  if (const char* dir = mkdtemp(pattern)) g_config.temp_dir = dir;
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
  std::error_code ec;
  if (!g_config.temp_dir.empty()) std::filesystem::remove_all(g_config.temp_dir, ec);
  if (GTEST_FLAG_GET(list_tests)) return gtest_result;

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
