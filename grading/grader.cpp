// The autograder's framework (grader.hpp): declaring a test's points, running the program under
// test on one variant's data, the variant loop, the random data and the comparisons.
#include "grader.hpp"

#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <iomanip>
#include <set>
#include <sstream>

#include "grader_state.hpp"
#include "run_program.hpp"
#include "sandbox.hpp"

namespace grade {

Config g_config;
Sandbox g_sandbox;
Record g_current;
Limits g_limits;

namespace {

std::string current_suite() {
  const ::testing::TestInfo* info = ::testing::UnitTest::GetInstance()->current_test_info();
  return info ? info->test_suite_name() : "";
}

}  // namespace

bool executable(const std::string& path) { return !path.empty() && access(path.c_str(), X_OK) == 0; }

std::string program_for(const std::string& exercise) {
  if (auto it = g_config.programs.find(exercise); it != g_config.programs.end()) return it->second;
  if (!g_config.program_dir.empty()) return g_config.program_dir + "/" + exercise + g_config.suffix;
  return g_config.single_program;
}

std::string points_text(double x) {
  std::ostringstream o;
  o << x;
  return o.str();
}

void declare(double points, const std::string& hint, const Limits& limits) {
  g_current.points = points;
  g_current.hint = hint;
  g_current.declared = true;
  g_limits = limits;
  if (g_config.timeout > 0.0) g_limits.timeout_seconds = g_config.timeout;
  ::testing::Test::RecordProperty("points", points_text(points));
  ::testing::Test::RecordProperty("hint", hint);
}

// The compiler's messages of an exercise that did not compile (--compiler-messages), for the first
// of its items to fail on it ("\nthe compiler said:\n..."); later items point to that one.
std::string compiler_messages(const std::string& exercise) {
  static std::set<std::string> shown;
  if (g_config.compiler_messages_dir.empty()) return {};
  std::ifstream in(g_config.compiler_messages_dir + "/" + exercise + ".txt", std::ios::binary);
  if (!in) return {};
  if (!shown.insert(exercise).second) return " (the compiler's messages are under the first item of " + exercise + ")";
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return "; the compiler said:\n" + clip(text, 4000);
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
    const std::string messages = compiler_messages(exercise);
    if (!messages.empty()) {
      ADD_FAILURE() << "exercises/" << exercise << ".cpp does not compile, so none of its items can run" << messages;
    } else {
      ADD_FAILURE() << "no program to grade for " << exercise << ": '" << program
                    << "' does not exist (did exercises/" << exercise << ".cpp compile? ./workbench grade " << exercise
                    << " shows the compiler's messages)";
    }
    return std::nullopt;
  }
  // Each run in a folder of its own (mkdtemp): its input read-only, an empty working folder and
  // the answers folder (the answers come on a channel of their own, --answers FILE, so stdout and
  // stderr are the student's, shown in the feedback, and cost nothing).
  RunFolder folder;
  try {
    folder = make_run_folder(g_sandbox, data.dump(1));
  } catch (const std::exception& e) {
    set_status("error");
    ADD_FAILURE() << e.what();
    return std::nullopt;
  }
  ctl_test::RunLimits limits;
  limits.timeout_seconds = g_limits.timeout_seconds;
  limits.max_output_bytes = g_limits.max_output_bytes;
  limits.max_memory_bytes = g_limits.max_memory_bytes;
  limits.still_running = "ctl_grading: " + exercise + " --item " + item + " on " + variant + " is still running after " +
                         points_text(limits.timeout_seconds / 2.0) + " s (stopped at " + points_text(limits.timeout_seconds) + " s)";
  const std::filesystem::path answers = folder.answers / "answers.json";
  // every process of the run is gone when this returns
  const ctl_test::ProgramResult r = run_sandboxed(
      g_sandbox, folder, program, {"--item", item, "--input", folder.input.string(), "--answers", answers.string()}, limits);
  std::error_code ec;
  std::vector<std::string> written;
  for (const auto& entry : std::filesystem::directory_iterator(folder.work, ec)) written.push_back(entry.path().filename().string());
  // read before the folder goes, without following a link the program may have put there
  std::string answer_text;
  const bool answered = std::filesystem::symlink_status(answers, ec).type() == std::filesystem::file_type::regular;
  const bool answers_too_big = answered && std::filesystem::file_size(answers, ec) > limits.max_output_bytes;
  if (answered && !answers_too_big) {
    std::ifstream in(answers, std::ios::binary);
    answer_text.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }
  std::filesystem::remove_all(folder.root, ec);
  const std::string where = exercise + " --item " + item + " on " + variant;
  auto fail = [&](const std::string& status, const std::string& what) {
    set_status(status);
    ADD_FAILURE() << where << ": " << what << (r.out.empty() ? "" : "\nyour program printed: " + clip(r.out, 600))
                  << (r.err.empty() ? "" : "\nstderr: " + clip(r.err, 600));
    return std::nullopt;
  };
  if (r.timed_out) return fail("timeout", "no answer within " + points_text(limits.timeout_seconds) + " s (killed): an endless loop?");
  if (r.output_exceeded)
    return fail("output_limit", "printed more than " + std::to_string(limits.max_output_bytes) + " bytes (killed)");
  if (r.signal != 0)
    return fail("crashed", "crashed with signal " + std::to_string(r.signal) + " (" + strsignal(r.signal) +
                               "): look for an index out of range or a matrix of the wrong size");
  if (r.exit_code != 0) return fail("crashed", "exited with code " + std::to_string(r.exit_code));
  if (r.left_running)
    return fail("forbidden", "left a process running after it ended (killed): a graded program runs alone and ends with its answers");
  if (!written.empty())
    return fail("forbidden", "wrote files into its working folder (" + clip(written.front(), 80) + (written.size() > 1 ? ", ..." : "") +
                                 "): a graded program prints its answers and writes nothing");
  if (!answered) return fail("invalid_output", "wrote no answers (the exercise driver writes them when the program ends normally)");
  if (answers_too_big) return fail("output_limit", "wrote more than " + std::to_string(limits.max_output_bytes) + " bytes of answers");
  ItemOutput o = read_item_output(answer_text, item);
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
  if (hidden_variant()) {
    o << what << ": differs from the expected answer (largest difference " << err << ", tolerance " << tol
      << (got.allFinite() ? "" : "; not every number is finite") << ")";
    return wrong(o.str());
  }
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

namespace {
bool g_hidden_variant = false;
}  // namespace

bool hidden_variant() { return g_hidden_variant; }

void check_variants(const std::string& item, const json& lecture, const RandomData& random, const CheckAnswers& check) {
  std::vector<Variant> variants{{"the lecture's data", lecture}};
  std::mt19937_64 g = rng(current_suite() + ".item" + item);
  for (int k = 1; k <= kRandomVariants; ++k) {
    json d = lecture;
    const json r = random(g);
    for (auto it = r.begin(); it != r.end(); ++it) d[it.key()] = it.value();
    variants.push_back({"random variant " + std::to_string(k), d});
  }
  for (const Variant& v : variants) {
    SCOPED_TRACE("the --input data of " + v.label + ": " + v.data.dump());
    g_hidden_variant = &v != &variants.front();
    const std::optional<json> answers = run_item(item, v.data, v.label);
    const bool passed = answers && check(v, *answers);
    g_hidden_variant = false;
    if (!passed) return;
  }
}

bool is_list(const json& list, std::size_t n, const std::string& message) {
  return list.is_array() && list.size() == n ? true : wrong(message);
}

}  // namespace grade
