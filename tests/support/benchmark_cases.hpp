#pragma once
/// \file benchmark_cases.hpp
/// The benchmark collection's cases as copied into tests/data (expm, care, dare, place), the
/// peers' figures on them and the table of known limits (tests/data/known_limits.json), for the
/// data-driven accuracy tests: one test per case, measured as the case file's conventions say,
/// held to max(2 × the better peer, 1e-14) unless the case is a documented limit.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace ctl_test {

/// The cases of tests/data/<family>_cases.json (read once).
const nlohmann::json& benchmark_cases(const std::string& family);

/// The case of that name (fails the test, returns an empty object, when absent).
const nlohmann::json& benchmark_case(const std::string& family, const std::string& name);

/// Names of the cases, in file order (for INSTANTIATE_TEST_SUITE_P).
std::vector<std::string> benchmark_case_names(const std::string& family);

/// A GoogleTest parameter name for a case name: letters, digits and '_' only.
std::string gtest_case_name(const std::string& name);

/// Octave's (control package, SLICOT) figure for a case in the given measure: the smaller of the
/// figure quoted in tests/data/octave_figures.json and, for the main measure of expm, care and
/// dare, the one measured by scripts/octave_benchmark_figures.m (tests/data/octave_measured.txt);
/// -1 when there is neither (Octave refused, or no figure is recorded).
double octave_figure(const std::string& family, const std::string& name, const std::string& measure);

/// Octave's own place gain for a placement case (rows of K, u = -Kx), from
/// tests/data/octave_place_gains.txt (written by scripts/octave_place_gains.m: Octave 7.3.0,
/// control 3.4.0, SLICOT SB01BD); null when Octave gave none.
const nlohmann::json& octave_place_gain(const std::string& name);

/// The bar of issue 22: max(2 × the better of the peers' figures, 1e-14); a figure < 0 or NaN
/// means that peer has none (it failed or was not run). With no peer figure, `fallback`.
double peer_bar(double scipy, double octave, double fallback);

/// The entry of tests/data/known_limits.json for a case (null when it is not a known limit):
/// {"family", "case", "outcome": "throws" | "limit", "error", "message" (for "throws"),
/// "measure", "ours", "scipy", "octave", "why"}.
const nlohmann::json& known_limit(const std::string& family, const std::string& name);

/// All entries of the known-limits table.
const nlohmann::json& known_limits();

}  // namespace ctl_test
