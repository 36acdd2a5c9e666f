#include "grader_output.hpp"

#include <cmath>
#include <stdexcept>

#include "ctl/errors.hpp"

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
  // Nothing below recurses deeper than the output is nested: a limit keeps a submission's
  // output from exhausting the grader's stack (a value nested 100 000 levels deep).
  constexpr int kMaxDepth = 64;
  struct TooDeep {};
  const auto shallow = [](int depth, json::parse_event_t, json&) {
    if (depth > kMaxDepth) throw TooDeep{};
    return true;
  };
  json j;
  try {
    j = json::parse(out, shallow);
  } catch (const TooDeep&) {
    return invalid("the JSON is nested deeper than " + std::to_string(kMaxDepth) + " levels");
  } catch (const std::exception&) {
    return invalid("the answers are not one JSON object: " + clip(out, 200));
  }
  try {
    program::restore_non_finite(j);  // null + "<key>_status" back to NaN / ±Inf (json_codec.hpp)
  } catch (const ctl::Error& e) {
    return invalid(std::string("the JSON's non-finite values: ") + e.what());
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
  try {
    return program::number_from_json(j, "a number");
  } catch (const ctl::Error&) {
    return NAN;  // no comparison passes
  }
}
Eigen::VectorXd vector(const json& j, const std::string& what) { return program::vector_from_json(j, "'" + what + "'"); }
Eigen::MatrixXd matrix(const json& j, const std::string& what) { return program::matrix_from_json(j, "'" + what + "'"); }
std::complex<double> complex_number(const json& j, const std::string& what) {
  return program::complex_from_json(j, "'" + what + "'");
}
Eigen::VectorXcd complex_vector(const json& j, const std::string& what) {
  return program::complex_vector_from_json(j, "'" + what + "'");
}

}  // namespace grade
