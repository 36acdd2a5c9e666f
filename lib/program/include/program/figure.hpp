#pragma once
/// \file figure.hpp
/// Figures as data: C++ describes what to draw (axes with labels, units and log scales, series,
/// markers, reference lines, annotations) and writes it as a JSON figure file; scripts/plot.py
/// renders figure files to PNG with matplotlib. The programs never need Python.
///
/// File format (one JSON object): {"name", "title", "axes": [{"title", "xlabel", "ylabel",
/// "xlog", "ylog", "equal", "series": [{"label", "x", "y", "style"}], "hlines": [{"y", "label"}],
/// "vlines": [{"x", "label"}], "annotations": [{"x", "y", "text"}]}]} — axes are stacked
/// vertically and share nothing; style is "line", "dashed", "markers", "x" or "step"; numbers
/// in the form of json_codec.hpp (a non-finite number as null: matplotlib leaves a gap).
#include <Eigen/Core>
#include <string>
#include <vector>

#include "ctl/frequency.hpp"
#include "ctl/response.hpp"

namespace program {

struct Series {
  std::string label;
  std::vector<double> x, y;
  std::string style = "line";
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

  /// Every point (x, y) as one series. Throws DimensionError when x and y differ in length.
  Axes& add(std::string label, const Eigen::VectorXd& x, const Eigen::VectorXd& y, std::string style = "line");
  /// A time series thinned to at most about 1000 intervals (every kept point a computed sample),
  /// so that figure files stay small.
  Axes& plot(std::string label, const Eigen::VectorXd& t, const Eigen::VectorXd& y, std::string style = "line");
};

/// Empty axes over time: x label "t [s]".
Axes time_axes(const std::string& title, const std::string& ylabel);

struct Figure {
  std::string name;   ///< file name without extension, e.g. "fig4-1_first_order_step"
  std::string title;
  std::vector<Axes> axes;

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
