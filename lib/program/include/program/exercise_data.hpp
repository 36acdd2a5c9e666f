#pragma once
// The data of an 演習, defined once: exercises/data/exNN.json states every key of the program's
// --input object with its shape, its meaning and the lecture's value,
//
//   {"exercise": "ex08", "note": "...",
//    "keys": {"A": {"shape": "matrix", "meaning": "the system matrix (n x n)", "value": [[0, 1], [-2, -3]]},
//             "ode": {"shape": "object", "meaning": "...", "fields": {"a": {"shape": "number", "meaning": "..."}, ...},
//                     "value": {"a": 1}}, ...}}
//
// and is built into the programs exNN and exNN_solution (exercises/CMakeLists.txt generates
// exNN_data.hpp holding its text), which read the lecture's data, the --help schema and the
// checks of an --input file from it.
//
// Shapes (the JSON form of program/json_codec.hpp, every number finite):
//   number, integer (a whole number), complex (a number or [re, im]), string (with "one of": [...]
//   the values it may take), vector (a flat list of numbers), complex vector (a list of complex),
//   matrix (a list of rows of equal length), column ([0, 0, 1] or [[0], [0], [1]]), row ([9, 0, 1]
//   or [[9, 0, 1]]), transfer function ({"num": vector, "den": vector}), object (the keys "fields"
//   lists, each with its shape and meaning; "optional": true lets one be left out), and
//   "list of X" for X any of the plurals: numbers, integers, complex numbers, strings, vectors,
//   complex vectors, matrices, columns, rows, transfer functions, objects.
#include <memory>
#include <string>
#include <string_view>

#include "program/json_codec.hpp"

namespace exercise {

using program::json;

struct Shape;

class DataDefinition {
 public:
  // Reads the text of a data file (`source` names it in messages). Throws ctl::ValueError when
  // the text is not a data file of the form above or a lecture value does not have its shape.
  DataDefinition(std::string_view text, const std::string& source);

  // The lecture's data: {key: value} for every key.
  const json& lecture_data() const { return lecture_; }
  // The keys with their shapes and meanings, one line each (the fields of an object indented
  // under it), for --help.
  std::string schema() const;
  // Accepts an --input object that gives every key with a value of its shape. Throws
  // ctl::ValueError naming the first key that is unknown, missing, of another shape or not
  // finite, and what was expected: "unknown key 'polesets' (did you mean 'pole_sets'?)",
  // "missing key 'weights' (list of vectors: ...)", "'A' must be a matrix (a list of rows of
  // equal length), got \"x\"", "'x0[1]' must be finite, got \"nan\"".
  void check(const json& input) const;
  // The --input object of a file's text, checked (check above). Throws ctl::ValueError when the
  // text is not JSON ("not JSON: ...") or not the data; a number beyond the range of a double
  // names its key: "'dt' must be finite, got 1e999 (beyond the range of a double)".
  json read_input(std::string_view text) const;

 private:
  std::shared_ptr<const Shape> keys_;  // an object shape: the keys are its fields
  json lecture_;
};

}  // namespace exercise
