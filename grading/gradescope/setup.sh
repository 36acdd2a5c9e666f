#!/usr/bin/env bash
# Gradescope's autograder setup, run once as root when the autograder image is built. The zip that
# ./workbench grade --package writes (README.md, "For instructors") is unpacked at
# /autograder/source with this file at its root. ./workbench grade installs the Debian packages
# that are missing (the list in ./workbench, bubblewrap among them: the sandbox of every graded run;
# none when all are there) and builds the library, the
# grader and the skeletons, so that grading a submission compiles only the student's files. A
# failed install or build fails the setup.
#   AUTOGRADER_ROOT  the autograder's folder, the package in its source/ (default /autograder)
set -euo pipefail
SRC="${AUTOGRADER_ROOT:-/autograder}/source"
export CTL_BUILD_DIR="$SRC/build" CTL_GRADE_OUT="$SRC/out/grade"
bash "$SRC/workbench" grade  # the skeletons score 0: this run installs and builds
