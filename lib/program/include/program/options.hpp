#pragma once
/// \file options.hpp
/// The command line every program accepts: --help, --json, --plot [DIR], --lang en|ja, --brief,
/// and --input FILE for the exercise programs.
#include <string>
#include <vector>

#include "program/text.hpp"

namespace program {

/// One documented key of a program's --json output (listed by --help).
struct JsonKey {
  std::string key, meaning;
};

/// What a program is: its name, the lecture section it mirrors and its JSON keys, for --help.
struct ProgramInfo {
  std::string name;
  Text title;
  std::string sections;  ///< e.g. "3-1 .. 3-6, 演習3"
  std::vector<JsonKey> json_keys;
  bool takes_input = false;  ///< accepts --input FILE.json (exercise programs)
};

/// The parsed command line.
struct Options {
  bool json = false;       ///< print one JSON object instead of text
  bool brief = false;      ///< the course tour: headings and key results only
  bool plot = false;       ///< write figure files (and render them when matplotlib is present)
  std::string plot_dir;    ///< where figures go (default out/<program>)
  Lang lang = Lang::En;
  std::string input_file;  ///< --input FILE.json
  /// --answers FILE (exercise programs): the --json object goes to FILE, not to stdout, so that
  /// what the student's code prints stays apart from the answers (the grader's channel).
  std::string answers_file;
};

/// Parses argv. Prints the help text and exits 0 on --help; prints the problem and exits 2 on an
/// unknown or malformed option (programs are run by students: one clear line, no stack trace).
Options parse_options(int argc, char** argv, const ProgramInfo& info);

}  // namespace program
