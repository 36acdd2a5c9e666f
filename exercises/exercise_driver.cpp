#include "exercise_driver.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <sstream>
#include <stdexcept>

namespace exercise {

namespace {

// A value as short text for a message: its JSON, cut to about 60 bytes at a character boundary
// (the input is UTF-8; a cut inside a character would make the answers' JSON unprintable).
std::string shape_of(const json& v) {
  std::string s = v.dump(-1, ' ', false, json::error_handler_t::replace);
  if (s.size() <= 60) return s;
  std::size_t n = 57;
  while (n > 0 && (static_cast<unsigned char>(s[n]) & 0xC0) == 0x80) --n;
  return s.substr(0, n) + "...";
}

const json& at(const json& data, const std::string& key) {
  if (!data.is_object() || !data.contains(key)) throw ctl::ValueError("input: missing key '" + key + "'");
  return data.at(key);
}

double as_number(const json& v, const std::string& what) {
  if (!v.is_number()) throw ctl::ValueError("input: " + what + " must be a number (got " + shape_of(v) + ")");
  const double x = v.get<double>();
  if (!std::isfinite(x)) throw ctl::ValueError("input: " + what + " must be finite");
  return x;
}

Eigen::VectorXd as_vector(const json& v, const std::string& what) {
  if (!v.is_array()) throw ctl::DimensionError("input: " + what + " must be a list of numbers (got " + shape_of(v) + ")");
  Eigen::VectorXd out(static_cast<Eigen::Index>(v.size()));
  for (std::size_t i = 0; i < v.size(); ++i) out(static_cast<Eigen::Index>(i)) = as_number(v[i], what + "[" + std::to_string(i) + "]");
  return out;
}

Eigen::MatrixXd as_matrix(const json& v, const std::string& what) {
  if (!v.is_array() || v.empty() || !v[0].is_array())
    throw ctl::DimensionError("input: " + what + " must be a list of rows (got " + shape_of(v) + ")");
  const std::size_t n = v[0].size();
  Eigen::MatrixXd M(static_cast<Eigen::Index>(v.size()), static_cast<Eigen::Index>(n));
  for (std::size_t i = 0; i < v.size(); ++i) {
    const Eigen::VectorXd r = as_vector(v[i], what + "[" + std::to_string(i) + "]");
    if (static_cast<std::size_t>(r.size()) != n) throw ctl::DimensionError("input: the rows of " + what + " differ in length");
    M.row(static_cast<Eigen::Index>(i)) = r.transpose();
  }
  return M;
}

// The exercise whose --help is being printed (help_epilogue runs from std::exit).
const Exercise* g_help = nullptr;

void help_epilogue() {
  if (!g_help) return;
  std::cout << "\nExercise options:\n"
            << "  --item K       run item K only (default: every item)\n"
            << "  --input FILE   a JSON object whose keys replace the lecture's data (schema below)\n"
            << "\nItems:\n";
  for (const Item& it : g_help->items) std::cout << "  " << it.id << "  " << it.section << "  " << it.title.en << "\n";
  std::cout << "\nOutput of --json:\n"
               "  {\"exercise\": NAME, \"program\": PROGRAM, \"items\": {\"K\": ITEM, ...}} with ITEM one of\n"
               "  {\"status\": \"answered\", \"title\": ..., <the item's answer keys>}\n"
               "  {\"status\": \"open\", \"title\": ..., \"hint\": ...}      (not written yet: ctl::NotImplemented)\n"
               "  {\"status\": \"error\", \"title\": ..., \"message\": ...}  (any other error of that item)\n"
               "\nInput (--input FILE.json; matrices are lists of rows, vectors flat lists, complex numbers\n"
               "a number or [re, im]; a key left out keeps the lecture's value):\n"
            << g_help->input_schema << "\nThe lecture's data:\n"
            << g_help->lecture_data.dump() << "\n";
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
  if (v.is_number()) return {as_number(v, what), 0.0};
  if (v.is_array() && v.size() == 2) return {as_number(v[0], what), as_number(v[1], what)};
  throw ctl::ValueError("input: " + what + " must be a number or [re, im] (got " + shape_of(v) + ")");
}
Eigen::VectorXcd complex_vector(const json& v, const std::string& what) {
  if (!v.is_array()) throw ctl::DimensionError("input: " + what + " must be a list");
  Eigen::VectorXcd out(static_cast<Eigen::Index>(v.size()));
  for (std::size_t i = 0; i < v.size(); ++i) out(static_cast<Eigen::Index>(i)) = complex_number(v[i], what + "[" + std::to_string(i) + "]");
  return out;
}
std::vector<Eigen::VectorXd> vector_list(const json& data, const std::string& key) {
  const json& v = at(data, key);
  if (!v.is_array()) throw ctl::DimensionError("input: '" + key + "' must be a list of lists");
  std::vector<Eigen::VectorXd> out;
  for (std::size_t i = 0; i < v.size(); ++i) out.push_back(as_vector(v[i], "'" + key + "'[" + std::to_string(i) + "]"));
  return out;
}

Eigen::VectorXd time_grid(double t_end, double dt) {
  if (!(dt > 0.0) || !(t_end > 0.0)) throw ctl::ValueError("input: t_end and dt must be positive");
  const double n = std::round(t_end / dt);
  if (std::abs(n * dt - t_end) > 1e-9 * t_end || n > 1e6) throw ctl::ValueError("input: t_end must be a multiple of dt (at most 1e6 steps)");
  return Eigen::VectorXd::LinSpaced(static_cast<Eigen::Index>(n) + 1, 0.0, t_end);
}

Eigen::Index grid_index(const Eigen::VectorXd& t, double s) {
  const double dt = t(1) - t(0);
  const double k = std::round((s - t(0)) / dt);
  if (k < 0 || k >= static_cast<double>(t.size()) || std::abs(t(0) + k * dt - s) > 1e-9 * std::max(1.0, std::abs(s)))
    throw ctl::ValueError("input: sample time " + ctl::format_number(s) + " is not a point of the time grid");
  return static_cast<Eigen::Index>(k);
}

json to_json(double x) {
  if (std::isnan(x)) return "nan";
  if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
  return x;
}
json to_json(const Eigen::MatrixXd& M) {
  json rows = json::array();
  for (Eigen::Index i = 0; i < M.rows(); ++i) {
    json r = json::array();
    for (Eigen::Index j = 0; j < M.cols(); ++j) r.push_back(to_json(M(i, j)));
    rows.push_back(r);
  }
  return rows;
}
json to_json(const Eigen::VectorXd& v) {
  json a = json::array();
  for (Eigen::Index i = 0; i < v.size(); ++i) a.push_back(to_json(v(i)));
  return a;
}
json to_json(std::complex<double> z) { return json::array({to_json(z.real()), to_json(z.imag())}); }
json to_json(const Eigen::VectorXcd& v) {
  json a = json::array();
  for (Eigen::Index i = 0; i < v.size(); ++i) a.push_back(to_json(v(i)));
  return a;
}
json to_json(const ctl::TransferFunction& G) { return {{"num", to_json(G.num)}, {"den", to_json(G.den)}}; }
json to_json(const ctl::StateSpace& sys) {
  return {{"A", to_json(sys.A)}, {"B", to_json(sys.B)}, {"C", to_json(sys.C)}, {"D", to_json(sys.D)}};
}
std::string tf_text(const ctl::TransferFunction& G) {
  return "(" + ctl::format_polynomial(G.num) + ")/(" + ctl::format_polynomial(G.den) + ")";
}
void check_siso(const ctl::StateSpace& s, Eigen::Index n, const std::string& what) {
  if (s.A.rows() != n || s.A.cols() != n || s.B.rows() != n || s.B.cols() != 1 || s.C.rows() != 1 || s.C.cols() != n ||
      s.D.rows() != 1 || s.D.cols() != 1)
    throw ctl::DimensionError(what + ": expected A " + std::to_string(n) + " x " + std::to_string(n) + ", B " + std::to_string(n) +
                              " x 1, C 1 x " + std::to_string(n) + ", D 1 x 1");
}

void Answers::value(const ctl::Text& label, double x, const std::string& key) {
  if (!key.empty()) out_[key] = to_json(x);
  if (report_) report_->value(label, x);
}
void Answers::string(const ctl::Text& label, const std::string& s, const std::string& key) {
  if (!key.empty()) out_[key] = s;
  if (report_) report_->string(label, s);
}
void Answers::matrix(const ctl::Text& label, const Eigen::MatrixXd& M, const std::string& key) {
  if (!key.empty()) out_[key] = to_json(M);
  if (report_) report_->matrix(label, M);
}
void Answers::vector(const ctl::Text& label, const Eigen::VectorXd& v, const std::string& key) {
  if (!key.empty()) out_[key] = to_json(v);
  if (report_) report_->vector(label, v);
}
void Answers::complex_vector(const ctl::Text& label, const Eigen::VectorXcd& v, const std::string& key) {
  if (!key.empty()) out_[key] = to_json(v);
  if (report_) report_->complex_vector(label, v);
}
void Answers::complex(const ctl::Text& label, std::complex<double> z, const std::string& key) {
  if (!key.empty()) out_[key] = to_json(z);
  if (report_) report_->string(label, ctl::format_complex(z));
}
void Answers::polynomial(const ctl::Text& label, const Eigen::VectorXd& p, const std::string& key) {
  if (!key.empty()) out_[key] = to_json(p);
  if (report_) report_->polynomial(label, p);
}
void Answers::text(const ctl::Text& paragraph) const {
  if (report_) report_->text(paragraph, true);
}
void Answers::table(const std::vector<std::string>& header, const std::vector<std::vector<std::string>>& rows) const {
  if (report_) report_->table(header, rows);
}
void Answers::conclusion(const ctl::Text& line) const {
  if (report_) report_->conclusion(line);
}
void Answers::figure(const ctl::Figure& fig) {
  if (!options_.plot) return;
  if (report_)
    report_->figure(fig);
  else
    fig.write(options_.plot_dir);  // --json: stdout carries only the JSON; rendered by ./workbench plot DIR
}

void plot(ctl::Axes& ax, const std::string& label, const Eigen::VectorXd& t, const Eigen::VectorXd& y) {
  const Eigen::Index stride = std::max<Eigen::Index>(1, (t.size() - 1) / 1000), m = (t.size() - 1) / stride + 1;
  Eigen::VectorXd ts(m), ys(m);
  for (Eigen::Index k = 0; k < m; ++k) {
    ts(k) = t(k * stride);
    ys(k) = y(k * stride);
  }
  ax.add(label, ts, ys);
}

ctl::Axes time_axes(const std::string& title, const std::string& ylabel) {
  return ctl::Axes{title, "t [s]", ylabel, false, false, false, {}, {}, {}, {}};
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
  // --item K is ours; everything else goes to ctl::parse_options (which prints the common help).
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
  const ctl::Options options = ctl::parse_options(static_cast<int>(rest.size()), rest.data(), ex.info);

  json data = ex.lecture_data;
  if (!options.input_file.empty()) {
    std::ifstream in(options.input_file);
    if (!in) usage(ex.info.name, "cannot read --input " + options.input_file);
    json given;
    try {
      in >> given;
    } catch (const std::exception& e) {
      usage(ex.info.name, "--input " + options.input_file + " is not JSON: " + e.what());
    }
    if (!given.is_object()) usage(ex.info.name, "--input " + options.input_file + " must hold one JSON object");
    for (auto it = given.begin(); it != given.end(); ++it) data[it.key()] = it.value();
  }

  json items = json::object();
  try {
    ctl::Report report(ex.info, options);
    ctl::Report* text = options.json ? nullptr : &report;
    if (text) {
      report.section("演習" + std::to_string(std::stoi(exercise_name.substr(2))) + "  (" + ex.info.name + ")", ex.info.title);
      if (!options.input_file.empty()) report.text({"data: " + options.input_file, "データ: " + options.input_file}, true);
    }
    for (const Item& it : ex.items) {
      if (!only.empty() && it.id != only) continue;
      json& item = items[it.id];
      item["title"] = it.section + " " + it.title.en;
      if (text) report.section(it.section, it.title);
      Answers out(item, text, options);
      try {
        it.run(data, out);
        item["status"] = "answered";
      } catch (const ctl::NotImplemented& e) {
        // only the status, title and hint remain (answers written before the throw are dropped)
        item = json{{"status", "open"}, {"title", item["title"]}, {"hint", e.what()}};
        if (text) report.text({std::string("open: ") + e.what(), std::string("未解答 (open): ") + e.what()}, true);
      } catch (const std::exception& e) {
        item = json{{"status", "error"}, {"title", item["title"]}, {"message", e.what()}};
        if (text) report.text({std::string("error: ") + e.what(), std::string("エラー: ") + e.what()}, true);
      }
    }
    if (options.json) {
      std::cout << json{{"exercise", exercise_name}, {"program", ex.info.name}, {"items", items}}.dump(2, ' ', false, json::error_handler_t::replace) << "\n";
      if (options.plot) std::cerr << ex.info.name << ": figure files are in " << options.plot_dir << " (render: ./workbench plot " << options.plot_dir << ")\n";
      return 0;
    }
    return report.finish();
  } catch (const std::exception& e) {
    std::cerr << ex.info.name << ": error: " << e.what() << "\n";
    return 1;
  }
}

}  // namespace

int run(int argc, char** argv, Exercise ex) {
  try {
    return run_exercise(argc, argv, std::move(ex));
  } catch (const UsageError& e) {
    std::cerr << e.what() << "\n";
    return 2;
  }
}

}  // namespace exercise
