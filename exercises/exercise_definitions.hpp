#pragma once
// The definition of each 演習 (exercises/exNN_items.cpp): its data, items and JSON keys, run by the
// programs exNN and exNN_solution (exercises/exercise_main.cpp.in) and, with solutions/ built,
// by the chapter the 演習 belongs to (chapters/chapter_exercise.hpp).
#include <program/exercise_driver.hpp>

namespace ex01 { exercise::Exercise definition(); }
namespace ex02 { exercise::Exercise definition(); }
namespace ex03 { exercise::Exercise definition(); }
namespace ex04 { exercise::Exercise definition(); }
namespace ex05 { exercise::Exercise definition(); }
namespace ex06 { exercise::Exercise definition(); }
namespace ex07 { exercise::Exercise definition(); }
namespace ex08 { exercise::Exercise definition(); }
namespace ex09 { exercise::Exercise definition(); }
namespace ex10 { exercise::Exercise definition(); }
