#pragma once
// While one item of an exercise program runs, a fatal signal (a segmentation fault, a division by
// zero, an abort...) is reported on stderr as "<program>: item K (<section>) crashed: <signal>",
// followed by each frame of the call stack that has a file and line (the student's
// exercises/exNN.cpp is compiled with debug information; the library and the driver are not), as
// addr2line gives them. Then the program ends with the same signal, so that the grader and the
// shell see the crash as before. Best effort: without addr2line or debug information only the
// first line is printed.
#include <string>

namespace exercise {

class ItemCrashReport {
 public:
  ItemCrashReport(const std::string& program, const std::string& item, const std::string& section);
  ~ItemCrashReport();
  ItemCrashReport(const ItemCrashReport&) = delete;
  ItemCrashReport& operator=(const ItemCrashReport&) = delete;
};

}  // namespace exercise
