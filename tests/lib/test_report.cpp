#include <gtest/gtest.h>

#include <ctl/ctl.hpp>
#include <program/program.hpp>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>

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

// A series' colour and the axes' y range reach the file only when set (matplotlib's colour cycle
// and a range fitted to the data otherwise).
TEST(Report, FigureJsonHasColoursAndYRangeWhenSet) {
  program::Axes ax;
  Eigen::VectorXd x(2), y(2);
  x << 0, 1;
  y << 0, 100;
  ax.add("optimal line", x, y, "dotted", "blue").add("other", x, y);
  ax.ymin = -1;
  ax.ymax = 20;
  program::Axes fitted;
  fitted.add("y", x, y);
  fitted.ymin = 0;  // one bound only: fitted
  const nlohmann::json j = nlohmann::json::parse(program::Figure{"f", "t", {ax, fitted}}.to_json());
  EXPECT_EQ(j["axes"][0]["series"][0]["style"], "dotted");
  EXPECT_EQ(j["axes"][0]["series"][0]["color"], "blue");
  EXPECT_FALSE(j["axes"][0]["series"][1].contains("color"));
  EXPECT_EQ(j["axes"][0]["ylim"], nlohmann::json::array({-1.0, 20.0}));
  EXPECT_FALSE(j["axes"][1].contains("ylim"));
  EXPECT_FALSE(j.contains("place"));  // not written by a Report
}

// Report::figure writes each figure with its place: the program, the section begun last (also
// under --json, which prints no heading) and its number among the program's figures.
TEST(Report, FiguresCarryTheirPlace) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "ctl_report_place_test";
  std::filesystem::remove_all(dir);
  program::ProgramInfo info;
  info.name = "ch99_test";
  program::Options options;
  options.json = true;
  options.plot = true;
  options.plot_dir = dir.string();
  program::Report r(info, options);
  program::Axes ax;
  Eigen::VectorXd x(2);
  x << 0, 1;
  ax.add("y", x, x);
  r.section("9-1", {"First", "第一"});
  r.figure(program::Figure{"fig9-1_a", "a", {ax}});
  r.figure(program::Figure{"fig9-2_b", "b", {ax}});
  r.section("9-3", {"Third", "第三"});
  r.under("/items/1").figure(program::Figure{"ex9-1_c", "c", {ax}});
  auto place = [&](const std::string& name) {
    std::ifstream f(dir / (name + ".json"));
    return nlohmann::json::parse(f)["place"];
  };
  const nlohmann::json a = place("fig9-1_a"), b = place("fig9-2_b"), c = place("ex9-1_c");
  EXPECT_EQ(a["program"], "ch99_test");
  EXPECT_EQ(a["section"], "9-1");
  EXPECT_EQ(a["section_title"]["ja"], "第一");
  EXPECT_EQ(a["order"], 1);
  EXPECT_EQ(b["section"], "9-1");
  EXPECT_EQ(b["order"], 2);
  EXPECT_EQ(c["section"], "9-3");
  EXPECT_EQ(c["section_title"]["en"], "Third");
  EXPECT_EQ(c["order"], 3);
  std::filesystem::remove_all(dir);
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
