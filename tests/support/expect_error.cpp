#include "expect_error.hpp"

#include <cstdlib>
#include <memory>
#include <typeinfo>
#if defined(__GNUG__)
#include <cxxabi.h>
#endif

namespace ctl_test {

namespace {

// "ctl::ValueError" rather than the mangled "N3ctl10ValueErrorE".
std::string class_name(const std::exception& e) {
  const char* name = typeid(e).name();
#if defined(__GNUG__)
  int status = 0;
  const std::unique_ptr<char, void (*)(void*)> demangled(abi::__cxa_demangle(name, nullptr, nullptr, &status),
                                                         std::free);
  if (status == 0) return demangled.get();
#endif
  return name;
}

// `part` occurs in `what`; a leading '^' ties it to the start, a trailing '$' to the end.
bool contains(const std::string& what, std::string part) {
  const bool at_start = !part.empty() && part.front() == '^';
  if (at_start) part.erase(0, 1);
  const bool at_end = !part.empty() && part.back() == '$';
  if (at_end) part.pop_back();
  const std::size_t pos = at_end ? what.rfind(part) : what.find(part);
  return pos != std::string::npos && (!at_start || pos == 0) && (!at_end || pos + part.size() == what.size());
}

// "a", "b", "c"
std::string quoted(const std::vector<std::string>& parts) {
  std::string list;
  for (const std::string& part : parts) list += (list.empty() ? "\"" : ", \"") + part + "\"";
  return list;
}

}  // namespace

::testing::AssertionResult check_thrown(const char* statement, const char* type, const std::vector<std::string>& parts,
                                        Thrown thrown, const std::exception* e) {
  std::vector<std::string> missing;
  if (thrown == Thrown::Expected)
    for (const std::string& part : parts)
      if (!contains(e->what(), part)) missing.push_back(part);
  if (thrown == Thrown::Expected && missing.empty()) return ::testing::AssertionSuccess();
  ::testing::AssertionResult failure = ::testing::AssertionFailure();
  failure << "Expected: " << statement << " throws " << type << " with a message containing " << quoted(parts)
          << "\n  Actual: ";
  switch (thrown) {
    case Thrown::Nothing: return failure << "it throws nothing";
    case Thrown::NotStd: return failure << "it throws something not derived from std::exception";
    case Thrown::Other: return failure << "it throws " << class_name(*e) << ": " << e->what();
    case Thrown::Expected: break;
  }
  return failure << "the message of its " << class_name(*e) << " lacks " << quoted(missing) << ": " << e->what();
}

}  // namespace ctl_test
