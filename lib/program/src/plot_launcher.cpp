#include "plot_launcher.hpp"

#include <cstdlib>
#include <filesystem>
#include <iostream>

namespace program::detail {

namespace {

// The renderer: $CTL_PLOT_SCRIPT, else bin/ctl-plot beside this program (see lib/program/CMakeLists.txt).
std::string plot_script() {
  if (const char* env = std::getenv("CTL_PLOT_SCRIPT")) return env;
  std::error_code ec;
  const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (ec) return "";
  const std::filesystem::path script = self.parent_path() / "ctl-plot";
  return std::filesystem::exists(script, ec) ? script.string() : "";
}

}  // namespace

bool render_figures(const std::string& program, const std::string& dir, bool quiet_stdout) {
  std::cout.flush();
  const std::string script = plot_script();
  // The renderer prints one line (or says why it cannot); its failure never fails the program. Only
  // the figures written since the last rendering: the tour's programs share one folder.
  const bool rendered =
      !script.empty() &&
      std::system(("\"" + script + "\" --only-changed \"" + dir + "\"" + (quiet_stdout ? " 1>&2" : "")).c_str()) == 0;
  if (!rendered)
    std::cerr << program << ": figure files are in " << dir << " (not rendered"
              << (script.empty() ? "; render them with ./workbench plot " + dir : "; see the message above") << ")\n";
  return rendered;
}

}  // namespace program::detail
