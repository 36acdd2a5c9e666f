// libFuzzer target: the figure-file writer (targets/figure_target.cpp).
#include "fuzz_check.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  fuzz::figure_file(data, size);
  return 0;
}
