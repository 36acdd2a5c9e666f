#include "ctl/report.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "ctl/errors.hpp"
#include "ctl/figure.hpp"
#include "ctl/polynomial.hpp"

namespace ctl {

// ---------------------------------------------------------------------------------------------
// Formatting
// ---------------------------------------------------------------------------------------------

std::string format_number(double x, int digits) {
  if (std::isnan(x)) return "NaN";
  if (std::isinf(x)) return x > 0 ? "Inf" : "-Inf";
  if (x == 0.0) return "0";  // also -0
  if (std::abs(x) < 1e15 && x == std::round(x)) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.0f", x);
    return buf;
  }
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*g", digits, x);
  return buf;
}

std::string format_complex(std::complex<double> z, int digits) {
  const double scale = std::max(1.0, std::abs(z));
  const double re = std::abs(z.real()) < 1e-14 * scale ? 0.0 : z.real();
  const double im = std::abs(z.imag()) < 1e-14 * scale ? 0.0 : z.imag();
  if (im == 0.0) return format_number(re, digits);
  const std::string imag = format_number(std::abs(im), digits) + "j";
  if (re == 0.0) return (im < 0 ? "-" : "") + imag;
  return format_number(re, digits) + (im < 0 ? " - " : " + ") + imag;
}

std::string format_polynomial(const Eigen::VectorXd& p_in, const std::string& var) {
  const Eigen::VectorXd p = trim_leading_zeros(p_in);
  const Eigen::Index n = p.size() - 1;
  std::string out;
  for (Eigen::Index k = 0; k <= n; ++k) {
    const double c = p(k);
    if (c == 0.0 && !(n == 0)) continue;
    const Eigen::Index power = n - k;
    const double mag = std::abs(c);
    std::string term;
    if (mag != 1.0 || power == 0) term = format_number(mag);
    if (power >= 1) term += (term.empty() ? "" : " ") + var;
    if (power >= 2) term += "^" + std::to_string(power);
    if (out.empty())
      out = (c < 0 ? "-" : "") + term;
    else
      out += (c < 0 ? " - " : " + ") + term;
  }
  return out.empty() ? "0" : out;
}

std::string format_matrix(const Eigen::MatrixXd& M, const std::string& indent) {
  std::vector<std::vector<std::string>> cells(M.rows(), std::vector<std::string>(M.cols()));
  std::vector<std::size_t> width(M.cols(), 0);
  for (Eigen::Index i = 0; i < M.rows(); ++i)
    for (Eigen::Index j = 0; j < M.cols(); ++j) {
      cells[i][j] = format_number(M(i, j));
      width[j] = std::max(width[j], cells[i][j].size());
    }
  std::string out;
  for (Eigen::Index i = 0; i < M.rows(); ++i) {
    if (i) out += "\n";
    out += indent + "[";
    for (Eigen::Index j = 0; j < M.cols(); ++j)
      out += std::string(width[j] - cells[i][j].size() + 2, ' ') + cells[i][j];
    out += " ]";
  }
  return out;
}

std::size_t display_width(const std::string& s) {
  std::size_t width = 0;
  for (std::size_t i = 0; i < s.size();) {
    const auto c = static_cast<unsigned char>(s[i]);
    const int len = c < 0x80 ? 1 : (c >> 5) == 0x6 ? 2 : (c >> 4) == 0xE ? 3 : 4;
    char32_t cp = len == 1 ? c : len == 2 ? (c & 0x1F) : len == 3 ? (c & 0x0F) : (c & 0x07);
    for (int k = 1; k < len && i + k < s.size(); ++k) cp = (cp << 6) | (static_cast<unsigned char>(s[i + k]) & 0x3F);
    i += static_cast<std::size_t>(len);
    // East Asian wide and fullwidth ranges take two terminal columns (kana, kanji, fullwidth forms).
    const bool wide = (cp >= 0x1100 && cp <= 0x115F) || (cp >= 0x2E80 && cp <= 0xA4CF) ||
                      (cp >= 0xAC00 && cp <= 0xD7A3) || (cp >= 0xF900 && cp <= 0xFAFF) ||
                      (cp >= 0xFE30 && cp <= 0xFE4F) || (cp >= 0xFF00 && cp <= 0xFF60) ||
                      (cp >= 0xFFE0 && cp <= 0xFFE6) || cp >= 0x20000;
    width += wide ? 2 : 1;
  }
  return width;
}

// ---------------------------------------------------------------------------------------------
// Command line
// ---------------------------------------------------------------------------------------------

namespace {

void print_help(const ProgramInfo& info) {
  std::cout << info.name << " — " << info.title.en << " / " << info.title.ja << "\n"
            << "Lecture: " << info.sections << "\n\n"
            << "Usage: " << info.name << " [--json] [--brief] [--plot [DIR]] [--lang en|ja]"
            << (info.takes_input ? " [--input FILE.json]" : "") << "\n\n"
            << "  --json         print the results as one JSON object (keys below) instead of text\n"
            << "  --brief        headings and key results only (the course tour)\n"
            << "  --plot [DIR]   write figure files to DIR (default out/" << info.name
            << ") and render them to PNG\n"
            << "                 when a Python with matplotlib is available\n"
            << "  --lang en|ja   language of headings and labels (default en)\n";
  if (info.takes_input) std::cout << "  --input FILE   take the problem data from FILE.json instead of the lecture\n";
  std::cout << "  --help         this text\n";
  if (!info.json_keys.empty()) {
    std::size_t w = 0;
    for (const auto& k : info.json_keys) w = std::max(w, k.key.size());
    std::cout << "\nJSON keys (non-finite numbers are written as the strings \"inf\", \"-inf\", \"nan\"):\n";
    for (const auto& k : info.json_keys)
      std::cout << "  " << k.key << std::string(w - k.key.size() + 2, ' ') << k.meaning << "\n";
  }
}

[[noreturn]] void usage_error(const ProgramInfo& info, const std::string& what) {
  std::cerr << info.name << ": " << what << " (see " << info.name << " --help)\n";
  std::exit(2);
}

nlohmann::json number_json(double x) {
  if (std::isnan(x)) return "nan";
  if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
  return x;
}

nlohmann::json matrix_json(const Eigen::MatrixXd& M) {
  nlohmann::json rows = nlohmann::json::array();
  for (Eigen::Index i = 0; i < M.rows(); ++i) {
    nlohmann::json row = nlohmann::json::array();
    for (Eigen::Index j = 0; j < M.cols(); ++j) row.push_back(number_json(M(i, j)));
    rows.push_back(row);
  }
  return rows;
}

nlohmann::json vector_json(const Eigen::VectorXd& v) {
  nlohmann::json a = nlohmann::json::array();
  for (Eigen::Index i = 0; i < v.size(); ++i) a.push_back(number_json(v(i)));
  return a;
}

}  // namespace

Options parse_options(int argc, char** argv, const ProgramInfo& info) {
  Options o;
  o.plot_dir = "out/" + info.name;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto next = [&](const char* what) -> std::string {
      if (i + 1 >= argc) usage_error(info, std::string("option ") + a + " needs " + what);
      return argv[++i];
    };
    if (a == "--help" || a == "-h") {
      print_help(info);
      std::exit(0);
    } else if (a == "--json") {
      o.json = true;
    } else if (a == "--brief") {
      o.brief = true;
    } else if (a == "--plot") {
      o.plot = true;
      if (i + 1 < argc && std::string(argv[i + 1]).rfind("--", 0) != 0) o.plot_dir = argv[++i];
    } else if (a == "--lang") {
      const std::string l = next("en or ja");
      if (l == "en")
        o.lang = Lang::En;
      else if (l == "ja")
        o.lang = Lang::Ja;
      else
        usage_error(info, "--lang must be en or ja (got '" + l + "')");
    } else if (a == "--input" && info.takes_input) {
      o.input_file = next("a file name");
    } else {
      usage_error(info, "unknown option '" + a + "'");
    }
  }
  return o;
}

// ---------------------------------------------------------------------------------------------
// Report
// ---------------------------------------------------------------------------------------------

struct Report::Impl {
  ProgramInfo info;
  Options options;
  nlohmann::json json = nlohmann::json::object();
  int figures = 0;

  bool text_mode() const { return !options.json; }
  /// A value with an empty label goes to --json only.
  bool shows(const Text& label) const { return text_mode() && !label.in(options.lang).empty(); }
  std::ostream& out() { return std::cout; }
  // A key starting with '/' is a JSON pointer: "/exp1/overshoot" fills nested objects,
  // "/pi_table/0/Kp" arrays.
  void put(const std::string& key, nlohmann::json v) {
    if (key.empty()) return;
    if (key.front() == '/')
      json[nlohmann::json::json_pointer(key)] = std::move(v);
    else
      json[key] = std::move(v);
  }
  std::string label(const Text& t) const { return t.in(options.lang); }
};

Report::Report(const ProgramInfo& info, const Options& options) : impl_(std::make_unique<Impl>()) {
  impl_->info = info;
  impl_->options = options;
}

Report::~Report() = default;

const Options& Report::options() const { return impl_->options; }
Lang Report::lang() const { return impl_->options.lang; }

void Report::chapter(const std::string& number, const Text& title) {
  if (!impl_->text_mode()) return;
  const std::string line = impl_->options.lang == Lang::Ja ? number + ". " + title.ja
                                                           : "Chapter " + number + "  " + title.en + "  (" +
                                                                 number + ". " + title.ja + ")";
  impl_->out() << line << "\n" << std::string(std::min<std::size_t>(display_width(line), 78), '=') << "\n";
}

void Report::section(const std::string& number, const Text& title) {
  if (!impl_->text_mode()) return;
  std::string line = number + "  " + title.in(impl_->options.lang);
  if (impl_->options.lang == Lang::En && title.ja != title.en) line += "  (" + title.ja + ")";
  impl_->out() << "\n" << line << "\n" << std::string(std::min<std::size_t>(display_width(line), 78), '-') << "\n";
}

void Report::text(const Text& paragraph, bool always) {
  if (!impl_->text_mode() || (impl_->options.brief && !always)) return;
  impl_->out() << paragraph.in(impl_->options.lang) << "\n";
}

void Report::conclusion(const Text& line) {
  if (!impl_->text_mode()) return;
  impl_->out() << "  → " << line.in(impl_->options.lang) << "\n";
}

void Report::value(const Text& label, double x, const std::string& unit, const std::string& key) {
  impl_->put(key, number_json(x));
  if (impl_->shows(label))
    impl_->out() << "  " << impl_->label(label) << " = " << format_number(x) << (unit.empty() ? "" : " " + unit)
                 << "\n";
}

void Report::integer(const Text& label, long long x, const std::string& key) {
  impl_->put(key, x);
  if (impl_->shows(label)) impl_->out() << "  " << impl_->label(label) << " = " << x << "\n";
}

void Report::flag(const Text& label, bool x, const Text& yes, const Text& no, const std::string& key) {
  impl_->put(key, x);
  if (impl_->shows(label)) impl_->out() << "  " << impl_->label(label) << ": " << impl_->label(x ? yes : no) << "\n";
}

void Report::string(const Text& label, const std::string& s, const std::string& key) {
  impl_->put(key, s);
  if (impl_->shows(label)) impl_->out() << "  " << impl_->label(label) << ": " << s << "\n";
}

void Report::matrix(const Text& label, const Eigen::MatrixXd& M, const std::string& key) {
  impl_->put(key, matrix_json(M));
  if (impl_->shows(label)) impl_->out() << "  " << impl_->label(label) << " =\n" << format_matrix(M, "    ") << "\n";
}

void Report::vector(const Text& label, const Eigen::VectorXd& v, const std::string& key) {
  impl_->put(key, vector_json(v));
  if (!impl_->shows(label)) return;
  std::string s;
  for (Eigen::Index i = 0; i < v.size(); ++i) s += (i ? ", " : "") + format_number(v(i));
  impl_->out() << "  " << impl_->label(label) << " = (" << s << ")\n";
}

void Report::complex_vector(const Text& label, const Eigen::VectorXcd& v, const std::string& key) {
  nlohmann::json a = nlohmann::json::array();
  for (Eigen::Index i = 0; i < v.size(); ++i) a.push_back({number_json(v(i).real()), number_json(v(i).imag())});
  impl_->put(key, a);
  if (!impl_->shows(label)) return;
  std::string s;
  for (Eigen::Index i = 0; i < v.size(); ++i) s += (i ? ",  " : "") + format_complex(v(i));
  impl_->out() << "  " << impl_->label(label) << ": " << (v.size() ? s : "(none)") << "\n";
}

void Report::polynomial(const Text& label, const Eigen::VectorXd& p, const std::string& key, const std::string& var) {
  impl_->put(key, vector_json(p));
  if (impl_->shows(label)) impl_->out() << "  " << impl_->label(label) << " = " << format_polynomial(p, var) << "\n";
}

void Report::transfer_function(const Text& label, const TransferFunction& G, const std::string& key) {
  impl_->put(key, {{"num", vector_json(G.num)}, {"den", vector_json(G.den)}});
  if (!impl_->shows(label)) return;
  const std::string var = G.Ts > 0 ? "z" : "s";
  const std::string num = format_polynomial(G.num, var), den = format_polynomial(G.den, var);
  const std::string lhs = "  " + impl_->label(label) + " = ";
  if (den == "1") {
    impl_->out() << lhs << num << "\n";
    return;
  }
  const std::size_t w = std::max(num.size(), den.size()) + 2;
  auto centred = [&](const std::string& s) { return std::string((w - s.size()) / 2, ' ') + s; };
  const std::string pad(display_width(lhs), ' ');
  impl_->out() << pad << centred(num) << "\n" << lhs << std::string(w, '-') << "\n" << pad << centred(den) << "\n";
}

void Report::state_space(const Text& label, const StateSpace& sys, const std::string& key) {
  impl_->put(key, {{"A", matrix_json(sys.A)}, {"B", matrix_json(sys.B)}, {"C", matrix_json(sys.C)},
                   {"D", matrix_json(sys.D)}});
  if (!impl_->shows(label)) return;
  impl_->out() << "  " << impl_->label(label) << ":\n";
  const char* names[] = {"A", "B", "C", "D"};
  const Eigen::MatrixXd* ms[] = {&sys.A, &sys.B, &sys.C, &sys.D};
  for (int k = 0; k < 4; ++k) impl_->out() << "    " << names[k] << " =\n" << format_matrix(*ms[k], "      ") << "\n";
}

void Report::table(const std::vector<std::string>& header, const std::vector<std::vector<std::string>>& rows) {
  if (!impl_->text_mode()) return;
  const auto width = display_width;
  std::vector<std::size_t> w(header.size(), 0);
  for (std::size_t j = 0; j < header.size(); ++j) w[j] = width(header[j]);
  for (const auto& r : rows)
    for (std::size_t j = 0; j < r.size() && j < w.size(); ++j) w[j] = std::max(w[j], width(r[j]));
  auto line = [&](const std::vector<std::string>& r) {
    std::string s = "  ";
    for (std::size_t j = 0; j < w.size(); ++j) {
      const std::string cell = j < r.size() ? r[j] : "";
      s += cell + std::string(w[j] - width(cell) + 2, ' ');
    }
    while (!s.empty() && s.back() == ' ') s.pop_back();
    return s + "\n";
  };
  impl_->out() << line(header);
  std::string rule = "  ";
  for (std::size_t j = 0; j < w.size(); ++j) rule += std::string(w[j], '-') + "  ";
  impl_->out() << rule.substr(0, rule.size() - 2) << "\n";
  for (const auto& r : rows) impl_->out() << line(r);
}

void Report::figure(const Figure& fig) {
  if (!impl_->options.plot) return;
  fig.write(impl_->options.plot_dir);
  ++impl_->figures;
}

int Report::finish() {
  if (impl_->options.json) std::cout << impl_->json.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) << "\n";
  if (impl_->options.plot && impl_->figures > 0) {
    std::cout.flush();
    const char* env = std::getenv("CTL_PLOT_SCRIPT");
    const std::string script = env ? env : CTL_PLOT_SCRIPT;
    // The renderer prints one line (or says why it cannot); its failure never fails the program.
    const std::string cmd = "\"" + script + "\" \"" + impl_->options.plot_dir + "\"" +
                            (impl_->options.json ? " 1>&2" : "");
    if (std::system(cmd.c_str()) != 0)
      std::cerr << impl_->info.name << ": figure files are in " << impl_->options.plot_dir
                << " (not rendered; see the message above)\n";
  }
  return 0;
}

int run_program(int argc, char** argv, const ProgramInfo& info, const std::function<void(Report&)>& body) {
  const Options options = parse_options(argc, argv, info);
  try {
    Report report(info, options);
    body(report);
    return report.finish();
  } catch (const Error& e) {
    std::cerr << info.name << ": error: " << e.what() << "\n";
  } catch (const std::exception& e) {
    std::cerr << info.name << ": internal error: " << e.what() << "\n";
  }
  return 1;
}

}  // namespace ctl
