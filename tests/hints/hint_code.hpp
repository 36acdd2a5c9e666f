#pragma once
// The hints of the exercise skeletons (exercises/exNN.cpp) as data: the message of each
// `throw ctl::NotImplemented("...")` and the C++ written in it between backticks. Every hint shows
// code a student can type; tests/exercises/test_hints.cpp and the programs build/hint_check/exNN
// (each skeleton with its hints' code run before each throw) check that it compiles and runs.
#include <string>
#include <vector>

namespace hint_code {

struct Hint {
  int line = 0;                    // line of the `throw` in the skeleton (1-based)
  std::string text;                // the message, adjacent string literals joined
  std::vector<std::string> code;   // the fragments between backticks, in order
};

// Every hint of a skeleton's source text. Throws std::runtime_error naming the line when a
// message is not a sequence of plain string literals closed by `)`.
std::vector<Hint> hints(const std::string& source);

// The statement a fragment becomes: itself when it ends with ';' or '}' (a declaration or a
// statement, whose names the later fragments of the same hint may use), otherwise the expression
// `(void)(fragment);`.
std::string statement(const std::string& fragment);

// The skeleton with each hint's code inserted as a block just before its `throw`, the block on the
// throw's line of `path` (#line), so that a compiler message points at the hint.
std::string with_hint_code(const std::string& source, const std::string& path);

}  // namespace hint_code
