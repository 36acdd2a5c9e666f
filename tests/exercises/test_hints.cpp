// The hints of the skeletons are code a student can type: every hint of exercises/exNN.cpp shows
// C++ between backticks (tests/hints/hint_code.hpp), and that code compiles with the student's
// flags and runs on the lecture's data without an error. The programs build/hint_check/exNN are
// the skeletons with each hint's code run just before its throw, so each of their items must
// stay "open": an item that ends in "error" ran hint code that stopped (a size mismatch, a
// wrong argument) on the data the student starts from.
#include <gtest/gtest.h>

#include <fstream>
#include <iterator>
#include <string>

#include "hint_code.hpp"
#include "run_program.hpp"
#include "test_paths.hpp"

namespace {

std::string read(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::string exercise_name(int n) { return std::string("ex") + (n < 10 ? "0" : "") + std::to_string(n); }

TEST(HintCode, FragmentsBecomeStatementsOnTheThrowsLine) {
  const std::string source =
      "int f(int a) {\n"
      "  throw ctl::NotImplemented(\"x: `int b = a + 1;` then \"\n"
      "                            \"`b * 2`\");\n"
      "}\n";
  const auto hints = hint_code::hints(source);
  ASSERT_EQ(hints.size(), 1u);
  EXPECT_EQ(hints[0].line, 2);
  EXPECT_EQ(hints[0].text, "x: `int b = a + 1;` then `b * 2`");
  ASSERT_EQ(hints[0].code.size(), 2u);
  EXPECT_EQ(hint_code::statement(hints[0].code[0]), "int b = a + 1;");
  EXPECT_EQ(hint_code::statement(hints[0].code[1]), "(void)(b * 2);");
  EXPECT_EQ(hint_code::statement("for (int i = 0; i < 2; ++i) { f(i); }"), "for (int i = 0; i < 2; ++i) { f(i); }");
  EXPECT_EQ(hint_code::with_hint_code(source, "s.cpp"),
            "int f(int a) {\n"
            "  {\n#line 2 \"s.cpp\"\nint b = a + 1; (void)(b * 2); \n}\n#line 2 \"s.cpp\"\n"
            "throw ctl::NotImplemented(\"x: `int b = a + 1;` then \"\n"
            "                            \"`b * 2`\");\n"
            "}\n");
}

TEST(HintCode, AnUnclosedBacktickOrLiteralIsAnError) {
  EXPECT_THROW(hint_code::hints("throw ctl::NotImplemented(\"a `b\");"), std::runtime_error);
  EXPECT_THROW(hint_code::hints("throw ctl::NotImplemented(\"a\nb\");"), std::runtime_error);
  EXPECT_THROW(hint_code::hints("throw ctl::NotImplemented(message);"), std::runtime_error);
}

class Hints : public ::testing::TestWithParam<int> {};

TEST_P(Hints, EveryHintShowsCode) {
  const std::string name = exercise_name(GetParam());
  const auto hints = hint_code::hints(read(ctl_test::source_dir() + "/exercises/" + name + ".cpp"));
  ASSERT_GE(hints.size(), 3u) << name;
  for (const auto& h : hints) EXPECT_FALSE(h.code.empty()) << name << ".cpp:" << h.line << ": no code in the hint: " << h.text;
}

TEST_P(Hints, HintCodeRunsOnTheLecturesData) {
  const std::string name = exercise_name(GetParam());
  const ctl_test::ProgramResult r = ctl_test::run_program(ctl_test::hint_check_dir() + "/" + name, {"--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_GE(j.at("items").size(), 3u);
  for (const auto& [id, item] : j.at("items").items())
    EXPECT_EQ(item.at("status"), "open") << name << " item " << id << ": the hint's code stopped: " << item.value("message", "");
}

INSTANTIATE_TEST_SUITE_P(Exercises, Hints, ::testing::Range(1, 11),
                         [](const auto& info) { return exercise_name(info.param); });

}  // namespace
