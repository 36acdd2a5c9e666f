#include <gtest/gtest.h>

#include <ctl/ctl.hpp>
#include <program/program.hpp>
#include <nlohmann/json.hpp>

namespace {

TEST(Report, FormatsNumbersAsStudentsWriteThem) {
  EXPECT_EQ(program::format_number(3.0), "3");
  EXPECT_EQ(program::format_number(-0.0), "0");
  EXPECT_EQ(program::format_number(0.5), "0.5");
  EXPECT_EQ(program::format_number(1.0 / 3.0), "0.333333");
  EXPECT_EQ(program::format_number(std::numeric_limits<double>::infinity()), "Inf");
  EXPECT_EQ(program::format_number(std::nan("")), "NaN");
  EXPECT_EQ(program::format_complex({-0.5, 0.8660254037844386}, 4), "-0.5 + 0.866j");
  EXPECT_EQ(program::format_complex({-1.0, -2.0}), "-1 - 2j");
  EXPECT_EQ(program::format_complex({2.0, 1e-17}), "2");
  EXPECT_EQ(program::format_complex({0.0, -3.0}), "-3j");
}

TEST(Report, FormatsPolynomials) {
  Eigen::VectorXd p(4);
  p << 1, 1, -1, 2;
  EXPECT_EQ(program::format_polynomial(p), "s^3 + s^2 - s + 2");
  Eigen::VectorXd q(3);
  q << 0, -2.5, 0;
  EXPECT_EQ(program::format_polynomial(q, "z"), "-2.5 z");
  EXPECT_EQ(program::format_polynomial(Eigen::VectorXd::Zero(1)), "0");
}

TEST(Report, AlignsMatrixColumns) {
  Eigen::MatrixXd M(2, 2);
  M << 0, 1, -10, -0.5;
  EXPECT_EQ(program::format_matrix(M, ""), "[    0     1 ]\n[  -10  -0.5 ]");
}

TEST(Report, FigureJsonRoundTrips) {
  program::Axes ax;
  ax.xlabel = "t [s]";
  Eigen::VectorXd x(3), y(3);
  x << 0, 1, 2;
  y << 0, std::numeric_limits<double>::quiet_NaN(), 4;
  ax.add("y", x, y);
  program::Figure fig{"f", "title", {ax}};
  const nlohmann::json j = nlohmann::json::parse(fig.to_json());
  EXPECT_EQ(j["axes"][0]["xlabel"], "t [s]");
  EXPECT_EQ(j["axes"][0]["series"][0]["y"][2], 4.0);
  EXPECT_TRUE(j["axes"][0]["series"][0]["y"][1].is_null());  // json_codec.hpp: NaN as null, a gap
  EXPECT_THROW(ax.add("bad", x, Eigen::VectorXd(2)), ctl::DimensionError);
}

// Labels are UTF-8 by convention only: bytes that are not (a label cut inside a character, say)
// come out as U+FFFD instead of stopping the writer with nlohmann's type_error 316 (found by
// designing the fuzz target fuzz_figure_file).
TEST(Report, FigureJsonReplacesBytesThatAreNotUtf8) {
  program::Axes ax;
  ax.title = "\xe3\x81";  // the first two of the three bytes of あ
  program::Figure fig{"f", "\xff title", {ax}};
  std::string text;
  ASSERT_NO_THROW(text = fig.to_json());
  const nlohmann::json j = nlohmann::json::parse(text);
  EXPECT_EQ(j["title"], "\xef\xbf\xbd title");
  EXPECT_EQ(j["axes"][0]["title"], "\xef\xbf\xbd");
}

}  // namespace

// A key starting with '/' is a JSON pointer: nested run objects and tables of objects.
TEST(Report, JsonPointerKeysBuildNestedObjectsAndArrays) {
  program::ProgramInfo info;
  info.name = "test";
  program::Options options;
  options.json = true;
  testing::internal::CaptureStdout();
  {
    program::Report report(info, options);
    report.json("/exp1/overshoot", 0.25);
    report.json("/table/1/Kp", 3.0);
    report.json("plain", 1.5);
    report.finish();
  }
  const nlohmann::json j = nlohmann::json::parse(testing::internal::GetCapturedStdout());
  EXPECT_DOUBLE_EQ(j.at("exp1").at("overshoot").get<double>(), 0.25);
  ASSERT_TRUE(j.at("table").is_array());
  ASSERT_EQ(j.at("table").size(), 2u);
  EXPECT_TRUE(j.at("table")[0].is_null());
  EXPECT_DOUBLE_EQ(j.at("table")[1].at("Kp").get<double>(), 3.0);
  EXPECT_DOUBLE_EQ(j.at("plain").get<double>(), 1.5);
}
