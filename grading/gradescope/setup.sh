#!/usr/bin/env bash
# Gradescope autograder setup (runs once when the autograder image is built).
# The autograder zip holds this repository at /autograder/source — without solutions/ if the
# course does not publish them (./workbench grade never needs them). Installs the Debian
# packages and builds the library, the grader and the skeletons, so that grading a submission
# only compiles the student's files.
set -euo pipefail
cd /autograder/source
chmod +x workbench grading/gradescope/run_autograder
./workbench grade >/dev/null || true  # the skeletons score 0; this run only builds
