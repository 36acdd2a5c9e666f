#include "benchmark_cases.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>

#include "test_paths.hpp"

namespace ctl_test {

namespace {

const nlohmann::json& data_file(const std::string& file) {
  static std::map<std::string, nlohmann::json> cache;
  auto it = cache.find(file);
  if (it == cache.end()) {
    std::ifstream in(source_dir() + "/tests/data/" + file);
    if (!in) throw std::runtime_error("cannot read tests/data/" + file);
    it = cache.emplace(file, nlohmann::json::parse(in)).first;
  }
  return it->second;
}

const nlohmann::json& null_json() {
  static const nlohmann::json null;
  return null;
}

}  // namespace

const nlohmann::json& benchmark_cases(const std::string& family) {
  return data_file(family + "_cases.json").at("cases");
}

const nlohmann::json& benchmark_case(const std::string& family, const std::string& name) {
  for (const auto& c : benchmark_cases(family))
    if (c.at("name") == name) return c;
  ADD_FAILURE() << "no case " << name << " in tests/data/" << family << "_cases.json";
  static const nlohmann::json empty = nlohmann::json::object();
  return empty;
}

std::vector<std::string> benchmark_case_names(const std::string& family) {
  std::vector<std::string> names;
  for (const auto& c : benchmark_cases(family)) names.push_back(c.at("name").get<std::string>());
  return names;
}

std::string gtest_case_name(const std::string& name) {
  std::string out = name;
  std::replace_if(
      out.begin(), out.end(), [](char ch) { return !std::isalnum(static_cast<unsigned char>(ch)); }, '_');
  return out;
}

namespace {

// tests/data/octave_measured.txt: "family case value" (value in the family's main measure) or
// "family case ERROR message".
const std::map<std::string, double>& octave_measured() {
  static const std::map<std::string, double> figures = [] {
    std::map<std::string, double> out;
    std::ifstream in(source_dir() + "/tests/data/octave_measured.txt");
    if (!in) throw std::runtime_error("cannot read tests/data/octave_measured.txt");
    std::string line;
    while (std::getline(in, line)) {
      std::istringstream fields(line);
      std::string family, name, value;
      if (!(fields >> family >> name >> value)) throw std::runtime_error("octave_measured.txt: bad line " + line);
      if (value != "ERROR") out[family + "/" + name] = std::stod(value);
    }
    return out;
  }();
  return figures;
}

}  // namespace

double octave_figure(const std::string& family, const std::string& name, const std::string& measure) {
  double best = -1.0;
  for (const auto& f : data_file("octave_figures.json").at("figures"))
    if (f.at("family") == family && f.at("case") == name && f.at("measure") == measure)
      best = f.at("value").get<double>();
  const bool main_measure = (family == "expm" && measure == "rel_err") ||
                            ((family == "care" || family == "dare") && measure == "fwd_rel_err");
  const auto it = octave_measured().find(family + "/" + name);
  if (main_measure && it != octave_measured().end() && (best < 0.0 || it->second < best)) best = it->second;
  return best;
}

const nlohmann::json& octave_place_gain(const std::string& name) {
  static const std::map<std::string, nlohmann::json> gains = [] {
    std::map<std::string, nlohmann::json> out;
    std::ifstream in(source_dir() + "/tests/data/octave_place_gains.txt");
    if (!in) throw std::runtime_error("cannot read tests/data/octave_place_gains.txt");
    std::string line;
    while (std::getline(in, line)) {
      std::istringstream fields(line);
      std::string case_name;
      int rows = 0, cols = 0;
      if (!(fields >> case_name >> rows >> cols)) continue;  // "name ERROR message": no gain
      nlohmann::json K = nlohmann::json::array();
      for (int i = 0; i < rows; ++i) {
        nlohmann::json row = nlohmann::json::array();
        for (int j = 0; j < cols; ++j) {
          double v = 0.0;
          if (!(fields >> v)) throw std::runtime_error("octave_place_gains.txt: short row for " + case_name);
          row.push_back(v);
        }
        K.push_back(row);
      }
      out.emplace(case_name, K);
    }
    return out;
  }();
  const auto it = gains.find(name);
  return it == gains.end() ? null_json() : it->second;
}

double peer_bar(double scipy, double octave, double fallback) {
  double best = INFINITY;
  for (double f : {scipy, octave})
    if (f >= 0.0) best = std::min(best, f);
  if (std::isinf(best)) return fallback;
  return std::max(2.0 * best, 1e-14);
}

const nlohmann::json& known_limits() { return data_file("known_limits.json").at("limits"); }

const nlohmann::json& known_limit(const std::string& family, const std::string& name) {
  for (const auto& l : known_limits())
    if (l.at("family") == family && l.at("case") == name) return l;
  return null_json();
}

}  // namespace ctl_test
