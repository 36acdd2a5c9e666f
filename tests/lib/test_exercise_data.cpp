// The definition of an 演習's data (program/exercise_data.hpp): a data file's keys with their
// shapes and the lecture's values, the --help schema, and the checks of an --input object
// (unknown, missing, wrong shape, not finite: each names the key and what was expected).
#include <gtest/gtest.h>

#include <program/exercise_data.hpp>

#include <ctl/errors.hpp>
#include <string>

#include "expect_error.hpp"

namespace {

using exercise::DataDefinition;
using program::json;

// One key of each shape the exercises use, and an object and a list of objects with their fields.
const char* const kFile = R"json({"exercise": "ex99", "note": "a test",
  "keys": {
    "A": {"shape": "matrix", "meaning": "the system matrix (n x n)", "value": [[0, 1], [-2, -3]]},
    "b": {"shape": "column", "meaning": "the input column", "value": [0, 1]},
    "c": {"shape": "row", "meaning": "the output row", "value": [[1, 0]]},
    "n": {"shape": "integer", "meaning": "a count", "value": 3},
    "dt": {"shape": "number", "meaning": "the step", "value": 0.01},
    "z": {"shape": "complex", "meaning": "a complex number", "value": [1, -1]},
    "x0": {"shape": "vector", "meaning": "the initial state", "value": [1, 0]},
    "poles": {"shape": "complex vector", "meaning": "poles", "value": [-1, [-2, 1]]},
    "pole_sets": {"shape": "list of complex vectors", "meaning": "pole lists", "value": [[-1, -1], [-3, [-2, 1]]]},
    "weights": {"shape": "list of vectors", "meaning": "the [q, r]", "value": [[1, 1]]},
    "plant": {"shape": "transfer function", "meaning": "G(s)", "value": {"num": [1], "den": [1, 1]}},
    "ode": {"shape": "object", "meaning": "x' + a x = u",
      "fields": {"a": {"shape": "number", "meaning": "a"}, "steps": {"shape": "integer", "meaning": "steps"}},
      "value": {"a": 1, "steps": 50}},
    "references": {"shape": "list of objects", "meaning": "the references",
      "fields": {"kind": {"shape": "string", "meaning": "the kind", "one of": ["step", "sine"]},
                 "omega": {"shape": "number", "meaning": "the frequency of a sine", "optional": true}},
      "value": [{"kind": "step"}, {"kind": "sine", "omega": 1}]}
  }})json";

const DataDefinition& definition() {
  static const DataDefinition d(kFile, "ex99.json");
  return d;
}

// The lecture's data with `key` set to the JSON `value`.
json with(const std::string& key, const std::string& value) {
  json d = definition().lecture_data();
  d[key] = json::parse(value);
  return d;
}

TEST(ExerciseData, LectureDataIsEveryKeysValue) {
  const json& d = definition().lecture_data();
  EXPECT_EQ(d.size(), 13u);
  EXPECT_EQ(d["A"], json::parse("[[0, 1], [-2, -3]]"));
  EXPECT_EQ(d["references"][1]["omega"], 1);
  EXPECT_NO_THROW(definition().check(d));
}

TEST(ExerciseData, SchemaListsKeysInTheFilesOrderWithShapeAndMeaning) {
  const std::string s = definition().schema();
  EXPECT_NE(s.find("  A           matrix                   the system matrix (n x n)\n"), std::string::npos) << s;
  EXPECT_LT(s.find("  A "), s.find("  b "));
  EXPECT_LT(s.find("  poles "), s.find("  pole_sets "));
  EXPECT_NE(s.find("    steps"), std::string::npos) << "an object's fields indented under it: " << s;
  EXPECT_NE(s.find("(optional) the frequency of a sine"), std::string::npos) << s;
  EXPECT_NE(s.find("the kind (one of \"step\", \"sine\")"), std::string::npos) << s;
}

TEST(ExerciseData, AcceptsEveryFormOfAShape) {
  for (const auto& [key, value] : std::vector<std::pair<std::string, std::string>>{
           {"b", "[[0], [1]]"}, {"c", "[1, 0]"}, {"n", "3.0"}, {"z", "2"}, {"poles", "[]"}, {"references", "[]"}})
    EXPECT_NO_THROW(definition().check(with(key, value))) << key << " = " << value;
}

TEST(ExerciseData, UnknownAndMissingKeysAreNamed) {
  json d = definition().lecture_data();
  d["polesets"] = d["pole_sets"];
  d.erase("pole_sets");
  EXPECT_THROW_MESSAGE(definition().check(d), ctl::ValueError, "^unknown key 'polesets' (did you mean 'pole_sets'?)$");
  EXPECT_THROW_MESSAGE(definition().check(with("zzz", "1")), ctl::ValueError, "unknown key 'zzz' (the keys are A, b, c, n,");
  d = definition().lecture_data();
  d.erase("weights");
  EXPECT_THROW_MESSAGE(definition().check(d), ctl::ValueError, "^missing key 'weights' (list of vectors: the [q, r])$");
  EXPECT_THROW_MESSAGE(definition().check(with("ode", R"({"a": 1})")), ctl::ValueError, "^missing key 'steps' in 'ode' (integer: steps)$");
  EXPECT_THROW_MESSAGE(definition().check(with("plant", R"({"nom": [1], "den": [1]})")), ctl::ValueError,
                       "^unknown key 'nom' in 'plant' (did you mean 'num'?)$");
  EXPECT_THROW_MESSAGE(definition().check(with("references", R"([{"kind": "sine", "omga": 1}])")), ctl::ValueError,
                       "^unknown key 'omga' in 'references[0]' (did you mean 'omega'?)$");
}

TEST(ExerciseData, AWrongShapeNamesTheKeyAndWhatWasExpected) {
  const std::vector<std::pair<std::string, std::vector<std::string>>> cases{
      {R"({"A": "x"})", {"^'A' must be a matrix (a list of rows of equal length), got \"x\"$"}},
      {R"({"A": [1, 2]})", {"^'A' must be a matrix"}},
      {R"({"A": [[1, 2], [3]]})", {"^'A' must be a matrix", "row 1 has 1 entries, row 0 has 2"}},
      {R"({"A": [[1, true]]})", {"^'A[0][1]' must be a number, got true$"}},
      {R"({"b": [[0, 1]]})", {"^'b' must be a column"}},
      {R"({"c": [[1], [0]]})", {"^'c' must be a row"}},
      {R"({"n": 2.5})", {"^'n' must be an integer (a whole number), got 2.5$"}},
      {R"({"dt": [0.01]})", {"^'dt' must be a number, got [0.01]$"}},
      {R"({"z": [1, 2, 3]})", {"^'z' must be a complex number (a number or [re, im])"}},
      {R"({"x0": {"a": 1}})", {"^'x0' must be a vector (a flat list of numbers)"}},
      {R"({"pole_sets": [[-1], "x"]})", {"^'pole_sets[1]' must be a complex vector"}},
      {R"({"weights": [[1, "1"]]})", {"^'weights[0][1]' must be a number, got \"1\"$"}},
      {R"({"plant": [1, 2]})", {"^'plant' must be a transfer function"}},
      {R"({"ode": 1})", {"^'ode' must be an object with the keys a, steps, got 1$"}},
      {R"({"references": [{"kind": "ramp"}]})", {"^'references[0].kind' must be one of \"step\", \"sine\", got \"ramp\"$"}},
  };
  for (const auto& [change, message] : cases) {
    json d = definition().lecture_data();
    d.update(json::parse(change));
    EXPECT_THROW_MESSAGE(definition().check(d), ctl::ValueError, message) << change;
  }
}

TEST(ExerciseData, NonFiniteNumbersAreNamed) {
  EXPECT_THROW_MESSAGE(definition().check(with("x0", R"([1, "nan"])")), ctl::ValueError, "^'x0[1]' must be finite, got \"nan\"$");
  EXPECT_THROW_MESSAGE(definition().check(with("dt", R"("inf")")), ctl::ValueError, "^'dt' must be finite");
  EXPECT_THROW_MESSAGE(definition().check(with("poles", R"([[-1, "-inf"]])")), ctl::ValueError, "^'poles[0][1]' must be finite");
  EXPECT_THROW_MESSAGE(definition().check(with("pole_sets", R"([["nan"]])")), ctl::ValueError, "^'pole_sets[0][0]' must be finite");
  EXPECT_THROW_MESSAGE(definition().check(with("z", R"("inf")")), ctl::ValueError, "^'z' must be finite");
  // 1e999 is not a double: the reader names where it stands
  std::string text = definition().lecture_data().dump();
  text.replace(text.find("\"dt\":0.01"), 9, "\"dt\":1e999");
  EXPECT_THROW_MESSAGE(definition().read_input(text), ctl::ValueError, "^'dt' must be finite, got 1e999 (beyond the range of a double)$");
  text = definition().lecture_data().dump();
  text.replace(text.find("\"x0\":[1,0]"), 10, "\"x0\":[1,-1e400]");
  EXPECT_THROW_MESSAGE(definition().read_input(text), ctl::ValueError, "^'x0[1]' must be finite, got -1e400");
}

TEST(ExerciseData, ReadInputTakesOneCompleteObject) {
  EXPECT_EQ(definition().read_input(definition().lecture_data().dump()), definition().lecture_data());
  EXPECT_THROW_MESSAGE(definition().read_input("[1, 2]"), ctl::ValueError, "^the data must be one JSON object");
  EXPECT_THROW_MESSAGE(definition().read_input("{\"A\": [[1"), ctl::ValueError, "^not JSON: ");
  EXPECT_THROW_MESSAGE(definition().read_input(""), ctl::ValueError, "^not JSON: ");
  EXPECT_THROW_MESSAGE(definition().read_input("{}"), ctl::ValueError, "^missing key 'A'");
}

TEST(ExerciseData, ABrokenDefinitionIsReportedWithItsPlace) {
  const std::vector<std::pair<std::string, std::string>> cases{
      {"{", "^f.json: not JSON: "},
      {R"({"keys": {}})", "^f.json key: must be an object of one or more definitions$"},
      {R"({"kees": {}})", "^f.json: unknown member 'kees'$"},
      {R"({"keys": {"A": {"shape": "tensor", "meaning": "m", "value": 1}}})", "^f.json key 'A': unknown shape 'tensor'$"},
      {R"({"keys": {"A": {"shape": "list of lists", "meaning": "m", "value": 1}}})", "^f.json key 'A': unknown shape 'list of lists'$"},
      {R"({"keys": {"A": {"shape": "matrix", "value": 1}}})", "^f.json key 'A': needs \"meaning\": a string$"},
      {R"({"keys": {"A": {"shape": "matrix", "meaning": "m"}}})", "^f.json key 'A': needs \"value\": the lecture's value$"},
      {R"({"keys": {"A": {"shape": "matrix", "meaning": "m", "value": 1, "optional": true}}})", "^f.json key 'A': unknown member 'optional'$"},
      {R"({"keys": {"A": {"shape": "object", "meaning": "m", "value": {}}}})", "^f.json key 'A': an object needs \"fields\"$"},
      {R"({"keys": {"A": {"shape": "number", "meaning": "m", "one of": ["a"], "value": 1}}})", "^f.json key 'A': \"one of\" is a list"},
      {R"({"keys": {"A": {"shape": "matrix", "meaning": "m", "value": [1, 2]}}})", "^f.json: the lecture's value: 'A' must be a matrix"},
  };
  for (const auto& [text, message] : cases) EXPECT_THROW_MESSAGE(DataDefinition(text, "f.json"), ctl::ValueError, message) << text;
}

}  // namespace
