// The 演習 in the chapter programs (chapters/chapter_exercise.hpp): their answers live in
// solutions/ only. For each chapter N = 1 .. 10, one test:
//   - built without the reference solutions (<build>/without_solutions/chNN_*, the same code as
//     a build without solutions/), the chapter says where the exercise is, its JSON names only
//     the program, and no answer of exNN_solution appears in its text or its JSON: no number of
//     the solution's answers that is not also in the lecture's data of exNN or a simple value
//     (an integer, a multiple of 1/8), to the digits the chapter prints (4 significant) or
//     exactly in the JSON;
//   - built with them (bin/chNN_*), the chapter's walk-through is the solution's: its items in
//     the JSON are exactly those of exNN_solution --json.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <regex>
#include <set>
#include <string>
#include <vector>

#include "exercise_inputs.hpp"
#include "run_program.hpp"
#include "test_paths.hpp"

namespace {

using nlohmann::json;

void numbers_of(const json& v, std::vector<double>& out) {
  if (v.is_number()) out.push_back(v.get<double>());
  if (v.is_structured())
    for (const json& x : v) numbers_of(x, out);
}

// A value a chapter may well print for reasons of its own: an integer or a multiple of 1/8.
bool simple(double x) { return std::abs(x * 8.0 - std::round(x * 8.0)) < 1e-9 * std::max(1.0, std::abs(x)); }

std::string four_digits(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", x);
  return buf;
}

// The chapter programs with an 演習, as built without the reference solutions.
std::vector<std::string> chapters_with_exercises() {
  std::vector<std::string> out;
  for (const std::string& p : ctl_test::programs())
    if (std::regex_match(p, std::regex("ch(0[1-9]|10)_.*")) &&
        std::filesystem::exists(ctl_test::without_solutions_dir() + "/" + p))
      out.push_back(p);
  return out;
}

// Answers that are also results of a worked example of the lecture in the same chapter (the
// lecture itself prints them there), with the example.
bool shared_with_an_example(const std::string& chapter, double answer) {
  struct Shared {
    const char* chapter;
    std::vector<double> values;
    const char* why;
  };
  static const std::vector<Shared> shared{
      {"ch05", {-1.3532099641993232, 0.17660498209966269, -1.202820819285479, 1.202820819285479},
       "the roots of s³ + s² + s + 2: the example (5-2) of 5-2, also a system of 演習5-1"}};
  for (const Shared& s : shared)
    if (chapter.rfind(s.chapter, 0) == 0)
      for (double v : s.values)
        if (std::abs(v - answer) <= 1e-12 * std::max(1.0, std::abs(v))) return true;
  return false;
}

class ChapterExercise : public testing::TestWithParam<std::string> {};

TEST_P(ChapterExercise, AnswersOnlyWithTheSolutions) {
  const std::string chapter = GetParam();
  const std::string ex = "ex" + chapter.substr(2, 2);
  const std::string without = ctl_test::without_solutions_dir() + "/" + chapter;

  const json solution = ctl_test::run_json(ex + "_solution");
  ASSERT_TRUE(solution.contains("items")) << ex << "_solution --json";

  // With the solutions: the walk-through is the solution program's own output.
  const json walked = ctl_test::run_json(chapter);
  ASSERT_TRUE(walked.contains("exercise")) << chapter << " has no exercise walk-through";
  EXPECT_EQ(walked["exercise"]["program"], ex + "_solution");
  ASSERT_FALSE(walked["exercise"]["items"].empty()) << chapter << " walks through no item of " << ex;
  for (const auto& [id, item] : walked["exercise"]["items"].items()) {
    ASSERT_TRUE(solution["items"].contains(id)) << chapter << " shows item " << id << ", which " << ex << " lacks";
    EXPECT_EQ(item.dump(), solution["items"][id].dump()) << chapter << ": item " << id << " differs from " << ex << "_solution";
  }

  // Without them: the pointer, and none of the answers.
  const ctl_test::ProgramResult text = ctl_test::run_program(without, {}, 240);
  ASSERT_EQ(text.exit_code, 0) << text.err;
  EXPECT_NE(text.out.find("./workbench run " + ex), std::string::npos) << chapter << " does not say where the exercise is";
  const ctl_test::ProgramResult as_json = ctl_test::run_program(without, {"--json"}, 240);
  ASSERT_EQ(as_json.exit_code, 0) << as_json.err;
  const json doc = json::parse(as_json.out);
  EXPECT_EQ(doc["exercise"], json::parse("{\"program\": \"" + ex + "\", \"reference\": \"absent\"}"));

  std::vector<double> data, answers, printed;
  numbers_of(ctl_test::lecture_input(ex), data);
  for (const auto& [id, item] : solution["items"].items()) numbers_of(item, answers);
  numbers_of(doc, printed);
  std::set<std::string> data_text;
  for (double x : data) data_text.insert(four_digits(x));
  std::set<std::string> reported;
  for (double a : answers) {
    if (!std::isfinite(a) || simple(a) || data_text.count(four_digits(a))) continue;
    const std::string t = four_digits(a);
    if (shared_with_an_example(chapter, a)) continue;
    const std::regex as_token("(^|[^0-9.])" + std::regex_replace(t, std::regex("[.+]"), "\\$&") + "($|[^0-9.eE])");
    if (std::regex_search(text.out, as_token) && reported.insert(t).second)
      ADD_FAILURE() << chapter << " without solutions/ prints " << t << ", an answer of " << ex << "_solution";
    for (double x : printed)
      if (x == a && reported.insert("json " + t).second)
        ADD_FAILURE() << chapter << " without solutions/ has " << a << " in its JSON, an answer of " << ex << "_solution";
  }
}

INSTANTIATE_TEST_SUITE_P(Chapters, ChapterExercise, testing::ValuesIn(chapters_with_exercises()),
                         [](const testing::TestParamInfo<std::string>& info) { return info.param.substr(0, 4); });

}  // namespace
