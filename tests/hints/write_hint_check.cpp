// write_hint_check SKELETON OUT NAME: writes OUT, the skeleton exercises/exNN.cpp with each hint's
// code run before its throw (hint_code.hpp), compiler messages naming the file NAME (a path
// relative to the checkout, so that the file is the same in every clone and the compiler cache
// hits). Used by the build (tests/CMakeLists.txt) for the programs
// build/hint_check/exNN.
#include <fstream>
#include <iostream>
#include <iterator>
#include <sstream>

#include "hint_code.hpp"

int main(int argc, char** argv) {
  if (argc != 4) {
    std::cerr << "usage: write_hint_check SKELETON OUT NAME\n";
    return 2;
  }
  std::ifstream in(argv[1], std::ios::binary);
  if (!in) {
    std::cerr << "write_hint_check: cannot read " << argv[1] << "\n";
    return 1;
  }
  const std::string source((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  try {
    const std::string checked = hint_code::with_hint_code(source, argv[3]);
    std::ofstream out(argv[2], std::ios::binary);
    out << checked;
    if (!out) throw std::runtime_error(std::string("cannot write ") + argv[2]);
  } catch (const std::exception& e) {
    std::cerr << "write_hint_check: " << argv[1] << ": " << e.what() << "\n";
    return 1;
  }
  return 0;
}
