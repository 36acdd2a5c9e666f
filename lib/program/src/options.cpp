#include "program/options.hpp"

#include <algorithm>
#include <cstdlib>
#include <iostream>

namespace program {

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
  if (info.takes_input)
    std::cout << "  --input FILE   take the problem data from FILE.json instead of the lecture\n"
              << "  --answers FILE write the JSON (as --json) to FILE instead of stdout: what your code prints\n"
              << "                 stays on stdout, apart from the answers (the grader uses this)\n";
  std::cout << "  --help         this text\n";
  if (!info.json_keys.empty()) {
    std::size_t w = 0;
    for (const auto& k : info.json_keys) w = std::max(w, k.key.size());
    std::cout << "\nJSON keys (values in the form of docs/JSON.md: matrices as lists of rows, complex numbers\n"
                 "[re, im], polynomials full length, a non-finite number null with <key>_status beside it):\n";
    for (const auto& k : info.json_keys)
      std::cout << "  " << k.key << std::string(w - k.key.size() + 2, ' ') << k.meaning << "\n";
  }
}

[[noreturn]] void usage_error(const ProgramInfo& info, const std::string& what) {
  std::cerr << info.name << ": " << what << " (see " << info.name << " --help)\n";
  std::exit(2);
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
    } else if (a == "--answers" && info.takes_input) {
      o.answers_file = next("a file name");
      o.json = true;
    } else {
      usage_error(info, "unknown option '" + a + "'");
    }
  }
  return o;
}

}  // namespace program
