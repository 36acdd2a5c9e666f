#include "chapter_exercise.hpp"

namespace chapter {

void exercise_items(program::Report& r, const std::vector<std::string>& ids) {
  const ChapterExercise ex = chapter_exercise();
  if (ex.reference) {
    static bool first = true;  // the items of every call go to one object /exercise/items
    if (first) r.json("exercise", program::json{{"program", ex.name + "_solution"}, {"items", program::json::object()}});
    first = false;
    program::Report items = r.under("/exercise");
    exercise::run_items(*ex.reference, exercise::lecture_data(*ex.reference), items, ids);
    return;
  }
  std::string items, commands;
  for (const std::string& id : ids) {
    items += (items.empty() ? "" : ", ") + id;
    commands += "\n  ./workbench run " + ex.name + " --item " + id;
  }
  const std::string number = "演習" + std::to_string(std::stoi(ex.name.substr(2)));
  r.section(number, {"Exercise (" + ex.name + ", items " + items + ")", "演習 (" + ex.name + " の小問 " + items + ")"});
  r.text({"Your answers, from exercises/" + ex.name + ".cpp:" + commands +
              "\nThe reference solution (solutions/) is not part of this build.",
          "自分の解答 (exercises/" + ex.name + ".cpp) を実行する:" + commands + "\n模範解答 (solutions/) はこのビルドに含まれていません。"},
         true);
  r.json("exercise", program::json{{"program", ex.name}, {"reference", "absent"}});
}

}  // namespace chapter
