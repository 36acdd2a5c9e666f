#pragma once
// The 演習 in a chapter program. Their answers live in solutions/ only: with solutions/ built, a
// chapter walks through an 演習 by running the reference solution's items on the lecture's data
// (the items of exercises/exNN_items.cpp, exactly as exNN_solution runs them); without solutions/,
// it says where the exercise is (./workbench run exNN) and prints no answer.
#include <optional>
#include <string>
#include <vector>

#include <program/exercise_driver.hpp>
#include <program/report.hpp>

namespace chapter {

// The chapter's 演習 program (e.g. "ex04") and, when solutions/ is built, its definition with the
// reference solution linked. Generated per chapter by chapters/CMakeLists.txt
// (chapters/chapter_reference.cpp.in).
struct ChapterExercise {
  std::string name;
  std::optional<exercise::Exercise> reference;
};
ChapterExercise chapter_exercise();

// The items `ids` of the chapter's 演習 ("1", "2", ...) at this point of the chapter: the
// reference's answers under /exercise/items/<K> of the JSON, or where to find them.
void exercise_items(program::Report& r, const std::vector<std::string>& ids);

}  // namespace chapter
