#pragma once
/// \file report.hpp
/// What every program prints, in one place: the command line every program accepts (--help,
/// --json, --plot [DIR], --lang en|ja, --brief, --input FILE), headings with the lecture's section
/// numbers and Japanese titles, aligned matrices, complex numbers, polynomials and transfer
/// functions written as a student writes them, and the same results as one JSON object under
/// --json (keys documented by each program's --help).
#include <Eigen/Core>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "ctl/transfer_function.hpp"

namespace ctl {

struct Figure;

/// Output language of headings and labels.
enum class Lang { En, Ja };

/// A phrase in English and Japanese (the Japanese follows the lecture's wording). A single
/// string serves both languages (symbols, equation numbers).
struct Text {
  std::string en, ja;
  Text() = default;
  Text(const char* both) : en(both), ja(both) {}  // NOLINT: implicit on purpose
  Text(std::string both) : en(both), ja(std::move(both)) {}  // NOLINT
  Text(std::string english, std::string japanese) : en(std::move(english)), ja(std::move(japanese)) {}
  const std::string& in(Lang lang) const { return lang == Lang::Ja && !ja.empty() ? ja : en; }
};

/// One documented key of a program's --json output (listed by --help).
struct JsonKey {
  std::string key, meaning;
};

/// What a program is: its name, the lecture section it mirrors and its JSON keys, for --help.
struct ProgramInfo {
  std::string name;
  Text title;
  std::string sections;  ///< e.g. "3-1 .. 3-6, 演習3"
  std::vector<JsonKey> json_keys;
  bool takes_input = false;  ///< accepts --input FILE.json (exercise programs)
};

/// The parsed command line.
struct Options {
  bool json = false;       ///< print one JSON object instead of text
  bool brief = false;      ///< the course tour: headings and key results only
  bool plot = false;       ///< write figure files (and render them when matplotlib is present)
  std::string plot_dir;    ///< where figures go (default out/<program>)
  Lang lang = Lang::En;
  std::string input_file;  ///< --input FILE.json
};

/// Parses argv. Prints the help text and exits 0 on --help; prints the problem and exits 2 on an
/// unknown or malformed option (programs are run by students: one clear line, no stack trace).
Options parse_options(int argc, char** argv, const ProgramInfo& info);

/// Formatting of numbers as the programs print them (6 significant digits, exact integers
/// without a decimal point, -0 printed as 0).
std::string format_number(double x, int digits = 6);
/// a + bj / a - bj (j as in the lecture).
std::string format_complex(std::complex<double> z, int digits = 6);
/// s^3 + 2 s^2 - 0.5 s + 1 from descending coefficients; `var` is s or z.
std::string format_polynomial(const Eigen::VectorXd& p, const std::string& var = "s");
/// Rows of text with the columns right-aligned; no trailing newline.
std::string format_matrix(const Eigen::MatrixXd& M, const std::string& indent = "  ");

/// The printed report of a program: text for people, or (with --json) one JSON object for
/// machines, from the same calls. Each value call takes an optional JSON key (a key starting with
/// '/' is a JSON pointer into nested objects and arrays, "/exp1/overshoot"); values without a
/// key appear only in the text, values with an empty label only in the JSON. finish() prints the
/// JSON and renders figures.
class Report {
 public:
  Report(const ProgramInfo& info, const Options& options);
  ~Report();
  Report(const Report&) = delete;
  Report& operator=(const Report&) = delete;

  const Options& options() const;
  Lang lang() const;

  /// Chapter heading: "Chapter 3  System representation  (3. システムの表現)".
  void chapter(const std::string& number, const Text& title);
  /// Section heading with the lecture's number, e.g. section("3-4", {"From ...", "伝達関数から..."}).
  void section(const std::string& number, const Text& title);
  /// A paragraph (skipped under --brief unless `always`).
  void text(const Text& paragraph, bool always = false);
  /// The one-line interpretation of a result ("→ all poles in the left half plane: stable").
  void conclusion(const Text& line);

  void value(const Text& label, double x, const std::string& unit = "", const std::string& key = "");
  void integer(const Text& label, long long x, const std::string& key = "");
  void flag(const Text& label, bool x, const Text& yes, const Text& no, const std::string& key = "");
  void string(const Text& label, const std::string& s, const std::string& key = "");
  void matrix(const Text& label, const Eigen::MatrixXd& M, const std::string& key = "");
  void vector(const Text& label, const Eigen::VectorXd& v, const std::string& key = "");
  /// Complex values such as poles; JSON: list of [re, im].
  void complex_vector(const Text& label, const Eigen::VectorXcd& v, const std::string& key = "");
  void polynomial(const Text& label, const Eigen::VectorXd& p, const std::string& key = "",
                  const std::string& var = "s");
  /// G(s) written as a fraction; JSON: {"num": [...], "den": [...]}.
  void transfer_function(const Text& label, const TransferFunction& G, const std::string& key = "");
  /// State-space matrices A, B, C, D; JSON: {"A":..,"B":..,"C":..,"D":..}.
  void state_space(const Text& label, const StateSpace& sys, const std::string& key = "");
  /// A table with a header row (text only; under --json use the value calls).
  void table(const std::vector<std::string>& header, const std::vector<std::vector<std::string>>& rows);

  /// Writes the figure file (only with --plot): <plot_dir>/<figure.name>.json.
  void figure(const Figure& fig);

  /// Prints the JSON object (under --json) and renders the figures written (under --plot, when
  /// a Python with matplotlib is found; otherwise one line says so). Returns the exit code 0.
  int finish();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// The main() of every program: parses the options, runs `body` on a Report, prints the result,
/// and turns a ctl::Error (or any std::exception) into one line on stderr and exit code 1.
int run_program(int argc, char** argv, const ProgramInfo& info, const std::function<void(Report&)>& body);

}  // namespace ctl
