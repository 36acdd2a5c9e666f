#pragma once
// The grader's state while it runs, shared by the framework (grader.cpp: what a graded test
// calls) and the program around it (grader_main.cpp: the command line, the score table,
// results.json). Private to grading/: the exercises' graders include grader.hpp.
#include <map>
#include <string>
#include <vector>

#include "grader.hpp"
#include "sandbox.hpp"

namespace grade {

// What the command line (and the environment) asked for.
struct Config {
  std::map<std::string, std::string> programs;  // exercise -> path
  std::string program_dir, suffix, single_program;
  std::string compiler_messages_dir;  // --compiler-messages=DIR: DIR/exNN.txt of an exercise that did not compile
  std::vector<std::string> exercises;
  std::string results_file;
  std::string expect;
  double timeout = 0.0;  // 0: each test's own limit
  unsigned long long seed = 0;  // drawn per run (grader_main.cpp) unless CTL_GRADE_SEED / --seed
  bool quiet = false;
  bool namespaces = true;    // false: --no-namespaces
  bool brief_table = false;  // --brief: the first line of each failed item's messages only
};
extern Config g_config;
// What the machine lets the grader enforce on each run (probed in main).
extern Sandbox g_sandbox;

// The graded test that runs (then one row of the score table and of results.json).
struct Record {
  std::string name, status, hint, messages;
  double points = 0.0, score = 0.0;
  bool declared = false;
  double seconds = 0.0;
};
extern Record g_current;
// The limits of the running test's runs: its GRADE's, the time limit replaced by --timeout.
extern Limits g_limits;

bool executable(const std::string& path);
// The program graded for an exercise (--program, --program-dir with --suffix, CTL_GRADE_PROGRAM).
std::string program_for(const std::string& exercise);
// Points (or seconds) as text: 2, 1.5.
std::string points_text(double x);

}  // namespace grade
