// The table of known limits (tests/data/known_limits.json) names cases that exist, with the
// fields the benchmark tests read.
#include <gtest/gtest.h>

#include <algorithm>
#include <set>
#include <string>

#include "benchmark_cases.hpp"

namespace {

const std::set<std::string> kFamilies = {"expm", "care", "dare", "place"};

TEST(KnownLimits, EveryEntryNamesACaseAndSaysWhy) {
  ASSERT_FALSE(ctl_test::known_limits().empty());
  for (const auto& l : ctl_test::known_limits()) {
    const std::string family = l.at("family"), name = l.at("case"), outcome = l.at("outcome");
    ASSERT_EQ(kFamilies.count(family), 1u) << family;
    const auto names = ctl_test::benchmark_case_names(family);
    EXPECT_NE(std::find(names.begin(), names.end(), name), names.end()) << family << "/" << name;
    EXPECT_TRUE(outcome == "limit" || outcome == "throws") << name;
    if (outcome == "limit") {
      EXPECT_GT(l.at("ours").get<double>(), 0.0) << name;
    } else {
      EXPECT_FALSE(l.at("message").empty()) << name;
    }
    EXPECT_TRUE(l.at("status") == "inherent" || l.at("status") == "open") << name;
    EXPECT_FALSE(l.at("why").get<std::string>().empty()) << name;
  }
}

}  // namespace
