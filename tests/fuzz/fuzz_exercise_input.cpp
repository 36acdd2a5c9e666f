// libFuzzer target: an exercise program's --input file (lib/program/src/exercise_driver.cpp and the
// reference solutions' items on whatever data it holds). The ten exercises' items and solutions are
// linked in (tests/fuzz/CMakeLists.txt), and each input runs one of them as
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
#include "exercise_definitions.hpp"

namespace {

exercise::Exercise (*const k_definitions[10])() = {ex01::definition, ex02::definition, ex03::definition, ex04::definition,
                                                   ex05::definition, ex06::definition, ex07::definition, ex08::definition,
                                                   ex09::definition, ex10::definition};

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
  const int rc = exercise::run(4, argv, k_definitions[c.exercise - 1]());
  std::cout.rdbuf(cout_buf);
  std::cerr.rdbuf(cerr_buf);

  fuzz::check_exercise_run(program, rc, out.str(), err.str());
  return 0;
}
