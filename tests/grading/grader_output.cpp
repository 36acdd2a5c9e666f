#include "grader_output.hpp"

#include <cmath>
#include <stdexcept>

namespace grade {

std::string clip(const std::string& s, std::size_t n) {
  if (s.size() <= n) return s;
  std::size_t cut = n;
  while (cut > 0 && (static_cast<unsigned char>(s[cut]) & 0xC0) == 0x80) --cut;  // not inside a character
  return s.substr(0, cut) + "... (" + std::to_string(s.size() - cut) + " more bytes)";
}

std::string json_text(const json& j, int indent) { return j.dump(indent, ' ', false, json::error_handler_t::replace); }

ItemOutput read_item_output(const std::string& out, const std::string& item) {
  auto invalid = [](const std::string& what) { return ItemOutput{"invalid_output", what, json()}; };
  json j;
  try {
    j = json::parse(out);
  } catch (const std::exception&) {
    return invalid("stdout is not one JSON object (print debugging output to std::cerr): " + clip(out, 200));
  }
  if (!j.is_object() || !j.contains("items") || !j["items"].is_object() || !j["items"].contains(item) ||
      !j["items"][item].is_object())
    return invalid("the JSON has no object items." + item + ": " + clip(out, 200));
  json& it = j["items"][item];
  auto text = [&it](const char* key) {
    return it.contains(key) && it[key].is_string() ? it[key].get<std::string>() : std::string();
  };
  const std::string status = text("status");
  if (status == "open") return {"open", clip(text("hint"), 300), json()};
  if (status == "error") return {"error", clip(text("message"), 600), json()};
  if (status != "answered") return invalid("items." + item + ".status is '" + clip(status, 40) + "', not answered");
  return {"answered", "", std::move(it)};
}

const json& get(const json& j, const std::string& key) {
  if (!j.is_object() || !j.contains(key)) throw std::runtime_error("the answer has no '" + key + "'");
  return j.at(key);
}
double number(const json& j) {
  if (j.is_number()) return j.get<double>();
  if (j.is_string()) {
    const std::string s = j.get<std::string>();
    if (s == "inf") return INFINITY;
    if (s == "-inf") return -INFINITY;
  }
  return NAN;
}
Eigen::VectorXd vector(const json& j, const std::string& what) {
  if (!j.is_array()) throw std::runtime_error("'" + what + "' is not a list of numbers: " + clip(json_text(j), 100));
  Eigen::VectorXd v(static_cast<Eigen::Index>(j.size()));
  for (std::size_t i = 0; i < j.size(); ++i) v(static_cast<Eigen::Index>(i)) = number(j[i]);
  return v;
}
Eigen::MatrixXd matrix(const json& j, const std::string& what) {
  if (!j.is_array() || j.empty() || !j[0].is_array()) throw std::runtime_error("'" + what + "' is not a list of rows: " + clip(json_text(j), 100));
  Eigen::MatrixXd M(static_cast<Eigen::Index>(j.size()), static_cast<Eigen::Index>(j[0].size()));
  for (std::size_t i = 0; i < j.size(); ++i) {
    if (!j[i].is_array() || j[i].size() != j[0].size()) throw std::runtime_error("the rows of '" + what + "' differ in length");
    for (std::size_t k = 0; k < j[i].size(); ++k) M(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(k)) = number(j[i][k]);
  }
  return M;
}
std::complex<double> complex_number(const json& j, const std::string& what) {
  if (j.is_number()) return {j.get<double>(), 0.0};
  if (j.is_array() && j.size() == 2) return {number(j[0]), number(j[1])};
  throw std::runtime_error("'" + what + "' is not a complex number [re, im]: " + clip(json_text(j), 100));
}
Eigen::VectorXcd complex_vector(const json& j, const std::string& what) {
  if (!j.is_array()) throw std::runtime_error("'" + what + "' is not a list of [re, im]");
  Eigen::VectorXcd v(static_cast<Eigen::Index>(j.size()));
  for (std::size_t i = 0; i < j.size(); ++i) v(static_cast<Eigen::Index>(i)) = complex_number(j[i], what);
  return v;
}
json to_json(const Eigen::MatrixXd& M) {
  json rows = json::array();
  for (Eigen::Index i = 0; i < M.rows(); ++i) {
    json r = json::array();
    for (Eigen::Index k = 0; k < M.cols(); ++k) r.push_back(M(i, k));
    rows.push_back(r);
  }
  return rows;
}
json to_json(const Eigen::VectorXd& v) {
  json a = json::array();
  for (Eigen::Index i = 0; i < v.size(); ++i) a.push_back(v(i));
  return a;
}
json to_json(const Eigen::VectorXcd& v) {
  json a = json::array();
  for (Eigen::Index i = 0; i < v.size(); ++i) a.push_back(json::array({v(i).real(), v(i).imag()}));
  return a;
}

}  // namespace grade
