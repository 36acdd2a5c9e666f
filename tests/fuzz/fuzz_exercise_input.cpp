// libFuzzer target: an exercise program's --input file (lib/program/src/exercise_driver.cpp and the
// reference solutions' items on whatever data it holds). The ten programs' main() are compiled in
// as fuzz_main_exNN (tests/fuzz/CMakeLists.txt), and each input runs one of them as
//   exNN_solution --json --input FILE
// Properties (check_exercise_run in targets/exercise_case.hpp): exit code 0 with every item
// answered or reporting its error in one JSON object, or 2 for a file that is not the data of
// exercises/data/exNN.json (not JSON, not an object, a key unknown or missing, a value of another
// shape or not finite). The seeds exNN_lecture are the lecture's data, exNN_wrong_type the same
// with one value of another shape.
// A crash, a sanitizer report, a hang or an exception that escapes is a finding.
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>

#include "exercise_case.hpp"

int fuzz_main_ex01(int, char**);
int fuzz_main_ex02(int, char**);
int fuzz_main_ex03(int, char**);
int fuzz_main_ex04(int, char**);
int fuzz_main_ex05(int, char**);
int fuzz_main_ex06(int, char**);
int fuzz_main_ex07(int, char**);
int fuzz_main_ex08(int, char**);
int fuzz_main_ex09(int, char**);
int fuzz_main_ex10(int, char**);

namespace {

int (*const k_mains[10])(int, char**) = {fuzz_main_ex01, fuzz_main_ex02, fuzz_main_ex03, fuzz_main_ex04, fuzz_main_ex05,
                                         fuzz_main_ex06, fuzz_main_ex07, fuzz_main_ex08, fuzz_main_ex09, fuzz_main_ex10};

const std::string& input_path() {
  static const std::string path = "/tmp/ctl_fuzz_input_" + std::to_string(getpid()) + ".json";
  return path;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const fuzz::ExerciseCase c = fuzz::exercise_case(data, size);
  {
    std::ofstream f(input_path(), std::ios::binary | std::ios::trunc);
    f << c.input;
  }
  const std::string program = fuzz::exercise_name(c.exercise) + "_solution";
  std::string a0 = program, a1 = "--json", a2 = "--input", a3 = input_path();
  char* argv[] = {a0.data(), a1.data(), a2.data(), a3.data(), nullptr};

  std::ostringstream out, err;
  std::streambuf* cout_buf = std::cout.rdbuf(out.rdbuf());
  std::streambuf* cerr_buf = std::cerr.rdbuf(err.rdbuf());
  const int rc = k_mains[c.exercise - 1](4, argv);
  std::cout.rdbuf(cout_buf);
  std::cerr.rdbuf(cerr_buf);

  fuzz::check_exercise_run(program, rc, out.str(), err.str());
  return 0;
}
