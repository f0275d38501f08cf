#pragma once
// `lucerna bench --plot`: the plot is drawn by scripts/plot_bench.py (matplotlib), run as a child process on the
// JSON the bench wrote. Debian's /usr/bin/python3 is preferred (it has python3-matplotlib; a pyenv or venv python3
// first on PATH often has not), else python3 from PATH.
#include <string>

namespace lucerna::bench {

// $LUCERNA_PLOT_SCRIPT, else the repository's scripts/plot_bench.py recorded at build time.
std::string plot_script_path();

// Throws lucerna::Error saying what to install when the script, python3 or matplotlib is missing. Quick (one
// `--check` run of the script); called before a run starts so a missing package does not cost a whole run.
void check_plot_available();

// Draws `json_path` into `out_path` (.png, .svg or .pdf). Throws lucerna::Error naming the file on failure.
void run_plot_script(const std::string& json_path, const std::string& out_path);

}  // namespace lucerna::bench
