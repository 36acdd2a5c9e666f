// Fuzz target: the grader reading a graded program's stdout (grading/grader_output.hpp).
// A hostile program controls every byte. Properties: reading never throws; the status is one of
// the four; an answered item is an object whose values the answer readers either read or reject
// with std::runtime_error (never another exception); what the grader writes into results.json
// from the output (the problem text, the output clipped) is valid JSON whatever the bytes.
#include <nlohmann/json.hpp>

#include "fuzz_check.hpp"
#include "grader_output.hpp"

namespace fuzz {

namespace {

// Every reader on one value: each either reads it or throws std::runtime_error.
void read_every_way(const grade::json& value) {
  auto read_or_reject = [](auto&& read) {
    try {
      read();
    } catch (const std::runtime_error&) {
    }
  };
  (void)grade::number(value);
  read_or_reject([&] { (void)grade::vector(value, "v"); });
  read_or_reject([&] { (void)grade::matrix(value, "M"); });
  read_or_reject([&] { (void)grade::complex_vector(value, "z"); });
  read_or_reject([&] { (void)grade::complex_number(value, "z"); });
}

}  // namespace

void grader_output(const std::uint8_t* data, std::size_t size) {
  Bytes in(data, size);
  const std::string item = std::to_string(1 + in.count(8));  // the item asked for: 1 .. 9
  const std::string out = in.rest();
  const grade::ItemOutput o = grade::read_item_output(out, item);
  check(o.status == "answered" || o.status == "open" || o.status == "error" || o.status == "invalid_output",
        "read_item_output status '" + o.status + "'");
  if (o.status == "answered") {
    check(o.answers.is_object(), "an answered item is an object");
    for (const auto& [key, value] : o.answers.items()) {
      read_every_way(value);
      try {
        (void)grade::get(o.answers, key);
      } catch (const std::runtime_error&) {
        check(false, "get() of a key the answers have");
      }
    }
  } else {
    check(o.answers.is_null(), "only an answered item carries answers");
  }
  // what results.json would carry: the problem and the output, clipped
  const grade::json record{{"output", o.problem + "\n" + grade::clip(out, 600)}, {"status", o.status}};
  const std::string text = grade::json_text(record, 2);
  check(grade::json::accept(text), "results.json text is JSON");
  check(grade::clip(out, 600).size() <= 600 + 40, "clip() keeps at most n bytes and a short note");
}

}  // namespace fuzz
