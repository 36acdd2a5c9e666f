// The quadcopter case study as a student reads it (English text, --brief, --plot): its conclusions
// are whole sentences, 図A/図B draw the optimal line and P control as the text describes them
// (太い青い点線, 太い赤い点線), and the PID impulse panel has a y range that fits the responses, the
// off-scale jumps h(0+) = Kqp Kq Td/τ named with the values the responses start from.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <string>

#include "json_values.hpp"
#include "run_program.hpp"

namespace {

using nlohmann::json;

struct Run {
  ctl_test::ProgramResult result;
  std::filesystem::path dir;
};

// One text run with the figure files written (not rendered: CTL_PLOT_SCRIPT=/bin/true).
const Run& run() {
  static const Run r = [] {
    Run x;
    x.dir = std::filesystem::temp_directory_path() / "ctl_quadcopter_figures_test";
    std::filesystem::remove_all(x.dir);
    setenv("CTL_PLOT_SCRIPT", "/bin/true", 1);
    x.result = ctl_test::run_program(ctl_test::program_path("case_quadcopter"), {"--brief", "--plot", x.dir.string()},
                                     240.0 * ctl_test::kSanitizerSlowdown);
    return x;
  }();
  return r;
}

json figure(const std::string& name) {
  std::ifstream f(run().dir / (name + ".json"));
  if (!f) {
    ADD_FAILURE() << "no figure file " << name << ".json in " << run().dir;
    return json::object();
  }
  return json::parse(f);
}

const json& series(const json& axes, const std::string& label) {
  for (const json& s : axes["series"])
    if (s["label"] == label) return s;
  ADD_FAILURE() << "no series '" << label << "' in the axes " << axes["title"];
  static const json none = json::object();
  return none;
}

TEST(QuadcopterText, ConclusionsAreWholeSentences) {
  ASSERT_EQ(run().result.exit_code, 0) << run().result.err;
  // A conclusion (a line "  → ...") that ends on a word that cannot end an English sentence was
  // cut off, as "…; the printed gains are" was.
  const std::set<std::string> dangling = {"a", "an", "the", "are", "is", "of", "to", "and", "or", "but", "with",
                                          "for", "by", "than", "as", "from", "in", "on", "at", "that", "which"};
  std::istringstream text(run().result.out);
  int conclusions = 0;
  for (std::string line; std::getline(text, line);) {
    const std::size_t arrow = line.find("→ ");
    if (arrow == std::string::npos) continue;
    ++conclusions;
    std::string last = line.substr(line.find_last_of(' ') + 1);
    while (!last.empty() && std::ispunct(static_cast<unsigned char>(last.back()))) last.pop_back();
    EXPECT_EQ(dangling.count(last), 0u) << "cut-off conclusion: " << line;
  }
  EXPECT_GE(conclusions, 5);
  // Section 1's conclusion says what the printed gains are.
  EXPECT_NE(run().result.out.find("the printed gains (Kp = 10.3, Kq = 9.11, Kr = 2.15) follow from the geometry"),
            std::string::npos);
}

TEST(QuadcopterFigures, FiguresAAndBInTheTextsColours) {
  ASSERT_EQ(run().result.exit_code, 0) << run().result.err;
  const json fig = figure("figure_A_B");
  ASSERT_EQ(fig["axes"].size(), 2u);
  const json &a = fig["axes"][0], &b = fig["axes"][1];
  // 図A: the peaks' line thick blue dotted, P control thick red dotted; 図B: the same blue line.
  for (const json* ax : {&a, &b}) {
    const json& optimal = series(*ax, "optimal line (blue dotted)");
    EXPECT_EQ(optimal.value("style", ""), "dotted");
    EXPECT_EQ(optimal.value("color", ""), "blue");
  }
  const json& p = series(a, "P control (red dotted)");
  EXPECT_EQ(p.value("style", ""), "dotted");
  EXPECT_EQ(p.value("color", ""), "red");
  // The P line is the closed form PM = 90° - atan(ωc τ) (τ from the plant of section 2: 0.0192587 s).
  const double tau = 0.0192587, deg = 180 / std::acos(-1.0);
  for (std::size_t i = 0; i < p["x"].size(); ++i)
    EXPECT_NEAR(ctl_test::num(p["y"][i]), 90 - std::atan(ctl_test::num(p["x"][i]) * tau) * deg, 1e-3);
  // Each Ti curve has one colour, neither the text's blue nor its red, the same in A and B.
  std::map<std::string, std::string> colour_in_a;
  for (const json& s : a["series"]) colour_in_a[s["label"]] = s.value("color", "");
  int curves = 0;
  for (const json& s : b["series"]) {
    const std::string label = s["label"];
    if (label.rfind("Ti = ", 0) != 0) continue;
    ++curves;
    const std::string colour = s.value("color", "");
    EXPECT_FALSE(colour.empty()) << label;
    EXPECT_EQ(colour, colour_in_a[label]) << label;
    EXPECT_EQ(colour.find("blue"), std::string::npos) << label;
    EXPECT_EQ(colour.find("red"), std::string::npos) << label;
  }
  EXPECT_EQ(curves, 7);
}

TEST(QuadcopterFigures, PidImpulsePanelFitsTheResponses) {
  ASSERT_EQ(run().result.exit_code, 0) << run().result.err;
  const json fig = figure("pid_responses");
  ASSERT_EQ(fig["axes"].size(), 3u);
  const json& ax = fig["axes"][1];
  ASSERT_TRUE(ax.contains("ylim"));
  const double lo = ctl_test::num(ax["ylim"][0]), hi = ctl_test::num(ax["ylim"][1]);
  ASSERT_LT(lo, hi);
  int off_scale = 0;
  double tallest = 0.0;
  for (const json& s : ax["series"]) {
    const std::vector<double> y = ctl_test::vec(s["y"]);
    ASSERT_GT(y.size(), 10u);
    // After its initial fall every response lies inside the range.
    std::size_t k = 0;
    while (k + 1 < y.size() && y[k + 1] < y[k]) ++k;
    for (std::size_t i = k; i < y.size(); ++i) {
      EXPECT_GE(y[i], lo) << s["label"] << " at " << i;
      EXPECT_LE(y[i], hi) << s["label"] << " at " << i;
      tallest = std::max(tallest, y[i]);
    }
    // A jump above the range is named in the label, with the initial value theorem's h(0+) that
    // the computed response starts from.
    const std::string label = s["label"];
    const std::size_t at = label.find("h(0+) = Kqp Kq Td/τ = ");
    if (y[0] > hi) {
      ++off_scale;
      ASSERT_NE(at, std::string::npos) << label;
      EXPECT_NE(label.find("off scale"), std::string::npos) << label;
      const double named = std::stod(label.substr(at + std::string("h(0+) = Kqp Kq Td/τ = ").size()));
      EXPECT_NEAR(named, y[0], 1e-3 * y[0]) << label;
    } else {
      EXPECT_EQ(at, std::string::npos) << label;
    }
  }
  // Ti = 0.001 and 0.01 jump to about 2000 and 200; the range is that of the rest (about 20), which
  // fills it: not flattened.
  EXPECT_EQ(off_scale, 2);
  EXPECT_GT(tallest - lo, 0.8 * (hi - lo));
  EXPECT_LT(hi, 50.0);
}

}  // namespace
