#include "program/exercise_data.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "ctl/errors.hpp"

namespace exercise {

enum class ShapeKind { number, integer, complex, string, vector, complex_vector, matrix, column, row, transfer_function, object, list };

struct Field {
  std::string name, meaning;
  std::shared_ptr<const Shape> shape;
  bool optional = false;
};

struct Shape {
  ShapeKind kind = ShapeKind::number;
  std::string name;                      // as the data file writes it: "matrix", "list of vectors"
  std::vector<std::string> one_of;       // string: the values it may take (any when empty)
  std::vector<Field> fields;             // object, transfer function
  std::shared_ptr<const Shape> element;  // list
};

namespace {

using ordered = nlohmann::ordered_json;
using Kind = ShapeKind;

// The shapes a data file may name: singular, plural (after "list of "), and what a value of it is.
struct KindName {
  Kind kind;
  const char* one;
  const char* many;
  const char* form;
};
const KindName kKinds[] = {
    {Kind::number, "number", "numbers", "a number"},
    {Kind::integer, "integer", "integers", "an integer (a whole number)"},
    {Kind::complex, "complex", "complex numbers", "a complex number (a number or [re, im])"},
    {Kind::string, "string", "strings", "a string"},
    {Kind::vector, "vector", "vectors", "a vector (a flat list of numbers)"},
    {Kind::complex_vector, "complex vector", "complex vectors", "a complex vector (a list of numbers or [re, im])"},
    {Kind::matrix, "matrix", "matrices", "a matrix (a list of rows of equal length)"},
    {Kind::column, "column", "columns", "a column ([0, 0, 1] or [[0], [0], [1]])"},
    {Kind::row, "row", "rows", "a row ([9, 0, 1] or [[9, 0, 1]])"},
    {Kind::transfer_function, "transfer function", "transfer functions",
     "a transfer function ({\"num\": [...], \"den\": [...]}, coefficients in descending powers)"},
    {Kind::object, "object", "objects", "an object"},
};

const KindName& kind_name(Kind k) {
  for (const KindName& n : kKinds)
    if (n.kind == k) return n;
  return kKinds[0];
}

std::shared_ptr<const Shape> builtin(Kind k) {
  auto s = std::make_shared<Shape>();
  s->kind = k;
  s->name = kind_name(k).one;
  if (k == Kind::transfer_function) {
    const auto coefficients = builtin(Kind::vector);
    s->fields = {{"num", "the numerator's coefficients (descending powers)", coefficients},
                 {"den", "the denominator's coefficients (descending powers)", coefficients}};
  }
  return s;
}

std::string names_of(const std::vector<Field>& fields) {
  std::string s;
  for (const Field& f : fields) s += (s.empty() ? "" : ", ") + f.name;
  return s;
}

// What a value of shape s is, for a message: "a matrix (a list of rows of equal length)".
std::string expected(const Shape& s) {
  if (s.kind == Kind::list) return "a " + s.name;
  if (s.kind == Kind::object) return "an object with the keys " + names_of(s.fields);
  if (s.kind == Kind::string && !s.one_of.empty()) {
    std::string values;
    for (const std::string& v : s.one_of) values += (values.empty() ? "\"" : ", \"") + v + "\"";
    return "one of " + values;
  }
  return kind_name(s.kind).form;
}

// ---- checking a value ------------------------------------------------------------------------

[[noreturn]] void fail(const std::string& path, const std::string& what) { throw ctl::ValueError("'" + path + "' " + what); }

void expect(bool ok, const Shape& s, const json& v, const std::string& path) {
  if (!ok) fail(path, "must be " + expected(s) + ", got " + program::json_excerpt(v));
}

std::string at_index(const std::string& path, std::size_t i) { return path + "[" + std::to_string(i) + "]"; }
std::string at_key(const std::string& path, const std::string& key) { return path.empty() ? key : path + "." + key; }

// A non-finite number as a user may write it: an error that says so (JSON has no such numbers).
bool nonfinite_text(const json& v) { return v.is_string() && (v == "nan" || v == "inf" || v == "-inf"); }

void check_number(const json& v, const std::string& path) {
  if (nonfinite_text(v)) fail(path, "must be finite, got " + program::json_excerpt(v));
  if (v.is_number() && !std::isfinite(v.get<double>())) fail(path, "must be finite, got a number beyond the range of a double");
  if (!v.is_number()) fail(path, "must be a number, got " + program::json_excerpt(v));
}

void check_complex(const json& v, const std::string& path) {
  if (v.is_array() && v.size() == 2) {
    check_number(v[0], at_index(path, 0));
    check_number(v[1], at_index(path, 1));
    return;
  }
  if (!v.is_number() && !nonfinite_text(v))
    fail(path, "must be " + std::string(kind_name(Kind::complex).form) + ", got " + program::json_excerpt(v));
  check_number(v, path);
}

void check_numbers(const Shape& s, const json& v, const std::string& path) {
  expect(v.is_array(), s, v, path);
  for (std::size_t i = 0; i < v.size(); ++i) check_number(v[i], at_index(path, i));
}

// Levenshtein distance (for "did you mean").
std::size_t distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> d(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) d[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = d[0];
    d[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = d[j];
      d[j] = std::min({d[j] + 1, d[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = up;
    }
  }
  return d[b.size()];
}

[[noreturn]] void unknown_key(const Shape& s, const std::string& key, const std::string& path) {
  const Field* closest = nullptr;
  for (const Field& f : s.fields)
    if (!closest || distance(key, f.name) < distance(key, closest->name)) closest = &f;
  const std::string in = path.empty() ? "" : " in '" + path + "'";
  if (closest && distance(key, closest->name) <= std::max<std::size_t>(1, std::min(key.size(), closest->name.size()) / 3))
    throw ctl::ValueError("unknown key '" + key + "'" + in + " (did you mean '" + closest->name + "'?)");
  throw ctl::ValueError("unknown key '" + key + "'" + in + " (the keys are " + names_of(s.fields) + ")");
}

void check_value(const Shape& s, const json& v, const std::string& path);

void check_object(const Shape& s, const json& v, const std::string& path) {
  expect(v.is_object(), s, v, path);
  for (auto it = v.begin(); it != v.end(); ++it)
    if (std::none_of(s.fields.begin(), s.fields.end(), [&](const Field& f) { return f.name == it.key(); }))
      unknown_key(s, it.key(), path);
  for (const Field& f : s.fields) {
    if (v.contains(f.name)) {
      check_value(*f.shape, v[f.name], at_key(path, f.name));
    } else if (!f.optional) {
      throw ctl::ValueError("missing key '" + f.name + "'" + (path.empty() ? "" : " in '" + path + "'") + " (" + f.shape->name +
                            ": " + f.meaning + ")");
    }
  }
}

void check_value(const Shape& s, const json& v, const std::string& path) {
  switch (s.kind) {
    case Kind::number:
      return check_number(v, path);
    case Kind::integer:
      check_number(v, path);
      expect(v.get<double>() == std::round(v.get<double>()) && std::abs(v.get<double>()) <= 1e9, s, v, path);
      return;
    case Kind::complex:
      return check_complex(v, path);
    case Kind::string:
      expect(v.is_string() && (s.one_of.empty() || std::count(s.one_of.begin(), s.one_of.end(), v.get<std::string>())), s, v, path);
      return;
    case Kind::vector:
      return check_numbers(s, v, path);
    case Kind::complex_vector:
      expect(v.is_array(), s, v, path);
      for (std::size_t i = 0; i < v.size(); ++i) check_complex(v[i], at_index(path, i));
      return;
    case Kind::matrix:
      expect(v.is_array() && !v.empty() && std::all_of(v.begin(), v.end(), [](const json& r) { return r.is_array() && !r.empty(); }),
             s, v, path);
      for (std::size_t i = 0; i < v.size(); ++i) {
        if (v[i].size() != v[0].size())
          fail(path, "must be " + expected(s) + ": row " + std::to_string(i) + " has " + std::to_string(v[i].size()) +
                         " entries, row 0 has " + std::to_string(v[0].size()));
        check_numbers(s, v[i], at_index(path, i));
      }
      return;
    case Kind::column:
      if (v.is_array() && !v.empty() && v[0].is_array()) {
        for (std::size_t i = 0; i < v.size(); ++i) {
          expect(v[i].is_array() && v[i].size() == 1, s, v, path);
          check_number(v[i][0], at_index(at_index(path, i), 0));
        }
        return;
      }
      return check_numbers(s, v, path);
    case Kind::row:
      if (v.is_array() && !v.empty() && v[0].is_array()) {
        expect(v.size() == 1, s, v, path);
        return check_numbers(s, v[0], at_index(path, 0));
      }
      return check_numbers(s, v, path);
    case Kind::transfer_function:
    case Kind::object:
      return check_object(s, v, path);
    case Kind::list:
      expect(v.is_array(), s, v, path);
      for (std::size_t i = 0; i < v.size(); ++i) check_value(*s.element, v[i], at_index(path, i));
      return;
  }
}

// ---- reading the definition ------------------------------------------------------------------

[[noreturn]] void bad_definition(const std::string& where, const std::string& what) { throw ctl::ValueError(where + ": " + what); }

void only_members(const ordered& def, const std::vector<std::string>& allowed, const std::string& where) {
  if (!def.is_object()) bad_definition(where, "must be an object");
  for (auto it = def.begin(); it != def.end(); ++it)
    if (std::find(allowed.begin(), allowed.end(), it.key()) == allowed.end()) bad_definition(where, "unknown member '" + it.key() + "'");
}

std::string text_member(const ordered& def, const char* member, const std::string& where) {
  if (!def.contains(member) || !def[member].is_string()) bad_definition(where, std::string("needs \"") + member + "\": a string");
  return def[member].get<std::string>();
}

std::vector<Field> parse_fields(const ordered& fields, const std::string& where, bool top);

// The shape of a key or field definition {"shape": ..., "fields": ..., "one of": ...}.
std::shared_ptr<const Shape> parse_shape(const ordered& def, const std::string& where) {
  const std::string name = text_member(def, "shape", where);
  const bool list = name.rfind("list of ", 0) == 0;
  const std::string base = list ? name.substr(8) : name;
  const KindName* kind = nullptr;
  for (const KindName& k : kKinds)
    if (base == (list ? k.many : k.one)) kind = &k;
  if (!kind) bad_definition(where, "unknown shape '" + name + "'");

  auto s = std::make_shared<Shape>(*builtin(kind->kind));
  if (kind->kind == Kind::object) {
    if (!def.contains("fields")) bad_definition(where, "an object needs \"fields\"");
    s->fields = parse_fields(def["fields"], where + " fields", false);
  } else if (def.contains("fields")) {
    bad_definition(where, "\"fields\" belong to an object");
  }
  if (def.contains("one of")) {
    if (kind->kind != Kind::string || !def["one of"].is_array() || def["one of"].empty())
      bad_definition(where, "\"one of\" is a list of the values of a string");
    for (const ordered& v : def["one of"]) {
      if (!v.is_string()) bad_definition(where, "\"one of\" is a list of strings");
      s->one_of.push_back(v.get<std::string>());
    }
  }
  if (!list) return s;
  auto l = std::make_shared<Shape>();
  l->kind = Kind::list;
  l->name = name;
  l->element = s;
  return l;
}

Field parse_field(const std::string& name, const ordered& def, const std::string& where, bool top) {
  only_members(def, top ? std::vector<std::string>{"shape", "meaning", "fields", "one of", "value"}
                        : std::vector<std::string>{"shape", "meaning", "fields", "one of", "optional"},
               where);
  Field f{name, text_member(def, "meaning", where), parse_shape(def, where)};
  if (def.contains("optional")) {
    if (!def["optional"].is_boolean()) bad_definition(where, "\"optional\" is true or false");
    f.optional = def["optional"].get<bool>();
  }
  if (top && !def.contains("value")) bad_definition(where, "needs \"value\": the lecture's value");
  return f;
}

std::vector<Field> parse_fields(const ordered& fields, const std::string& where, bool top) {
  if (!fields.is_object() || fields.empty()) bad_definition(where, "must be an object of one or more definitions");
  std::vector<Field> out;
  for (auto it = fields.begin(); it != fields.end(); ++it) out.push_back(parse_field(it.key(), it.value(), where + " '" + it.key() + "'", top));
  return out;
}

// ---- the --help text -------------------------------------------------------------------------

struct SchemaRow {
  std::string key, shape, meaning;
};

void schema_rows(const std::vector<Field>& fields, const std::string& indent, std::vector<SchemaRow>& rows) {
  for (const Field& f : fields) {
    std::string meaning = (f.optional ? "(optional) " : "") + f.meaning;
    const Shape& inner = f.shape->kind == Kind::list ? *f.shape->element : *f.shape;
    if (!inner.one_of.empty()) meaning += " (" + expected(inner) + ")";
    rows.push_back({indent + f.name, f.shape->name, meaning});
    if (inner.kind == Kind::object) schema_rows(inner.fields, indent + "  ", rows);
  }
}

// ---- reading an --input text ----------------------------------------------------------------

// Reads a JSON text only to say where it stops being JSON: the path of the value being read.
class ErrorPlace : public nlohmann::json_sax<json> {
 public:
  std::string message;

  bool null() override { return value(); }
  bool boolean(bool) override { return value(); }
  bool number_integer(number_integer_t) override { return value(); }
  bool number_unsigned(number_unsigned_t) override { return value(); }
  bool number_float(number_float_t, const string_t&) override { return value(); }
  bool string(string_t&) override { return value(); }
  bool binary(binary_t&) override { return value(); }
  bool start_object(std::size_t) override { return open(false); }
  bool start_array(std::size_t) override { return open(true); }
  bool end_object() override { return close(); }
  bool end_array() override { return close(); }
  bool key(string_t& k) override {
    frames_.back().key = k;
    return true;
  }
  bool parse_error(std::size_t, const std::string& token, const nlohmann::detail::exception& e) override {
    if (e.id == 406 && !frames_.empty())  // out_of_range.406: a number beyond the range of a double
      message = "'" + path() + "' must be finite, got " + token + " (beyond the range of a double)";
    else
      message = std::string("not JSON: ") + e.what();
    return false;
  }

 private:
  struct Frame {
    bool array;
    std::size_t index;
    std::string key;
  };
  std::vector<Frame> frames_;

  std::string path() const {
    std::string p;
    for (const Frame& f : frames_) p = f.array ? at_index(p, f.index) : at_key(p, f.key);
    return p;
  }
  bool value() {
    if (!frames_.empty() && frames_.back().array) ++frames_.back().index;
    return true;
  }
  bool open(bool array) {
    frames_.push_back({array, 0, ""});
    return true;
  }
  bool close() {
    frames_.pop_back();
    return value();
  }
};

}  // namespace

DataDefinition::DataDefinition(std::string_view text, const std::string& source) {
  ordered file;
  try {
    file = ordered::parse(text.begin(), text.end());
  } catch (const std::exception& e) {
    bad_definition(source, std::string("not JSON: ") + e.what());
  }
  only_members(file, {"exercise", "note", "keys"}, source);
  if (!file.contains("keys")) bad_definition(source, "needs \"keys\": the definition of every key");
  auto keys = std::make_shared<Shape>(*builtin(Kind::object));
  keys->fields = parse_fields(file["keys"], source + " key", true);
  keys_ = keys;
  lecture_ = json::object();
  for (auto it = file["keys"].begin(); it != file["keys"].end(); ++it) lecture_[it.key()] = json::parse(it.value()["value"].dump());
  try {
    check(lecture_);
  } catch (const ctl::ValueError& e) {
    bad_definition(source, std::string("the lecture's value: ") + e.what());
  }
}

std::string DataDefinition::schema() const {
  std::vector<SchemaRow> rows;
  schema_rows(keys_->fields, "", rows);
  std::size_t key_width = 0, shape_width = 0;
  for (const SchemaRow& r : rows) key_width = std::max(key_width, r.key.size()), shape_width = std::max(shape_width, r.shape.size());
  std::string out;
  for (const SchemaRow& r : rows)
    out += "  " + r.key + std::string(key_width + 2 - r.key.size(), ' ') + r.shape + std::string(shape_width + 2 - r.shape.size(), ' ') +
           r.meaning + "\n";
  return out;
}

void DataDefinition::check(const json& input) const {
  if (!input.is_object())
    throw ctl::ValueError("the data must be one JSON object {\"key\": value, ...} with every key, got " + program::json_excerpt(input));
  check_object(*keys_, input, "");
}

json DataDefinition::read_input(std::string_view text) const {
  json input = json::parse(text.begin(), text.end(), nullptr, false);
  if (input.is_discarded()) {
    ErrorPlace place;
    json::sax_parse(text.begin(), text.end(), &place);
    throw ctl::ValueError(place.message.empty() ? "not JSON" : place.message);
  }
  check(input);
  return input;
}

}  // namespace exercise
