#pragma once
/// \file figure.hpp
/// Figures as data: C++ describes what to draw (axes with labels, units and log scales, series,
/// markers, reference lines, annotations) and writes it as a JSON figure file; scripts/plot.py
/// renders figure files to PNG with matplotlib. The programs never need Python.
///
/// File format (one JSON object): {"name", "title", "axes": [{"title", "xlabel", "ylabel",
/// "xlog", "ylog", "equal", "ylim", "series": [{"label", "x", "y", "style", "color"}],
/// "hlines": [{"y", "label"}], "vlines": [{"x", "label"}], "annotations": [{"x", "y", "text"}]}],
/// "place": {"program", "section", "section_title": {"en", "ja"}, "order"}} — axes are stacked
/// vertically and share nothing; style is "line", "dashed", "dotted" (thick), "markers", "x" or
/// "step"; color is a matplotlib colour name ("" or absent: the next colour of the cycle); ylim is
/// [low, high] or null (fitted to the data); place is absent when no Report wrote the figure;
/// numbers in the form of json_codec.hpp (a non-finite number as null: matplotlib leaves a gap).
/// Labels are plain Unicode (θ̂, θ̇ with combining marks); scripts/plot.py typesets them.
#include <Eigen/Core>
#include <limits>
#include <string>
#include <vector>

#include "ctl/frequency.hpp"
#include "ctl/response.hpp"
#include "program/text.hpp"

namespace program {

struct Series {
  std::string label;
  std::vector<double> x, y;
  std::string style = "line";
  std::string color;  ///< a matplotlib colour name ("blue"); empty: the next colour of the cycle
};

struct RefLine {
  double at;
  std::string label;
};

struct Annotation {
  double x, y;
  std::string text;
};

struct Axes {
  std::string title, xlabel, ylabel;
  bool xlog = false, ylog = false, equal = false;
  std::vector<Series> series;
  std::vector<RefLine> hlines, vlines;
  std::vector<Annotation> annotations;
  /// The y range shown when both are finite (what lies outside is clipped: say so in a label);
  /// NaN: fitted to the data.
  double ymin = std::numeric_limits<double>::quiet_NaN(), ymax = std::numeric_limits<double>::quiet_NaN();

  /// Every point (x, y) as one series. Throws DimensionError when x and y differ in length.
  Axes& add(std::string label, const Eigen::VectorXd& x, const Eigen::VectorXd& y, std::string style = "line",
            std::string color = "");
  /// A time series thinned to at most about 1000 intervals (every kept point a computed sample),
  /// so that figure files stay small.
  Axes& plot(std::string label, const Eigen::VectorXd& t, const Eigen::VectorXd& y, std::string style = "line",
             std::string color = "");
};

/// Empty axes over time: x label "t [s]".
Axes time_axes(const std::string& title, const std::string& ylabel);

/// Where a figure stands in the course, filled in by Report::figure: the tour's index page
/// (scripts/figure_index.py) puts each figure under its program and lecture section.
struct FigurePlace {
  std::string program;  ///< e.g. "ch04_time_response"; empty: not written by a Report
  std::string section;  ///< the lecture's section number of the figure, e.g. "4-1" ("" before any)
  Text section_title;   ///< that section's title in both languages
  int order = 0;        ///< 1 for the program's first figure, 2 for the next, ...
};

struct Figure {
  /// File name without extension: "fig4-1_..." for the lecture's 図 4-1, "ex4-2_..." for 演習 4-2,
  /// "sec0_..." for a figure of section 0 without a number (the index page reads the prefix).
  std::string name;
  std::string title;
  std::vector<Axes> axes;
  FigurePlace place = {};

  /// The figure as its JSON text.
  std::string to_json() const;
  /// Writes <dir>/<name>.json, creating dir. Throws ValueError (a ctl::Error) naming dir when the
  /// file cannot be written.
  void write(const std::string& dir) const;
};

/// Bode plot (6-4): magnitude [dB] and phase [deg] over log ω [rad/s]; with margins given, the
/// gain and phase crossovers and the margins are marked (6-5, 図 6-4).
Figure bode_figure(const std::string& name, const std::string& title, const std::vector<ctl::BodeData>& curves,
                   const std::vector<std::string>& labels, const ctl::Margins* margins = nullptr);

/// Time responses y(t) of several runs on one axes, with an optional steady-state line.
Figure response_figure(const std::string& name, const std::string& title, const std::vector<ctl::Response>& runs,
                       const std::vector<std::string>& labels, const std::string& ylabel = "y",
                       const double* steady_state = nullptr);

/// Pole-zero map: poles as ×, zeros as ○ in the complex plane (図 4-2).
Figure pole_zero_figure(const std::string& name, const std::string& title, const Eigen::VectorXcd& poles,
                        const Eigen::VectorXcd& zeros = {});

}  // namespace program
