// libFuzzer target: the grader reading a program's --json output (targets/grader_output_target.cpp).
#include "fuzz_check.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  fuzz::grader_output(data, size);
  return 0;
}
