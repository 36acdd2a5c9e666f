#pragma once
// Where the tests find the source tree (data files, the course map) and the built programs.
// Defined in test_paths.cpp, which CMake writes into the build folder (test_paths.cpp.in): the
// absolute paths live in that one small file instead of every test's command line, so that a
// clone in another folder reuses the compiler cache for everything else.
#include <string>
#include <vector>

namespace ctl_test {

// The project's source folder (the checkout), without a trailing slash.
const std::string& source_dir();
// The folder of the built programs (build/bin), without a trailing slash.
const std::string& bin_dir();
// The chapters 1-10 linked without the reference solutions (chapters/CMakeLists.txt), same names.
const std::string& without_solutions_dir();
// The skeletons run with their hints' code (tests/hints/hint_code.hpp), named exNN.
const std::string& hint_check_dir();
// Every program of bin_dir() (chapters, case studies, exercises and solutions), as CMake lists them.
const std::vector<std::string>& programs();

}  // namespace ctl_test
