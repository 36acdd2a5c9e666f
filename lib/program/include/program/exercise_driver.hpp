#pragma once
// The command line, data and output shared by every exercise program (exNN and exNN_solution).
//
// An exercise is a list of items; each item reads its data from one JSON object (the lecture's
// data of exercises/data/exNN.json, built into the program, or the --input FILE.json that gives
// every key of it; program/exercise_data.hpp checks the file against that definition), calls the
// item function of exercises/exNN.hpp (the student's skeleton or the reference solution,
// whichever was linked) and writes its answers to the program's Report under items/<K>: as text
// for people, or as JSON for the grader (program/report.hpp; values in the form of
// program/json_codec.hpp).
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
// program ran to the end, 2 for a bad command line or an --input file that is unreadable, not
// JSON, or not the data of exercises/data/exNN.json (a key unknown or missing, a value of
// another shape or not finite: the message names the key and what was expected), and 1 when the
// built-in data file itself is broken.
#include <ctl/ctl.hpp>

#include <complex>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "program/exercise_data.hpp"
#include "program/figure.hpp"
#include "program/json_codec.hpp"
#include "program/report.hpp"

namespace exercise {

using program::json;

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
// Index of time s on the grid t (ValueError when s is not a grid point).
Eigen::Index grid_index(const Eigen::VectorXd& t, double s);

// G as text: (num)/(den).
std::string tf_text(const ctl::TransferFunction& G);
// A student's state equation with one input, one output and n states (DimensionError naming `what` otherwise).
void check_siso(const ctl::StateSpace& sys, Eigen::Index n, const std::string& what);

struct Item {
  std::string id;       // what --item takes: "1", "2", ...
  std::string section;  // the lecture's label, e.g. "演習8-2"
  program::Text title;
  // Reads the data, calls the item function, writes the answers. Throws what the item throws.
  std::function<void(const json& data, program::Report& out)> run;
};

struct Exercise {
  program::ProgramInfo info;  // name, title, sections; takes_input is set by run()
  // The text of exercises/data/exNN.json (program/exercise_data.hpp: the keys with their shapes,
  // meanings and the lecture's values), built in by exercises/CMakeLists.txt as exNN::data_json
  // of the generated exNN_data.hpp.
  std::string_view data;
  std::vector<Item> items;
};

// The main() of an exercise program.
int run(int argc, char** argv, Exercise exercise);

// The lecture's data of the exercise (its data file).
json lecture_data(const Exercise& exercise);
// Runs the items `ids` (every item when empty) on `data`: a heading per item, its answers under
// items/<K> of `report`, an open or failing item written as its status (the form above).
void run_items(const Exercise& exercise, const json& data, program::Report& report, const std::vector<std::string>& ids);

}  // namespace exercise
