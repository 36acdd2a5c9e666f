// The data of each 演習 (exercises/data/exNN.json) and the programs' --input: the data file is
// what the program uses and what --help shows; a program copied anywhere has it built in; and an
// --input file that is not the data (a key unknown or missing, a value of another shape or not
// finite, not an object) stops the program with exit code 2 and a message naming the key — never
// a run on the lecture's data.
#include <gtest/gtest.h>

#include <filesystem>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "exercise_inputs.hpp"
#include "run_program.hpp"

using nlohmann::json;

namespace {

namespace fs = std::filesystem;

const std::vector<std::string> kExercises{"ex01", "ex02", "ex03", "ex04", "ex05", "ex06", "ex07", "ex08", "ex09", "ex10"};

// The solution where this course has one, else the skeleton.
std::string program_of(const std::string& exercise) {
  return fs::exists(ctl_test::program_path(exercise + "_solution")) ? exercise + "_solution" : exercise;
}

// program --input <data> with data written to a file.
ctl_test::ProgramResult run_on(const std::string& program, const std::string& data, const std::vector<std::string>& extra = {}) {
  const std::string file = ctl_test::temp_file(program + "_input.json", data);
  std::vector<std::string> args{"--json", "--input", file};
  args.insert(args.end(), extra.begin(), extra.end());
  const ctl_test::ProgramResult r = ctl_test::run_program(ctl_test::program_path(program), args);
  fs::remove(file);
  return r;
}

// The path of the first number inside `value` (a key's value), with a setter; false when it holds none.
bool first_number(json& value, const std::function<void(json&)>& set) {
  if (value.is_number()) {
    set(value);
    return true;
  }
  if (value.is_structured())
    for (json& v : value)
      if (first_number(v, set)) return true;
  return false;
}

class ExerciseInput : public ::testing::TestWithParam<std::string> {
 protected:
  std::string exercise() const { return GetParam(); }
  json lecture() const { return ctl_test::lecture_input(GetParam()); }

  // data is refused: exit code 2, nothing on stdout, and stderr holds every part.
  void expect_refused(const std::string& data, const std::vector<std::string>& parts, const std::string& what) const {
    SCOPED_TRACE(what);
    const ctl_test::ProgramResult r = run_on(exercise(), data);
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_EQ(r.out, "") << "a refused --input must not run the items";
    for (const std::string& part : parts) EXPECT_NE(r.err.find(part), std::string::npos) << "'" << part << "' in: " << r.err;
  }
};

TEST_P(ExerciseInput, TheDataFileIsWhatTheProgramUses) {
  const std::string program = program_of(exercise());
  const ctl_test::ProgramResult built_in_run = ctl_test::run_program(ctl_test::program_path(program), {"--json"});
  const ctl_test::ProgramResult given = run_on(program, lecture().dump());
  ASSERT_EQ(given.exit_code, 0) << given.err;
  EXPECT_EQ(given.out, built_in_run.out) << program << " --input (the data file's values) differs from its built-in data";
  const json built_in = ctl_test::run_json(program);
  if (program == exercise()) return;  // a skeleton: every item open
  for (const auto& [id, item] : built_in["items"].items()) EXPECT_EQ(item["status"], "answered") << id << ": " << item.dump();
}

TEST_P(ExerciseInput, HelpShowsEveryKeyOfTheDataFile) {
  const ctl_test::ProgramResult help = ctl_test::run_program(ctl_test::program_path(exercise()), {"--help"});
  ASSERT_EQ(help.exit_code, 0);
  const std::string& out = help.out;
  EXPECT_NE(out.find("--input must give every key"), std::string::npos) << out;
  const json file = ctl_test::exercise_data_file(exercise());
  for (const auto& [key, d] : file["keys"].items()) {
    // "  key   shape   meaning" on one line
    const std::size_t at = out.find("\n  " + key + " ");
    ASSERT_NE(at, std::string::npos) << key;
    const std::string line = out.substr(at + 1, out.find('\n', at + 1) - at - 1);
    EXPECT_NE(line.find(" " + d["shape"].get<std::string>() + " "), std::string::npos) << line;
    EXPECT_NE(line.find(d["meaning"].get<std::string>()), std::string::npos) << line;
  }
  const std::string heading = "The lecture's data (exercises/data/" + exercise() + ".json, built into the program):\n";
  const std::size_t at = out.find(heading);
  ASSERT_NE(at, std::string::npos) << out;
  const std::size_t from = at + heading.size();
  EXPECT_EQ(json::parse(out.substr(from, out.find('\n', from) - from)), lecture());
}

TEST_P(ExerciseInput, ACopiedProgramHasItsDataBuiltIn) {
  const std::string program = program_of(exercise());
  const fs::path folder = fs::temp_directory_path() / ("ctl_copied_" + program);
  fs::create_directories(folder);
  fs::copy_file(ctl_test::program_path(program), folder / program, fs::copy_options::overwrite_existing);
  ctl_test::RunLimits limits;
  limits.working_dir = folder.string();
  const ctl_test::ProgramResult copied = ctl_test::run_program((folder / program).string(), {"--json", "--item", "1"}, limits);
  const ctl_test::ProgramResult built = ctl_test::run_program(ctl_test::program_path(program), {"--json", "--item", "1"});
  fs::remove_all(folder);
  ASSERT_EQ(copied.exit_code, 0) << copied.err;
  EXPECT_EQ(copied.out, built.out);
}

TEST_P(ExerciseInput, AnUnknownKeyIsRefused) {
  // the longest key with its last letter doubled
  json data = lecture();
  std::string key;
  for (const auto& [k, v] : data.items())
    if (k.size() > key.size()) key = k;
  const std::string typo = key + key.back();
  data[typo] = data[key];
  data.erase(key);
  expect_refused(data.dump(), {"--input ", ": unknown key '" + typo + "' (did you mean '" + key + "'?)"}, "misspelt " + key);
  data = lecture();
  data["no_such_key"] = 1;
  expect_refused(data.dump(), {"unknown key 'no_such_key' (the keys are "}, "an extra key");
}

TEST_P(ExerciseInput, AMissingKeyIsRefused) {
  const json given = lecture();
  for (const auto& [key, value] : given.items()) {
    json data = given;
    data.erase(key);
    expect_refused(data.dump(), {"missing key '" + key + "' ("}, "without " + key);
  }
  expect_refused("{}", {"missing key '"}, "an empty object");
}

TEST_P(ExerciseInput, AValueOfAnotherShapeIsRefused) {
  const json given = lecture();
  for (const auto& [key, value] : given.items()) {
    json data = given;
    data[key] = "x";
    expect_refused(data.dump(), {"'" + key + "' must be ", ", got \"x\""}, key + " = \"x\"");
    data[key] = json::array({json::object()});
    expect_refused(data.dump(), {"'" + key}, key + " = [{}]");
  }
}

TEST_P(ExerciseInput, ANumberThatIsNotFiniteIsRefused) {
  int checked = 0;
  const json given = lecture();
  for (const auto& [key, value] : given.items()) {
    json data = given;
    if (!first_number(data[key], [](json& x) { x = "nan"; })) continue;
    ++checked;
    expect_refused(data.dump(), {"'" + key, "' must be finite, got \"nan\""}, key + " with nan");
    // 1e999 is not a double: the reader names where it stands
    data = given;
    first_number(data[key], [](json& x) { x = "@big@"; });
    std::string text = data.dump();
    text.replace(text.find("\"@big@\""), 7, "1e999");
    expect_refused(text, {"'" + key, "' must be finite, got 1e999"}, key + " with 1e999");
  }
  EXPECT_GT(checked, 0);
}

TEST_P(ExerciseInput, AnythingButOneObjectIsRefused) {
  expect_refused("[1, 2]", {"must be one JSON object"}, "a list");
  expect_refused("\"x\"", {"must be one JSON object"}, "a string");
  expect_refused("{\"A\": [[1, 2], [3", {"not JSON: "}, "cut off");
}

INSTANTIATE_TEST_SUITE_P(Exercises, ExerciseInput, ::testing::ValuesIn(kExercises));

// The issue's example: 演習8 with the pole sets misspelt runs nothing and says what is meant.
TEST(ExerciseInputEx08, MisspeltPoleSets) {
  json data = ctl_test::lecture_input("ex08");
  data["polesets"] = json::parse("[[-2, -2, -2, -2]]");
  data.erase("pole_sets");
  const ctl_test::ProgramResult r = run_on("ex08", data.dump());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.out, "");
  EXPECT_NE(r.err.find("unknown key 'polesets' (did you mean 'pole_sets'?)"), std::string::npos) << r.err;
}

}  // namespace
