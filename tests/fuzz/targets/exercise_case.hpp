#pragma once
// An input of the fuzz target fuzz_exercise_input: the first byte chooses the exercise (its value
// modulo 10: 0 → ex01, ..., 9 → ex10), the rest is the text of the --input file. Shared by the
// target and the replay test, which runs the same case through the real program exNN_solution.
#include <cstddef>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>

#include "fuzz_check.hpp"

namespace fuzz {

struct ExerciseCase {
  int exercise;       // 1 .. 10
  std::string input;  // the --input file's bytes
};

inline ExerciseCase exercise_case(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return {1, ""};
  return {1 + data[0] % 10, std::string(reinterpret_cast<const char*>(data + 1), size - 1)};
}

inline std::string exercise_name(int exercise) { return (exercise < 10 ? "ex0" : "ex") + std::to_string(exercise); }

// The properties of one run `exNN_solution --json --input FILE` that returned rc with stdout out:
// rc 0 (it ran: every item answered or reported its error) or 2 (the file is not the data of
// exercises/data/exNN.json: not a JSON object, a key unknown or missing, a value of another shape);
// with 0, stdout is one JSON object with an answered-or-error status for every item.
inline void check_exercise_run(const std::string& program, int rc, const std::string& out, const std::string& err) {
  check(rc == 0 || rc == 2, program + " returned " + std::to_string(rc) + ": " + err);
  if (rc == 2) return;
  const nlohmann::json j = nlohmann::json::parse(out, nullptr, false);
  check(j.is_object() && j.contains("items") && j["items"].is_object() && !j["items"].empty(),
        program + ": stdout is one JSON object with items");
  for (const auto& [id, item] : j["items"].items()) {
    check(item.is_object(), program + " item " + id + " is an object");
    const std::string status = item.value("status", "");
    check(status == "answered" || status == "error", program + " item " + id + ": status '" + status + "'");
  }
}

}  // namespace fuzz
