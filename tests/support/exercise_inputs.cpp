#include "exercise_inputs.hpp"

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "test_paths.hpp"

namespace ctl_test {

nlohmann::json exercise_data_file(const std::string& exercise) {
  const std::string path = source_dir() + "/exercises/data/" + exercise + ".json";
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read " + path);
  return nlohmann::json::parse(in);
}

nlohmann::json lecture_input(const std::string& exercise) {
  const nlohmann::json file = exercise_data_file(exercise);
  nlohmann::json input = nlohmann::json::object();
  for (const auto& [key, definition] : file.at("keys").items()) input[key] = definition.at("value");
  return input;
}

std::string temp_file(const std::string& name, const std::string& text) {
  const std::filesystem::path path = std::filesystem::temp_directory_path() / ("ctl_" + std::to_string(getpid()) + "_" + name);
  std::ofstream(path, std::ios::binary | std::ios::trunc) << text;
  return path.string();
}

}  // namespace ctl_test
