#pragma once
// Private to lib/program: starts the renderer of figure files.
#include <string>

namespace program::detail {

/// Renders the figure files in `dir` that changed since they were last rendered (all that have no
/// PNG newer than themselves) with the `ctl-plot` script beside the running program
/// (written there by the build; the environment variable CTL_PLOT_SCRIPT overrides it). The
/// script's output goes to stderr when `quiet_stdout` (stdout carries JSON). Returns false, after
/// one line on stderr that names `dir`, when nothing could render them.
bool render_figures(const std::string& program, const std::string& dir, bool quiet_stdout);

}  // namespace program::detail
