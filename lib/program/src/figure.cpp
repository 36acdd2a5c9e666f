#include "program/figure.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "ctl/errors.hpp"
#include "program/json_codec.hpp"

namespace program {

using ctl::DimensionError;
using ctl::ValueError;

namespace {

std::vector<double> to_std(const Eigen::VectorXd& v) { return std::vector<double>(v.data(), v.data() + v.size()); }

nlohmann::json numbers(const std::vector<double>& v) {
  nlohmann::json a = nlohmann::json::array();
  for (double x : v) a.push_back(to_json(x));
  return a;
}

nlohmann::json lines(const std::vector<RefLine>& ls, const char* coord) {
  nlohmann::json a = nlohmann::json::array();
  for (const auto& l : ls) a.push_back({{coord, l.at}, {"label", l.label}});
  return a;
}

}  // namespace

Axes& Axes::add(std::string label, const Eigen::VectorXd& x, const Eigen::VectorXd& y, std::string style,
                std::string color) {
  if (x.size() != y.size())
    throw DimensionError("Axes::add: x and y must have the same length (got " + std::to_string(x.size()) + " and " +
                         std::to_string(y.size()) + ")");
  series.push_back({std::move(label), to_std(x), to_std(y), std::move(style), std::move(color)});
  return *this;
}

Axes& Axes::plot(std::string label, const Eigen::VectorXd& t, const Eigen::VectorXd& y, std::string style,
                 std::string color) {
  if (t.size() != y.size() || t.size() == 0) return add(std::move(label), t, y, std::move(style), std::move(color));
  const Eigen::Index stride = std::max<Eigen::Index>(1, (t.size() - 1) / 1000), m = (t.size() - 1) / stride + 1;
  Eigen::VectorXd ts(m), ys(m);
  for (Eigen::Index k = 0; k < m; ++k) {
    ts(k) = t(k * stride);
    ys(k) = y(k * stride);
  }
  return add(std::move(label), ts, ys, std::move(style), std::move(color));
}

Axes time_axes(const std::string& title, const std::string& ylabel) {
  return Axes{title, "t [s]", ylabel, false, false, false, {}, {}, {}, {}};
}

std::string Figure::to_json() const {
  nlohmann::json j{{"name", name}, {"title", title}, {"axes", nlohmann::json::array()}};
  for (const Axes& a : axes) {
    nlohmann::json ja{{"title", a.title}, {"xlabel", a.xlabel}, {"ylabel", a.ylabel}, {"xlog", a.xlog},
                      {"ylog", a.ylog},   {"equal", a.equal},   {"series", nlohmann::json::array()},
                      {"hlines", lines(a.hlines, "y")}, {"vlines", lines(a.vlines, "x")},
                      {"annotations", nlohmann::json::array()}};
    if (std::isfinite(a.ymin) && std::isfinite(a.ymax)) ja["ylim"] = {a.ymin, a.ymax};
    for (const Series& s : a.series) {
      ja["series"].push_back({{"label", s.label}, {"x", numbers(s.x)}, {"y", numbers(s.y)}, {"style", s.style}});
      if (!s.color.empty()) ja["series"].back()["color"] = s.color;
    }
    for (const Annotation& n : a.annotations) ja["annotations"].push_back({{"x", n.x}, {"y", n.y}, {"text", n.text}});
    j["axes"].push_back(ja);
  }
  if (!place.program.empty())
    j["place"] = {{"program", place.program},
                  {"section", place.section},
                  {"section_title", {{"en", place.section_title.en}, {"ja", place.section_title.ja}}},
                  {"order", place.order}};
  return j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);  // labels need not be valid UTF-8
}

void Figure::write(const std::string& dir) const {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  const std::string path = dir + "/" + name + ".json";
  std::ofstream f(path);
  if (!f)
    throw ValueError("Figure::write: dir = " + dir + " must be a folder that can be created and written (cannot write " +
                     path + (ec ? ": " + ec.message() : std::string()) + ")");
  f << to_json() << "\n";
}

Figure bode_figure(const std::string& name, const std::string& title, const std::vector<ctl::BodeData>& curves,
                   const std::vector<std::string>& labels, const ctl::Margins* margins) {
  if (curves.size() != labels.size())
    throw DimensionError("bode_figure: labels must have one entry per curve (got " + std::to_string(labels.size()) +
                         " for " + std::to_string(curves.size()) + ")");
  Figure fig{name, title, {}};
  Axes mag{"", "", "gain [dB]", true, false, false, {}, {}, {}, {}};
  Axes ph{"", "ω [rad/s]", "phase [deg]", true, false, false, {}, {}, {}, {}};
  for (std::size_t k = 0; k < curves.size(); ++k) {
    mag.add(labels[k], curves[k].w, curves[k].mag_db);
    ph.add(labels[k], curves[k].w, curves[k].phase_deg);
  }
  mag.hlines.push_back({0.0, "0 dB"});
  ph.hlines.push_back({-180.0, "-180°"});
  if (margins) {
    if (std::isfinite(margins->wcp)) {
      mag.vlines.push_back({margins->wcp, "ω_cp"});
      ph.vlines.push_back({margins->wcp, "PM = " + std::to_string(margins->pm).substr(0, 6) + "°"});
    }
    if (std::isfinite(margins->wcg)) {
      mag.vlines.push_back({margins->wcg, "GM = " + std::to_string(margins->gm_db()).substr(0, 6) + " dB"});
      ph.vlines.push_back({margins->wcg, "ω_cg"});
    }
  }
  fig.axes = {mag, ph};
  return fig;
}

Figure response_figure(const std::string& name, const std::string& title, const std::vector<ctl::Response>& runs,
                       const std::vector<std::string>& labels, const std::string& ylabel,
                       const double* steady_state) {
  if (runs.size() != labels.size())
    throw DimensionError("response_figure: labels must have one entry per response (got " +
                         std::to_string(labels.size()) + " for " + std::to_string(runs.size()) + ")");
  Axes ax{"", "t [s]", ylabel, false, false, false, {}, {}, {}, {}};
  for (std::size_t k = 0; k < runs.size(); ++k)
    for (Eigen::Index out = 0; out < runs[k].y.cols(); ++out)
      ax.add(runs[k].y.cols() == 1 ? labels[k] : labels[k] + " y" + std::to_string(out + 1), runs[k].t,
             runs[k].y.col(out));
  if (steady_state) ax.hlines.push_back({*steady_state, "steady state"});
  return Figure{name, title, {ax}};
}

Figure pole_zero_figure(const std::string& name, const std::string& title, const Eigen::VectorXcd& poles,
                        const Eigen::VectorXcd& zeros) {
  Axes ax{"", "Re", "Im", false, false, true, {}, {}, {}, {}};
  ax.add("poles", poles.real(), poles.imag(), "x");
  if (zeros.size() > 0) ax.add("zeros", zeros.real(), zeros.imag(), "markers");
  ax.hlines.push_back({0.0, ""});
  ax.vlines.push_back({0.0, ""});
  return Figure{name, title, {ax}};
}

}  // namespace program
