#pragma once
// The command line, data and output shared by every exercise program (exNN and exNN_solution).
//
// An exercise is a list of items; each item reads its data from one JSON object (the lecture's
// data, with the keys of --input FILE.json replacing the lecture's), calls the item function of
// exercises/exNN.hpp (the student's skeleton or the reference solution, whichever was linked) and
// writes its answers through an Answers object: as text for people, or as JSON for the grader.
//
//   exNN [--item K] [--input FILE.json] [--json] [--plot [DIR]] [--lang en|ja]
//
// --json prints one object:
//   {"exercise": "ex08", "program": "ex08", "items": {"1": ITEM, "2": ITEM, ...}}
// with ITEM one of
//   {"status": "answered", "title": "...", <answer keys of the item>}
//   {"status": "open", "title": "...", "hint": "<the skeleton's hint>"}     (ctl::NotImplemented)
//   {"status": "error", "title": "...", "message": "<what went wrong>"}     (any other error)
// An item that is open or fails does not stop the others; the exit code is 0 whenever the
// program ran to the end (2 for a bad command line or an unreadable --input file).
#include <ctl/ctl.hpp>

#include <complex>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace exercise {

using json = nlohmann::json;

// Reading the data: matrices are lists of rows, vectors flat lists; complex numbers are a number
// or [re, im]. Throws ctl::DimensionError / ctl::ValueError naming the key when the shape is wrong.
Eigen::MatrixXd matrix(const json& data, const std::string& key);
Eigen::VectorXd vector(const json& data, const std::string& key);
// A column b: [[0], [0], [1]] or the flat list [0, 0, 1].
Eigen::MatrixXd column(const json& data, const std::string& key);
// A row c: [[9, 0, 1]] or the flat list [9, 0, 1].
Eigen::MatrixXd row(const json& data, const std::string& key);
double number(const json& data, const std::string& key);
int integer(const json& data, const std::string& key);
Eigen::VectorXcd complex_vector(const json& value, const std::string& what);
std::complex<double> complex_number(const json& value, const std::string& what);
// A list of vectors ([[1, 0, 0], [0, 1, 0]]).
std::vector<Eigen::VectorXd> vector_list(const json& data, const std::string& key);
// The uniform grid 0, dt, ..., t_end (t_end a multiple of dt within 1e-9, else ValueError).
Eigen::VectorXd time_grid(double t_end, double dt);
// Index of time s on the grid t (ValueError when s is not a grid point).
Eigen::Index grid_index(const Eigen::VectorXd& t, double s);

// JSON of values (non-finite numbers as "inf", "-inf", "nan", as the chapter programs write them).
json to_json(double x);
json to_json(const Eigen::MatrixXd& M);  // list of rows
json to_json(const Eigen::VectorXd& v);  // flat list
json to_json(const Eigen::VectorXcd& v);  // list of [re, im]
json to_json(std::complex<double> z);     // [re, im]
json to_json(const ctl::TransferFunction& G);  // {num, den}
json to_json(const ctl::StateSpace& sys);      // {A, B, C, D}
// G as text: (num)/(den).
std::string tf_text(const ctl::TransferFunction& G);
// A student's state equation with one input, one output and n states (DimensionError naming `what` otherwise).
void check_siso(const ctl::StateSpace& sys, Eigen::Index n, const std::string& what);

// Where an item writes its answers: the JSON object of the item and, in text mode, the report.
class Answers {
 public:
  Answers(json& out, ctl::Report* report, const ctl::Options& options) : out_(out), report_(report), options_(options) {}
  bool text() const { return report_ != nullptr; }
  const ctl::Options& options() const { return options_; }
  ctl::Lang lang() const { return options_.lang; }
  std::string tr(const ctl::Text& t) const { return t.in(options_.lang); }

  // Each call stores json[key] (key non-empty) and, in text mode, prints the labelled value.
  void value(const ctl::Text& label, double x, const std::string& key);
  void string(const ctl::Text& label, const std::string& s, const std::string& key);
  void matrix(const ctl::Text& label, const Eigen::MatrixXd& M, const std::string& key);
  void vector(const ctl::Text& label, const Eigen::VectorXd& v, const std::string& key);
  void complex_vector(const ctl::Text& label, const Eigen::VectorXcd& v, const std::string& key);
  void complex(const ctl::Text& label, std::complex<double> z, const std::string& key);
  void polynomial(const ctl::Text& label, const Eigen::VectorXd& p, const std::string& key);
  // A value stored only in the JSON (lists of runs and the like).
  void put(const std::string& key, json value) { out_[key] = std::move(value); }
  // Text only.
  void text(const ctl::Text& paragraph) const;
  void table(const std::vector<std::string>& header, const std::vector<std::vector<std::string>>& rows) const;
  void conclusion(const ctl::Text& line) const;
  // Written only with --plot (and rendered in text mode when matplotlib is present).
  void figure(const ctl::Figure& fig);

 private:
  json& out_;
  ctl::Report* report_;
  const ctl::Options& options_;
};

struct Item {
  std::string id;       // what --item takes: "1", "2", ...
  std::string section;  // the lecture's label, e.g. "演習8-2"
  ctl::Text title;
  // Reads the data, calls the item function, writes the answers. Throws what the item throws.
  std::function<void(const json& data, Answers& out)> run;
};

struct Exercise {
  ctl::ProgramInfo info;      // name, title, sections; takes_input is set by run()
  std::string input_schema;   // the --input keys, for --help
  json lecture_data;          // the default data (every key of the schema)
  std::vector<Item> items;
};

// The main() of an exercise program.
int run(int argc, char** argv, Exercise exercise);

// A time series on figure axes, thinned to about 1000 intervals.
void plot(ctl::Axes& ax, const std::string& label, const Eigen::VectorXd& t, const Eigen::VectorXd& y);
ctl::Axes time_axes(const std::string& title, const std::string& ylabel);

}  // namespace exercise
