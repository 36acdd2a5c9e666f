// Fuzz target: the figure-file writer (program::Figure::to_json, what Figure::write puts in the file)
// fed arbitrary figures: any number of axes and series, labels that are not UTF-8, series of any
// length with NaN, infinities, subnormal and huge values, series whose x and y differ in length.
// Properties: Axes::add rejects different lengths with ctl::DimensionError and nothing else;
// to_json never throws and is JSON; reading it back gives every axis, series and label count,
// every finite number exactly (17 significant digits) and each non-finite one as null
// (json_codec.hpp: a gap in the curve).
#include <ctl/errors.hpp>
#include <program/figure.hpp>
#include <program/json_codec.hpp>

#include <cmath>
#include <nlohmann/json.hpp>

#include "fuzz_check.hpp"

namespace fuzz {

namespace {

Eigen::VectorXd numbers(Bytes& in, std::size_t n) {
  Eigen::VectorXd v(static_cast<Eigen::Index>(n));
  for (std::size_t k = 0; k < n; ++k) v(static_cast<Eigen::Index>(k)) = in.number();
  return v;
}

void check_numbers(const nlohmann::json& got, const std::vector<double>& want, const std::string& what) {
  check(got.is_array() && got.size() == want.size(), what + ": one entry per number");
  for (std::size_t k = 0; k < want.size(); ++k) {
    if (std::isfinite(want[k]))
      check(got[k].is_number() && got[k].get<double>() == want[k], what + ": a finite number reads back exactly");
    else
      check(got[k].is_null(), what + ": a non-finite number is written as null (json_codec.hpp)");
  }
}

}  // namespace

void figure_file(const std::uint8_t* data, std::size_t size) {
  Bytes in(data, size);
  program::Figure fig;
  fig.name = "fuzz";
  fig.title = in.text(40);
  const std::size_t n_axes = in.count(3);
  for (std::size_t a = 0; a < n_axes; ++a) {
    program::Axes ax;
    ax.title = in.text(20);
    ax.xlabel = in.text(20);
    ax.ylabel = in.text(20);
    const std::uint8_t flags = in.byte();
    ax.xlog = flags & 1;
    ax.ylog = flags & 2;
    ax.equal = flags & 4;
    const std::size_t n_series = in.count(4);
    for (std::size_t s = 0; s < n_series; ++s) {
      const std::string label = in.text(20), style = in.text(8);
      const std::size_t nx = in.count(64);
      const std::size_t ny = in.byte() & 1 ? in.count(64) : nx;
      const Eigen::VectorXd x = numbers(in, nx), y = numbers(in, ny);
      try {
        ax.add(label, x, y, style);
        check(nx == ny, "Axes::add accepts only x and y of the same length");
      } catch (const ctl::DimensionError&) {
        check(nx != ny, "Axes::add rejects only x and y of different lengths");
      }
    }
    for (std::size_t k = in.count(2); k > 0; --k) ax.hlines.push_back({in.number(), in.text(10)});
    for (std::size_t k = in.count(2); k > 0; --k) ax.vlines.push_back({in.number(), in.text(10)});
    for (std::size_t k = in.count(2); k > 0; --k) ax.annotations.push_back({in.number(), in.number(), in.text(10)});
    fig.axes.push_back(ax);
  }

  const std::string text = fig.to_json();
  check(nlohmann::json::accept(text), "the figure file is JSON");
  const nlohmann::json j = nlohmann::json::parse(text);
  check(j.at("axes").size() == fig.axes.size(), "one entry per axes");
  for (std::size_t a = 0; a < fig.axes.size(); ++a) {
    const nlohmann::json& ja = j["axes"][a];
    const program::Axes& ax = fig.axes[a];
    check(ja.at("series").size() == ax.series.size(), "one entry per series");
    check(ja.at("hlines").size() == ax.hlines.size() && ja.at("vlines").size() == ax.vlines.size() &&
              ja.at("annotations").size() == ax.annotations.size(),
          "one entry per reference line and annotation");
    check(ja.at("xlog").get<bool>() == ax.xlog && ja.at("ylog").get<bool>() == ax.ylog, "the log flags");
    for (std::size_t s = 0; s < ax.series.size(); ++s) {
      check_numbers(ja["series"][s].at("x"), ax.series[s].x, "series x");
      check_numbers(ja["series"][s].at("y"), ax.series[s].y, "series y");
    }
  }
}

}  // namespace fuzz
