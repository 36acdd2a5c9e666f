#pragma once
// The data of an 演習 as the tests pass it to a program: the lecture's values of the data file
// exercises/data/exNN.json (program/exercise_data.hpp says its form) as one --input object, and
// input files in the temporary folder.
#include <nlohmann/json.hpp>
#include <string>

namespace ctl_test {

// The data file exercises/data/<exercise>.json of the checkout, as it is.
nlohmann::json exercise_data_file(const std::string& exercise);
// Its lecture's data as an --input object: {key: the "value" of that key} for every key.
nlohmann::json lecture_input(const std::string& exercise);
// Writes `text` to <temporary folder>/ctl_<pid>_<name> and returns that path.
std::string temp_file(const std::string& name, const std::string& text);

}  // namespace ctl_test
