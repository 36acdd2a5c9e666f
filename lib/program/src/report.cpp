#include "program/report.hpp"

#include <algorithm>
#include <fstream>
#include <iostream>

#include "ctl/errors.hpp"
#include "plot_launcher.hpp"
#include "program/figure.hpp"

namespace program {

struct Report::Impl {
  ProgramInfo info;
  Options options;
  program::json json = program::json::object();
  int figures = 0;
  // The section being reported, for the place of the figures (FigurePlace).
  std::string section;
  Text section_title;

  bool text_mode() const { return !options.json; }
  /// A value with an empty label goes to --json only.
  bool shows(const Text& label) const { return text_mode() && !label.in(options.lang).empty(); }
  std::ostream& out() { return std::cout; }
  // A key starting with '/' is a JSON pointer: "/exp1/overshoot" fills nested objects,
  // "/pi_table/0/Kp" arrays.
  std::string label(const Text& t) const { return t.in(options.lang); }
};

Report::Report(const ProgramInfo& info, const Options& options) : impl_(std::make_shared<Impl>()) {
  impl_->info = info;
  impl_->options = options;
}

Report Report::under(const std::string& prefix) const {
  Report r = *this;
  r.prefix_ = prefix_ + prefix;
  return r;
}

const Options& Report::options() const { return impl_->options; }
Lang Report::lang() const { return impl_->options.lang; }
bool Report::text_mode() const { return impl_->text_mode(); }

// A key starting with '/' is a JSON pointer: "/exp1/overshoot" fills nested objects,
// "/pi_table/0/Kp" arrays. Under a prefix every key is below it.
void Report::put(const std::string& key, program::json v) {
  if (key.empty()) return;
  std::string pointer = prefix_ + (key.front() == '/' ? key : "/" + json_pointer_token(key));
  // The status of the non-finite numbers goes beside the nearest object key: "/gm" has
  // "/gm_status", the array element "/runs/0" has "/runs_status" with pointers "/0/...".
  const program::json status = non_finite_status(v);
  try {
    program::json& doc = impl_->json;
    program::json::json_pointer holder(pointer);
    doc[holder] = std::move(v);
    std::string inside;
    while (!holder.empty() && doc[holder.parent_pointer()].is_array()) {
      inside = "/" + holder.back() + inside;
      holder = holder.parent_pointer();
    }
    if (holder.empty()) return;  // the whole document is never an array
    const program::json::json_pointer at = holder.parent_pointer() / (holder.back() + "_status");
    program::json kept = inside.empty() || !doc.contains(at) ? program::json::object() : doc[at];
    for (auto it = kept.begin(); it != kept.end();) {  // what was under this pointer before is replaced
      const bool within = it.key() == inside || it.key().rfind(inside + "/", 0) == 0;
      it = within ? kept.erase(it) : std::next(it);
    }
    for (auto it = status.begin(); it != status.end(); ++it) kept[inside + it.key()] = it.value();
    if (!kept.empty()) {
      doc[at] = std::move(kept);
    } else if (doc.contains(at)) {
      doc[at.parent_pointer()].erase(at.back());
    }
  } catch (const program::json::exception& e) {
    throw ctl::ValueError("Report: key '" + pointer + "' is not a JSON pointer the report can fill (" + e.what() + ")");
  }
}

void Report::chapter(const std::string& number, const Text& title) {
  if (!impl_->text_mode()) return;
  const std::string line = impl_->options.lang == Lang::Ja ? number + ". " + title.ja
                                                           : "Chapter " + number + "  " + title.en + "  (" +
                                                                 number + ". " + title.ja + ")";
  impl_->out() << line << "\n" << std::string(std::min<std::size_t>(display_width(line), 78), '=') << "\n";
}

void Report::section(const std::string& number, const Text& title) {
  impl_->section = number;
  impl_->section_title = title;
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

void Report::value(const std::string& key, const Text& label, double x, const std::string& unit) {
  put(key, to_json(x));
  if (impl_->shows(label))
    impl_->out() << "  " << impl_->label(label) << " = " << format_number(x) << (unit.empty() ? "" : " " + unit)
                 << "\n";
}

void Report::integer(const std::string& key, const Text& label, long long x) {
  put(key, x);
  if (impl_->shows(label)) impl_->out() << "  " << impl_->label(label) << " = " << x << "\n";
}

void Report::flag(const std::string& key, const Text& label, bool x, const Text& yes, const Text& no) {
  put(key, x);
  if (impl_->shows(label)) impl_->out() << "  " << impl_->label(label) << ": " << impl_->label(x ? yes : no) << "\n";
}

void Report::string(const std::string& key, const Text& label, const std::string& s) {
  put(key, s);
  if (impl_->shows(label)) impl_->out() << "  " << impl_->label(label) << ": " << s << "\n";
}

void Report::matrix(const std::string& key, const Text& label, const Eigen::MatrixXd& M) {
  put(key, to_json(M));
  if (impl_->shows(label)) impl_->out() << "  " << impl_->label(label) << " =\n" << format_matrix(M, "    ") << "\n";
}

void Report::vector(const std::string& key, const Text& label, const Eigen::VectorXd& v) {
  put(key, to_json(v));
  if (!impl_->shows(label)) return;
  std::string s;
  for (Eigen::Index i = 0; i < v.size(); ++i) s += (i ? ", " : "") + format_number(v(i));
  impl_->out() << "  " << impl_->label(label) << " = (" << s << ")\n";
}

void Report::complex(const std::string& key, const Text& label, std::complex<double> z) {
  put(key, to_json(z));
  if (impl_->shows(label)) impl_->out() << "  " << impl_->label(label) << " = " << format_complex(z) << "\n";
}

void Report::complex_vector(const std::string& key, const Text& label, const Eigen::VectorXcd& v) {
  put(key, to_json(v));
  if (!impl_->shows(label)) return;
  std::string s;
  for (Eigen::Index i = 0; i < v.size(); ++i) s += (i ? ",  " : "") + format_complex(v(i));
  impl_->out() << "  " << impl_->label(label) << ": " << (v.size() ? s : "(none)") << "\n";
}

void Report::polynomial(const std::string& key, const Text& label, const Eigen::VectorXd& p, const std::string& var) {
  put(key, to_json(p));
  if (impl_->shows(label)) impl_->out() << "  " << impl_->label(label) << " = " << format_polynomial(p, var) << "\n";
}

void Report::transfer_function(const std::string& key, const Text& label, const ctl::TransferFunction& G) {
  put(key, to_json(G));
  if (!impl_->shows(label)) return;
  const std::string var = G.Ts > 0 ? "z" : "s";
  const std::string num = format_polynomial(G.num, var), den = format_polynomial(G.den, var);
  const std::string lhs = "  " + impl_->label(label) + " = ";
  if (den == "1") {
    impl_->out() << lhs << num << "\n";
    return;
  }
  const std::size_t w = std::max(num.size(), den.size()) + 2;
  auto centered = [&](const std::string& s) { return std::string((w - s.size()) / 2, ' ') + s; };
  const std::string pad(display_width(lhs), ' ');
  impl_->out() << pad << centered(num) << "\n" << lhs << std::string(w, '-') << "\n" << pad << centered(den) << "\n";
}

void Report::state_space(const std::string& key, const Text& label, const ctl::StateSpace& sys) {
  put(key, to_json(sys));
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
  Figure placed = fig;
  placed.place = {impl_->info.name, impl_->section, impl_->section_title, impl_->figures + 1};
  placed.write(impl_->options.plot_dir);
  ++impl_->figures;
}

int Report::finish() {
  if (impl_->options.json) {
    const std::string text = impl_->json.dump(2, ' ', false, program::json::error_handler_t::replace) + "\n";
    if (impl_->options.answers_file.empty()) {
      std::cout << text;
    } else {
      std::ofstream out(impl_->options.answers_file, std::ios::binary | std::ios::trunc);
      if (!(out << text) || !out.flush())
        throw ctl::ValueError("Report: cannot write the answers to --answers " + impl_->options.answers_file);
    }
  }
  if (impl_->options.plot && impl_->figures > 0)
    detail::render_figures(impl_->info.name, impl_->options.plot_dir, impl_->options.json);
  return 0;
}

int run_program(int argc, char** argv, const ProgramInfo& info, const std::function<void(Report&)>& body) {
  const Options options = parse_options(argc, argv, info);
  try {
    Report report(info, options);
    body(report);
    return report.finish();
  } catch (const ctl::Error& e) {
    std::cerr << info.name << ": error: " << e.what() << "\n";
  } catch (const std::exception& e) {
    std::cerr << info.name << ": internal error: " << e.what() << "\n";
  }
  return 1;
}

}  // namespace program
