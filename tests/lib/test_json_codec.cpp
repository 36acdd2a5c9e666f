// Program support's one JSON form (program/json_codec.hpp) and the report's key-first values
// (program/report.hpp): what every --json output, figure file, --input file and the grader share.
#include <gtest/gtest.h>

#include <ctl/ctl.hpp>
#include <program/program.hpp>

#include <cmath>
#include <limits>

#include "expect_error.hpp"

namespace {

using program::json;

const double kNaN = std::numeric_limits<double>::quiet_NaN();
const double kInf = std::numeric_limits<double>::infinity();

// A report of a program run with --json.
program::Report json_report() {
  program::ProgramInfo info;
  info.name = "test";
  program::Options options;
  options.json = true;
  return program::Report(info, options);
}

TEST(JsonCodec, WritesEachFormAsDocumented) {
  EXPECT_EQ(program::to_json(1.5), json(1.5));
  // Non-finite numbers stay numbers in memory and are written as null (their status: below).
  EXPECT_EQ(program::to_json(kNaN).dump(), "null");
  EXPECT_EQ(program::to_json(kInf).dump(), "null");
  EXPECT_EQ(program::to_json(-kInf).get<double>(), -kInf);
  EXPECT_EQ(program::to_json(0.1).dump(), "0.1");  // full precision: the shortest text that reads back exactly
  EXPECT_EQ(program::to_json(1.0 / 3.0).get<double>(), 1.0 / 3.0);
  EXPECT_EQ(program::to_json(std::complex<double>(-1, 2)), json::parse("[-1, 2]"));
  const Eigen::Vector3d v(1, kNaN, 3);
  EXPECT_EQ(program::to_json(v).dump(), "[1.0,null,3.0]");
  Eigen::MatrixXd M(2, 2);
  M << 1, 2, 3, 4;
  EXPECT_EQ(program::to_json(M), json::parse("[[1, 2], [3, 4]]"));
  // A matrix with one column stays a list of rows; a vector expression is a flat list.
  EXPECT_EQ(program::to_json(Eigen::MatrixXd(M.col(0))), json::parse("[[1], [3]]"));
  EXPECT_EQ(program::to_json(M.col(1)), json::parse("[2, 4]"));
  Eigen::VectorXcd p(2);
  p << std::complex<double>(-1, 1), std::complex<double>(-1, -1);
  EXPECT_EQ(program::to_json(p), json::parse("[[-1, 1], [-1, -1]]"));
  const ctl::TransferFunction G = ctl::tf(Eigen::VectorXd::Ones(1), Eigen::Vector3d(1, 3, 2));
  // Both polynomials full length, as MATLAB's tfdata gives them.
  EXPECT_EQ(program::to_json(G), json::parse(R"({"num": [0, 0, 1], "den": [1, 3, 2]})"));
  const ctl::TransferFunction improper = ctl::tf(Eigen::Vector3d(1, 0, 0), Eigen::Vector2d(1, 1));
  EXPECT_EQ(program::to_json(improper), json::parse(R"({"num": [1, 0, 0], "den": [0, 1, 1]})"));
  const ctl::StateSpace sys = ctl::ss(M, Eigen::Vector2d(0, 1), Eigen::RowVector2d(1, 0), Eigen::MatrixXd::Zero(1, 1));
  EXPECT_EQ(program::to_json(sys)["B"], json::parse("[[0], [1]]"));
}

TEST(JsonCodec, StatesWhereTheNonFiniteNumbersAreAndPutsThemBack) {
  const json v{{"a", {1.0, kInf}}, {"b", {{"c/d", kNaN}}}, {"e", -kInf}};
  EXPECT_EQ(program::non_finite_status(v), json::parse(R"({"/a/1": "inf", "/b/c~1d": "nan", "/e": "-inf"})"));
  EXPECT_EQ(program::non_finite_status(kInf), json::parse(R"({"": "inf"})"));
  EXPECT_EQ(program::non_finite_status(json{{"a", 1}}), json::object());
  // As a program writes it and a reader gets it back.
  json doc = json::parse(R"({"gm": null, "gm_status": {"": "inf"}, "items": {"1": {"y": [1, null], "y_status": {"/1": "nan"}}}})");
  program::restore_non_finite(doc);
  EXPECT_EQ(doc.size(), 2u);  // the status keys are gone
  EXPECT_EQ(doc["gm"].get<double>(), kInf);
  EXPECT_TRUE(std::isnan(doc["items"]["1"]["y"][1].get<double>()));
  EXPECT_EQ(doc["items"]["1"]["y"][0], 1);
  // A status that does not point at a null of its key is an error, not a silent change.
  json wrong = json::parse(R"({"gm": 3, "gm_status": {"": "inf"}})");
  EXPECT_THROW_MESSAGE(program::restore_non_finite(wrong), ctl::ValueError, "does not point at a null of 'gm'");
  json orphan = json::parse(R"({"gm_status": {"": "inf"}})");
  EXPECT_THROW_MESSAGE(program::restore_non_finite(orphan), ctl::ValueError, "has no value 'gm' beside it");
  json unknown = json::parse(R"({"gm": null, "gm_status": {"": "huge"}})");
  EXPECT_THROW_MESSAGE(program::restore_non_finite(unknown), ctl::ValueError, "must be \"inf\", \"-inf\" or \"nan\"");
}

// Through the text a program prints: a Report writes, restore_non_finite and the readers read back.
TEST(JsonCodec, ReadsBackWhatItWrites) {
  Eigen::MatrixXd M(2, 3);
  M << 1, -kInf, 3, 0.1, kNaN, 1e-300;
  const Eigen::Vector2d v(0.25, kInf);
  Eigen::VectorXcd p(1);
  p << std::complex<double>(0.5, -2);
  program::Report report = json_report();
  report.json("M", M);
  report.json("/runs/0/v", v);  // beside the nearest object key: /runs/0/v_status
  report.json("/runs/1/v", Eigen::Vector2d(1, 2));
  report.json("/grid/0", kInf);  // an array element: its status is the array's, "grid_status"
  report.json("p", p);
  report.value("gm", "gm", kInf);
  report.value("gm", "gm", 3.0);  // written again, finite: its status goes
  testing::internal::CaptureStdout();
  report.finish();
  json doc = json::parse(testing::internal::GetCapturedStdout());
  EXPECT_EQ(doc["M_status"], json::parse(R"({"/0/1": "-inf", "/1/1": "nan"})"));
  EXPECT_EQ(doc["runs"][0]["v_status"], json::parse(R"({"/1": "inf"})"));
  EXPECT_EQ(doc["grid_status"], json::parse(R"({"/0": "inf"})"));
  EXPECT_FALSE(doc.contains("gm_status"));
  program::restore_non_finite(doc);
  const Eigen::MatrixXd back = program::matrix_from_json(doc["M"], "M");
  ASSERT_EQ(back.rows(), 2);
  ASSERT_EQ(back.cols(), 3);
  EXPECT_EQ(back(0, 1), -kInf);
  EXPECT_TRUE(std::isnan(back(1, 1)));
  EXPECT_EQ(back(1, 0), 0.1);  // 17 digits: exact
  EXPECT_EQ(back(1, 2), 1e-300);
  EXPECT_EQ(program::vector_from_json(doc["runs"][0]["v"], "v"), v);
  EXPECT_EQ(program::complex_vector_from_json(doc["p"], "p"), p);
  EXPECT_EQ(program::number_from_json(doc["gm"], "gm"), 3.0);
  EXPECT_EQ(program::number_from_json(doc["grid"][0], "grid"), kInf);
  EXPECT_EQ(program::complex_from_json(json(2.0), "z"), std::complex<double>(2, 0));  // a plain number is real
  // A null that no status explains is not a number.
  EXPECT_THROW_MESSAGE(program::number_from_json(json(nullptr), "'gm'"), ctl::ValueError, "'gm' must be a number (got null)");
}

TEST(JsonCodec, ReadersNameWhatIsWrong) {
  EXPECT_THROW_MESSAGE(program::number_from_json(json("seven"), "'dt'"), ctl::ValueError, "'dt' must be a number",
                       "seven");
  EXPECT_THROW_MESSAGE(program::vector_from_json(json(3), "'p'"), ctl::DimensionError, "'p' must be a list of numbers");
  EXPECT_THROW_MESSAGE(program::vector_from_json(json::parse(R"([1, "x"])"), "'p'"), ctl::ValueError,
                       "'p'[1] must be a number");
  EXPECT_THROW_MESSAGE(program::matrix_from_json(json::parse("[1, 2]"), "'A'"), ctl::DimensionError,
                       "'A' must be a list of rows");
  EXPECT_THROW_MESSAGE(program::matrix_from_json(json::parse("[[1, 2], [3]]"), "'A'"), ctl::DimensionError,
                       "the rows of 'A' differ in length (2 and 1)");
  EXPECT_THROW_MESSAGE(program::complex_from_json(json::parse("[1, 2, 3]"), "'z'"), ctl::ValueError,
                       "'z' must be a number or [re, im]");
  // Long values are cut at a character boundary in messages.
  const std::string excerpt = program::json_excerpt(json(std::string(100, 'a') + "é"), 20);
  EXPECT_LE(excerpt.size(), 20u);
  EXPECT_EQ(excerpt.substr(excerpt.size() - 3), "...");
}

// The report in --json mode: key first, "" for text only, json() for the JSON only, pointers,
// and under() for an exercise item's answers.
TEST(JsonCodec, ReportStoresKeyFirstValuesInTheOneForm) {
  program::Report report = json_report();
  report.value("x", "x", kNaN, "s");
  report.value("", "text only", 2.0);
  report.complex("z", "z", {1, -1});
  report.json("/table/0/K", Eigen::Vector2d(1, 2));
  report.json("a/b", 1);  // a plain key is one key, even with a slash
  report.json("items", json::object());  // as the exercise driver does: "1" is then a key, not an index
  program::Report item = report.under("/items/1");
  item.matrix("K", "K", Eigen::MatrixXd::Identity(2, 2));
  item.json("status", "answered");
  EXPECT_FALSE(report.text_mode());
  testing::internal::CaptureStdout();
  report.finish();
  const json out = json::parse(testing::internal::GetCapturedStdout());
  EXPECT_TRUE(out["x"].is_null());
  EXPECT_EQ(out["x_status"], json::parse(R"({"": "nan"})"));
  EXPECT_EQ(out["z"], json::parse("[1, -1]"));
  EXPECT_EQ(out["table"][0]["K"], json::parse("[1, 2]"));  // a pointer into a new array
  EXPECT_EQ(out["a/b"], 1);
  EXPECT_EQ(out["items"]["1"]["K"], json::parse("[[1, 0], [0, 1]]"));
  EXPECT_EQ(out["items"]["1"]["status"], "answered");
  EXPECT_EQ(out.size(), 6u);  // x, x_status, z, table, a/b, items: the text-only value is not in the JSON
}

TEST(JsonCodec, ReportNamesAKeyItCannotFill) {
  program::Report report = json_report();
  report.value("x", "x", 1.0);
  EXPECT_THROW_MESSAGE(report.value("/x/y", "y", 2.0), ctl::ValueError, "Report: key '/x/y'");
}

}  // namespace
