// The fuzz targets' seed corpus and every input a fuzzing run found (tests/fuzz/corpus/<target>/
// and tests/fuzz/regressions/<target>/) replayed in the normal build, so that what fuzzing once
// found stays fixed without clang or libFuzzer. The exercise inputs run the real programs
// exNN_solution as child processes; the other two targets are called in this process.
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "exercise_case.hpp"
#include "fuzz_check.hpp"
#include "run_program.hpp"
#include "test_paths.hpp"

namespace {

namespace fs = std::filesystem;

// Every input of the target: its seed corpus and its regressions.
std::vector<fs::path> inputs_of(const std::string& target) {
  std::vector<fs::path> files;
  for (const char* folder : {"corpus", "regressions"}) {
    const fs::path dir = fs::path(ctl_test::source_dir()) / "tests/fuzz" / folder / target;
    if (!fs::is_directory(dir)) continue;
    for (const auto& e : fs::directory_iterator(dir))
      if (e.is_regular_file()) files.push_back(e.path());
  }
  return files;
}

std::string bytes_of(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

void replay(const std::string& target, void (*run)(const std::uint8_t*, std::size_t)) {
  const std::vector<fs::path> files = inputs_of(target);
  ASSERT_FALSE(files.empty()) << "no seed corpus in tests/fuzz/corpus/" << target;
  for (const fs::path& f : files) {
    SCOPED_TRACE(f.string());
    const std::string b = bytes_of(f);
    EXPECT_NO_THROW(run(reinterpret_cast<const std::uint8_t*>(b.data()), b.size()));
  }
}

TEST(FuzzReplay, grader_output) { replay("fuzz_grader_output", fuzz::grader_output); }

TEST(FuzzReplay, figure_file) { replay("fuzz_figure_file", fuzz::figure_file); }

TEST(FuzzReplay, exercise_input) {
  const std::vector<fs::path> files = inputs_of("fuzz_exercise_input");
  ASSERT_FALSE(files.empty()) << "no seed corpus in tests/fuzz/corpus/fuzz_exercise_input";
  const fs::path work = fs::temp_directory_path() / ("ctl_fuzz_replay_" + std::to_string(getpid()));
  fs::create_directories(work);
  for (const fs::path& f : files) {
    SCOPED_TRACE(f.string());
    const std::string b = bytes_of(f);
    const fuzz::ExerciseCase c = fuzz::exercise_case(reinterpret_cast<const std::uint8_t*>(b.data()), b.size());
    const std::string program = fuzz::exercise_name(c.exercise) + "_solution";
    const fs::path input = work / "input.json";
    std::ofstream(input, std::ios::binary | std::ios::trunc) << c.input;
    ctl_test::RunLimits limits;
    limits.timeout_seconds = 120.0;
    const ctl_test::ProgramResult r =
        ctl_test::run_program(ctl_test::program_path(program), {"--json", "--input", input.string()}, limits);
    ASSERT_FALSE(r.timed_out) << program << " did not finish";
    ASSERT_EQ(r.signal, 0) << program << " crashed: " << r.err;
    EXPECT_NO_THROW(fuzz::check_exercise_run(program, r.exit_code, r.out, r.err));
  }
  fs::remove_all(work);
}

}  // namespace
