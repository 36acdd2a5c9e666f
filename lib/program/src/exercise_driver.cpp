#include "program/exercise_driver.hpp"

#include "item_crash_report.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <iterator>
#include <optional>
#include <sstream>
#include <stdexcept>

namespace exercise {

namespace {

const json& at(const json& data, const std::string& key) {
  if (!data.is_object() || !data.contains(key)) throw ctl::ValueError("input: missing key '" + key + "'");
  return data.at(key);
}

// The codec's readers with the message of an --input file ("input: 'A' must be ..."), finite values only.
template <typename Read>
auto read_input(const json& v, const std::string& what, Read read) {
  auto value = [&] {
    try {
      return read(v, what);
    } catch (const ctl::DimensionError& e) {
      throw ctl::DimensionError(std::string("input: ") + e.what());
    } catch (const ctl::ValueError& e) {
      throw ctl::ValueError(std::string("input: ") + e.what());
    }
  }();
  bool finite = true;
  if constexpr (std::is_arithmetic_v<decltype(value)>)
    finite = std::isfinite(value);
  else if constexpr (std::is_same_v<decltype(value), std::complex<double>>)
    finite = std::isfinite(value.real()) && std::isfinite(value.imag());
  else
    finite = value.allFinite();
  if (!finite) throw ctl::ValueError("input: " + what + " must be finite");
  return value;
}

double as_number(const json& v, const std::string& what) {
  if (!v.is_number()) throw ctl::ValueError("input: " + what + " must be a number (got " + program::json_excerpt(v) + ")");
  return read_input(v, what, program::number_from_json);
}
Eigen::VectorXd as_vector(const json& v, const std::string& what) { return read_input(v, what, program::vector_from_json); }
Eigen::MatrixXd as_matrix(const json& v, const std::string& what) { return read_input(v, what, program::matrix_from_json); }

// The exercise whose --help is being printed, and its data (help_epilogue runs from std::exit).
const Exercise* g_help = nullptr;
const DataDefinition* g_help_data = nullptr;

void help_epilogue() {
  if (!g_help || !g_help_data) return;
  const std::string file = "exercises/data/" + g_help->info.name.substr(0, 4) + ".json";
  std::cout << "\nExercise options:\n"
            << "  --item K       run item K only (default: every item)\n"
            << "  --input FILE   a JSON object with every key of the data (below) instead of the lecture's\n"
            << "\nItems:\n";
  for (const Item& it : g_help->items) std::cout << "  " << it.id << "  " << it.section << "  " << it.title.en << "\n";
  std::cout << "\nOutput of --json:\n"
               "  {\"exercise\": NAME, \"program\": PROGRAM, \"items\": {\"K\": ITEM, ...}} with ITEM one of\n"
               "  {\"status\": \"answered\", \"title\": ..., <the item's answer keys>}\n"
               "  {\"status\": \"open\", \"title\": ..., \"hint\": ...}      (not written yet: ctl::NotImplemented)\n"
               "  {\"status\": \"error\", \"title\": ..., \"message\": ...}  (any other error of that item)\n"
               "\nInput (--input FILE.json): one JSON object; --input must give every key below, each in\n"
               "its shape (matrices lists of rows, vectors flat lists, complex numbers a number or [re, im],\n"
               "every number finite). A key left out or not listed, a value of another shape or a number\n"
               "that is not finite is an error (exit code 2). To change some values, copy the lecture's data\n"
               "(below) into a file and edit it.\n\n"
            << g_help_data->schema() << "\nThe lecture's data (" << file << ", built into the program):\n"
            << g_help_data->lecture_data().dump() << "\n";
}

// A bad command line or --input file: run() prints the message and returns 2 (never exits, so
// that the fuzz target tests/fuzz/fuzz_exercise_input.cpp can call run() again and again).
struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};
[[noreturn]] void usage(const std::string& name, const std::string& what) {
  throw UsageError(name + ": " + what + " (see " + name + " --help)");
}

}  // namespace

Eigen::MatrixXd matrix(const json& data, const std::string& key) { return as_matrix(at(data, key), "'" + key + "'"); }
Eigen::VectorXd vector(const json& data, const std::string& key) { return as_vector(at(data, key), "'" + key + "'"); }
Eigen::MatrixXd column(const json& data, const std::string& key) {
  const json& v = at(data, key);
  if (v.is_array() && !v.empty() && v[0].is_array()) {
    Eigen::MatrixXd M = as_matrix(v, "'" + key + "'");
    if (M.cols() != 1) throw ctl::DimensionError("input: '" + key + "' must be a column");
    return M;
  }
  return as_vector(v, "'" + key + "'");
}
Eigen::MatrixXd row(const json& data, const std::string& key) {
  const json& v = at(data, key);
  if (v.is_array() && !v.empty() && v[0].is_array()) {
    Eigen::MatrixXd M = as_matrix(v, "'" + key + "'");
    if (M.rows() != 1) throw ctl::DimensionError("input: '" + key + "' must be a row");
    return M;
  }
  return as_vector(v, "'" + key + "'").transpose();
}
double number(const json& data, const std::string& key) { return as_number(at(data, key), "'" + key + "'"); }
int integer(const json& data, const std::string& key) {
  const double x = number(data, key);
  if (x != std::round(x) || std::abs(x) > 1e9) throw ctl::ValueError("input: '" + key + "' must be an integer");
  return static_cast<int>(x);
}
std::complex<double> complex_number(const json& v, const std::string& what) {
  return read_input(v, what, program::complex_from_json);
}
Eigen::VectorXcd complex_vector(const json& v, const std::string& what) {
  return read_input(v, what, program::complex_vector_from_json);
}
std::vector<Eigen::VectorXd> vector_list(const json& data, const std::string& key) {
  const json& v = at(data, key);
  if (!v.is_array()) throw ctl::DimensionError("input: '" + key + "' must be a list of lists");
  std::vector<Eigen::VectorXd> out;
  for (std::size_t i = 0; i < v.size(); ++i) out.push_back(as_vector(v[i], "'" + key + "'[" + std::to_string(i) + "]"));
  return out;
}

Eigen::Index grid_index(const Eigen::VectorXd& t, double s) {
  const double dt = t(1) - t(0);
  const double k = std::round((s - t(0)) / dt);
  if (k < 0 || k >= static_cast<double>(t.size()) || std::abs(t(0) + k * dt - s) > 1e-9 * std::max(1.0, std::abs(s)))
    throw ctl::ValueError("input: sample time " + program::format_number(s) + " is not a point of the time grid");
  return static_cast<Eigen::Index>(k);
}

std::string tf_text(const ctl::TransferFunction& G) {
  return "(" + program::format_polynomial(G.num) + ")/(" + program::format_polynomial(G.den) + ")";
}
void check_siso(const ctl::StateSpace& s, Eigen::Index n, const std::string& what) {
  if (s.A.rows() != n || s.A.cols() != n || s.B.rows() != n || s.B.cols() != 1 || s.C.rows() != 1 || s.C.cols() != n ||
      s.D.rows() != 1 || s.D.cols() != 1)
    throw ctl::DimensionError(what + ": expected A " + std::to_string(n) + " x " + std::to_string(n) + ", B " + std::to_string(n) +
                              " x 1, C 1 x " + std::to_string(n) + ", D 1 x 1");
}

namespace {

// run() without the handling of usage errors.
int run_exercise(int argc, char** argv, Exercise ex) {
  ex.info.takes_input = true;
  // exNN or exNN_solution: the same driver is linked with the skeleton and with the solution.
  std::string self = argc > 0 ? argv[0] : ex.info.name;
  if (const auto slash = self.find_last_of('/'); slash != std::string::npos) self = self.substr(slash + 1);
  if (self.rfind(ex.info.name, 0) == 0) ex.info.name = self;
  const std::string exercise_name = ex.info.name.substr(0, 4);
  // --item K is ours; everything else goes to program::parse_options (which prints the common help).
  std::vector<char*> rest{argv[0]};
  std::string only;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--item") {
      if (i + 1 >= argc) usage(ex.info.name, "option --item needs an item number");
      only = argv[++i];
      const bool known = std::any_of(ex.items.begin(), ex.items.end(), [&](const Item& it) { return it.id == only; });
      if (!known) usage(ex.info.name, "no item '" + only + "'");
    } else {
      if (a == "--help" || a == "-h") {
        g_help = &ex;
        std::atexit(help_epilogue);
      }
      rest.push_back(argv[i]);
    }
  }
  // The data's definition, needed by --help (which exits inside parse_options).
  std::optional<DataDefinition> definition;
  try {
    definition.emplace(ex.data, "exercises/data/" + exercise_name + ".json (built into " + ex.info.name + ")");
  } catch (const std::exception& e) {
    std::cerr << ex.info.name << ": error: " << e.what() << "\n";
    return 1;
  }
  g_help_data = &*definition;
  const program::Options options = program::parse_options(static_cast<int>(rest.size()), rest.data(), ex.info);

  json data = definition->lecture_data();
  if (!options.input_file.empty()) {
    const std::string what = "--input " + options.input_file;
    std::ifstream in(options.input_file, std::ios::binary);
    if (!in) usage(ex.info.name, "cannot read " + what);
    const std::string text{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
    try {
      data = definition->read_input(text);
    } catch (const ctl::Error& e) {
      usage(ex.info.name, what + ": " + e.what());
    }
  }

  try {
    program::Report report(ex.info, options);
    report.json("exercise", exercise_name);
    report.json("program", ex.info.name);
    report.json("items", json::object());
    report.section("演習" + std::to_string(std::stoi(exercise_name.substr(2))) + "  (" + ex.info.name + ")", ex.info.title);
    if (!options.input_file.empty()) report.text({"data: " + options.input_file, "データ: " + options.input_file}, true);
    run_items(ex, data, report, only.empty() ? std::vector<std::string>{} : std::vector<std::string>{only});
    return report.finish();
  } catch (const std::exception& e) {
    std::cerr << ex.info.name << ": error: " << e.what() << "\n";
    return 1;
  }
}

}  // namespace

void run_items(const Exercise& ex, const json& data, program::Report& report, const std::vector<std::string>& ids) {
  for (const Item& it : ex.items) {
    if (!ids.empty() && std::find(ids.begin(), ids.end(), it.id) == ids.end()) continue;
    const std::string at = "/items/" + it.id, title = it.section + " " + it.title.en;
    report.section(it.section, it.title);
    program::Report out = report.under(at);
    out.json("title", title);
    try {
      const ItemCrashReport crash(ex.info.name, it.id, it.section);
      it.run(data, out);
      out.json("status", "answered");
    } catch (const ctl::NotImplemented& e) {
      // only the status, title and hint remain (answers written before the throw are dropped)
      report.json(at, json{{"status", "open"}, {"title", title}, {"hint", e.what()}});
      report.text({std::string("open: ") + e.what(), std::string("未解答 (open): ") + e.what()}, true);
    } catch (const std::exception& e) {
      report.json(at, json{{"status", "error"}, {"title", title}, {"message", e.what()}});
      report.text({std::string("error: ") + e.what(), std::string("エラー: ") + e.what()}, true);
    }
  }
}

json lecture_data(const Exercise& ex) {
  return DataDefinition(ex.data, "exercises/data/" + ex.info.name.substr(0, 4) + ".json").lecture_data();
}

int run(int argc, char** argv, Exercise ex) {
  try {
    return run_exercise(argc, argv, std::move(ex));
  } catch (const UsageError& e) {
    std::cerr << e.what() << "\n";
    return 2;
  }
}

}  // namespace exercise
