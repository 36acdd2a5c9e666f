#include "hint_code.hpp"

#include <algorithm>
#include <stdexcept>

namespace hint_code {
namespace {

const std::string kThrow = "throw ctl::NotImplemented(";

int line_of(const std::string& s, std::size_t pos) {
  return 1 + static_cast<int>(std::count(s.begin(), s.begin() + static_cast<std::ptrdiff_t>(pos), '\n'));
}

std::size_t skip_space(const std::string& s, std::size_t i) {
  while (i < s.size() && (s[i] == ' ' || s[i] == '\n' || s[i] == '\t' || s[i] == '\r')) ++i;
  return i;
}

// The joined literals from `i` (just after the opening parenthesis); sets `end` past the `)`.
std::string message(const std::string& s, std::size_t i, int line, std::size_t& end) {
  std::string text;
  for (i = skip_space(s, i); i < s.size() && s[i] == '"'; i = skip_space(s, i)) {
    for (++i; i < s.size() && s[i] != '"'; ++i) {
      if (s[i] == '\n') break;
      if (s[i] == '\\' && i + 1 < s.size()) {
        ++i;
        text += s[i] == 'n' ? '\n' : s[i];
      } else {
        text += s[i];
      }
    }
    if (i >= s.size() || s[i] != '"')
      throw std::runtime_error("line " + std::to_string(line) + ": a string literal of the hint is not closed");
    ++i;
  }
  if (i >= s.size() || s[i] != ')')
    throw std::runtime_error("line " + std::to_string(line) + ": the hint is not a sequence of string literals closed by ')'");
  end = i + 1;
  return text;
}

std::vector<std::string> fragments(const std::string& text, int line) {
  std::vector<std::string> code;
  for (std::size_t open = text.find('`'); open != std::string::npos; open = text.find('`', open)) {
    const std::size_t close = text.find('`', open + 1);
    if (close == std::string::npos)
      throw std::runtime_error("line " + std::to_string(line) + ": a backtick of the hint is not closed");
    code.push_back(text.substr(open + 1, close - open - 1));
    open = close + 1;
  }
  return code;
}

}  // namespace

std::vector<Hint> hints(const std::string& source) {
  std::vector<Hint> out;
  for (std::size_t pos = source.find(kThrow); pos != std::string::npos; pos = source.find(kThrow, pos + 1)) {
    Hint h;
    h.line = line_of(source, pos);
    std::size_t end = 0;
    h.text = message(source, pos + kThrow.size(), h.line, end);
    h.code = fragments(h.text, h.line);
    out.push_back(std::move(h));
  }
  return out;
}

std::string statement(const std::string& fragment) {
  return !fragment.empty() && (fragment.back() == ';' || fragment.back() == '}') ? fragment : "(void)(" + fragment + ");";
}

std::string with_hint_code(const std::string& source, const std::string& path) {
  std::string out;
  std::size_t copied = 0;
  for (const Hint& h : hints(source)) {
    const std::size_t pos = source.find(kThrow, copied == 0 ? 0 : copied + 1);
    out += source.substr(copied, pos - copied);
    const std::string here = "#line " + std::to_string(h.line) + " \"" + path + "\"\n";
    out += "{\n" + here;
    for (const auto& f : h.code) out += statement(f) + " ";
    out += "\n}\n" + here;
    copied = pos;
  }
  return out + source.substr(copied);
}

}  // namespace hint_code
