#pragma once
// The fuzz targets' shared pieces: a property check that fails loudly (libFuzzer reports the
// uncaught exception as a crash and saves the input; the replay test reports it as a failure),
// and a reader that turns the fuzzer's bytes into sizes, strings and doubles.
#include <cstddef>
#include <cstdint>
#include <algorithm>
#include <cstring>
#include <stdexcept>
#include <string>

namespace fuzz {

// A property of the code under test that the input broke.
struct Violation : std::logic_error {
  using std::logic_error::logic_error;
};
inline void check(bool ok, const std::string& what) {
  if (!ok) throw Violation("fuzz property violated: " + what);
}

// Consumes the input from the front; past its end every read gives zeros and empty strings.
class Bytes {
 public:
  Bytes(const std::uint8_t* data, std::size_t size) : p_(data), n_(size) {}
  std::size_t left() const { return n_; }
  std::uint8_t byte() {
    if (n_ == 0) return 0;
    --n_;
    return *p_++;
  }
  // A count in [0, min(max, 255)].
  std::size_t count(std::size_t max) { return max == 0 ? 0 : byte() % (max + 1); }
  // Any double: NaN, infinities, subnormals and huge values included.
  double number() {
    std::uint64_t bits = 0;
    for (int k = 0; k < 8; ++k) bits = bits << 8 | byte();
    double x;
    std::memcpy(&x, &bits, sizeof x);
    return x;
  }
  // Up to max bytes, not necessarily UTF-8.
  std::string text(std::size_t max) {
    const std::size_t len = std::min(count(max), n_);
    std::string s(reinterpret_cast<const char*>(p_), len);
    p_ += len;
    n_ -= len;
    return s;
  }
  // The rest of the input.
  std::string rest() {
    std::string s(reinterpret_cast<const char*>(p_), n_);
    p_ += n_;
    n_ = 0;
    return s;
  }

 private:
  const std::uint8_t* p_;
  std::size_t n_;
};

// The targets (each checks its properties with check() and lets nothing else escape).
void grader_output(const std::uint8_t* data, std::size_t size);  // grader_output_target.cpp
void figure_file(const std::uint8_t* data, std::size_t size);    // figure_target.cpp

}  // namespace fuzz
