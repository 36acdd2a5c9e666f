#pragma once
// The autograder's framework (grader.cpp; its command line, score table and results.json:
// grader_main.cpp): every graded test is a GoogleTest TEST named exNN.itemK_what (grading/exNN.cpp)
// that declares its points and its hint for the student (GRADE), runs the program under test as a
// child process for one item on the lecture's data and on seeded random variants of it
// (check_variants, through run_item), and compares the answers with references it computes
// itself with ctl. Pass or fail is decided only here: whatever the child does (crash, hang,
// garbage, huge output, a fake "PASSED", an early exit) ends that item's run with 0 points for the
// item and nothing else.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cstddef>
#include <functional>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "grader_output.hpp"

namespace grade {

// Per-test limits of one run of the program under test (--timeout overrides the time limit).
struct Limits {
  double timeout_seconds = 20.0;
  std::size_t max_output_bytes = std::size_t(1) << 20;  // stdout + stderr: 1 MB
#if defined(__SANITIZE_ADDRESS__)
  std::size_t max_memory_bytes = 0;  // AddressSanitizer reserves terabytes of address space
#else
  std::size_t max_memory_bytes = std::size_t(1) << 30;  // address space: 1 GiB
#endif
};

// First line of every graded test: its points, the hint shown to a student when it fails
// (what is asked, which lecture section to reread), and the limits of its runs.
void declare(double points, const std::string& hint, const Limits& limits = {});
#define GRADE(points, hint) ::grade::declare((points), (hint))

// The outcome of a test that failed, shown in the score table: open, wrong, error, crashed,
// timeout, output_limit, invalid_output, forbidden (wrote files), missing. A failed test without
// one is "wrong".
void set_status(const std::string& status);

// Runs the program of this test's exercise (the test suite's name) as
//   PROGRAM --item ITEM --input <the data, read-only> --answers <a file in a folder of its own>
// in an empty folder of its own, in the sandbox (sandbox.hpp), within the limits; a program that
// leaves files there or a process behind is "forbidden" (a graded program writes its answers and
// nothing else), and returns the item's object of its answers when its status is "answered". Otherwise records
// the status, adds a failure that says what happened (in `variant`), and returns nullopt.
std::optional<json> run_item(const std::string& item, const json& data, const std::string& variant);

// A random generator for the test's variants: seeded by --seed (or CTL_GRADE_SEED) and `salt`.
std::mt19937_64 rng(const std::string& salt);
double uniform(std::mt19937_64& g, double lo, double hi);
int uniform_int(std::mt19937_64& g, int lo, int hi);

// Comparisons that add a failure (expected, got, in which variant) and set the status "wrong"
// when |got - want| > atol + rtol·max|want| anywhere, or when the sizes differ. NaN never passes.
bool close(const std::string& what, const Eigen::MatrixXd& got, const Eigen::MatrixXd& want, double rtol, double atol);
bool close(const std::string& what, double got, double want, double rtol, double atol);
// Polynomials compared after normalizing both to monic (the leading coefficient 1).
bool same_polynomial(const std::string& what, const Eigen::VectorXd& got, const Eigen::VectorXd& want, double rtol);
// A set of roots compared through the coefficients of the polynomial they make (independent of
// order and robust for repeated roots): poly(got) against the monic `want`.
bool same_roots(const std::string& what, const Eigen::VectorXcd& got, const Eigen::VectorXd& want, double rtol);
// Adds a failure with the message and status "wrong"; returns false.
bool wrong(const std::string& message);

// One variant of an exercise's data: "the lecture's data" or "random variant K".
struct Variant {
  std::string label;
  json data;
};

// How many random variants each graded test runs after the lecture's data.
constexpr int kRandomVariants = 3;
// One random variant's data: the keys it returns replace the lecture's.
using RandomData = std::function<json(std::mt19937_64&)>;
// The checks of one variant's answers against references computed from v.data: false (after a
// failure was added, e.g. by close or wrong) ends the test.
using CheckAnswers = std::function<bool(const Variant& v, const json& answers)>;

// The variant loop of every graded test: the lecture's data, then kRandomVariants variants drawn
// from rng("<exercise>.item<item>") by `random` (all drawn first); for each, runs the program on
// it (run_item) and checks its answers; ends at the first variant whose run or check fails.
void check_variants(const std::string& item, const json& lecture, const RandomData& random, const CheckAnswers& check);

// True while check_variants checks a random variant: the student does not see those, so a failure
// says which check failed and by how much, never the expected answer (which a submission could
// otherwise collect and replay). The lecture's data shows expected and got.
bool hidden_variant();

// A list answer: true when `list` is an array of n entries, otherwise wrong(message).
bool is_list(const json& list, std::size_t n, const std::string& message);

}  // namespace grade
