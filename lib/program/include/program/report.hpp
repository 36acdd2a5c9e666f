#pragma once
/// \file report.hpp
/// The printed report of a program: headings with the lecture's section numbers and Japanese
/// titles, labelled values as a student writes them, and (under --json) the same values as one
/// JSON object in the form of json_codec.hpp, from the same calls.
///
/// Every value call takes its JSON key first, then its label: r.value("overshoot", "overshoot",
/// Mp, "%"). A key starting with '/' is a JSON pointer into nested objects and arrays
/// ("/exp1/overshoot", "/runs/0/K"; a number token makes a new array, so "/items/1" needs an
/// existing object "items"); any other key is one object key. The key "" shows the value in the
/// text only. json(key, x) stores a value in the JSON only (tables whose text is printed by table()).
#include <Eigen/Core>
#include <complex>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "ctl/state_space.hpp"
#include "ctl/transfer_function.hpp"
#include "program/json_codec.hpp"
#include "program/options.hpp"
#include "program/text.hpp"

namespace program {

struct Figure;

class Report {
 public:
  Report(const ProgramInfo& info, const Options& options);
  /// The same report with every key below the JSON pointer `prefix` (an exercise item's
  /// answers: under("/items/2")). Shares the text output, the JSON and the figures.
  Report under(const std::string& prefix) const;

  const Options& options() const;
  Lang lang() const;
  /// True when the report prints text (not --json).
  bool text_mode() const;
  /// A phrase in the report's language.
  std::string tr(const Text& t) const { return t.in(lang()); }

  /// Chapter heading: "Chapter 3  System representation  (3. システムの表現)".
  void chapter(const std::string& number, const Text& title);
  /// Section heading with the lecture's number, e.g. section("3-4", {"From ...", "伝達関数から..."}).
  void section(const std::string& number, const Text& title);
  /// A paragraph (skipped under --brief unless `always`).
  void text(const Text& paragraph, bool always = false);
  /// The one-line interpretation of a result ("→ all poles in the left half plane: stable").
  void conclusion(const Text& line);

  void value(const std::string& key, const Text& label, double x, const std::string& unit = "");
  void integer(const std::string& key, const Text& label, long long x);
  void flag(const std::string& key, const Text& label, bool x, const Text& yes, const Text& no);
  void string(const std::string& key, const Text& label, const std::string& s);
  void matrix(const std::string& key, const Text& label, const Eigen::MatrixXd& M);
  void vector(const std::string& key, const Text& label, const Eigen::VectorXd& v);
  /// A complex number; JSON [re, im].
  void complex(const std::string& key, const Text& label, std::complex<double> z);
  /// Complex values such as poles; JSON: list of [re, im].
  void complex_vector(const std::string& key, const Text& label, const Eigen::VectorXcd& v);
  void polynomial(const std::string& key, const Text& label, const Eigen::VectorXd& p, const std::string& var = "s");
  /// G(s) written as a fraction; JSON: {"num": [...], "den": [...]}.
  void transfer_function(const std::string& key, const Text& label, const ctl::TransferFunction& G);
  /// State-space matrices A, B, C, D; JSON: {"A":..,"B":..,"C":..,"D":..}.
  void state_space(const std::string& key, const Text& label, const ctl::StateSpace& sys);
  /// A table with a header row (text only; its values go to the JSON through json()).
  void table(const std::vector<std::string>& header, const std::vector<std::vector<std::string>>& rows);

  /// Stores `x` (anything json_codec.hpp writes, or a JSON value) under `key` in the JSON only.
  template <typename T>
  void json(const std::string& key, const T& x) {
    put(key, to_json(x));
  }

  /// Writes the figure file (only with --plot): <plot_dir>/<figure.name>.json, with its place
  /// (FigurePlace: this program, the section last begun, the figure's number in the program).
  void figure(const Figure& fig);

  /// Prints the JSON object (under --json) and renders the figures written (under --plot, when
  /// a Python with matplotlib is found; otherwise one line says so). Returns the exit code 0.
  int finish();

 private:
  struct Impl;
  void put(const std::string& key, program::json value);
  std::shared_ptr<Impl> impl_;
  std::string prefix_;
};

/// The main() of every program: parses the options, runs `body` on a Report, prints the result,
/// and turns a ctl::Error (or any std::exception) into one line on stderr and exit code 1.
int run_program(int argc, char** argv, const ProgramInfo& info, const std::function<void(Report&)>& body);

}  // namespace program
