// lucerna: render, inspect, benchmark and view OBJ and glTF scenes with forward and deferred shading.
// Exit codes: 0 success, 1 a run error (a file, the GPU), 2 a usage error (the command line); every error is
// printed as "lucerna: error: ..." on stderr.
#include <cstdio>
#include <vector>

#include "app/cli_checks.hpp"
#include "app/command.hpp"
#include "core/error.hpp"

int main(int argc, char** argv) {
    CLI::App app{"Lucerna: forward and deferred rendering of multi-material OBJ and glTF scenes"};
    app.set_version_flag("--version", std::string(LUCERNA_VERSION));
    app.require_subcommand(1);

    std::vector<lucerna::Command> commands{lucerna::add_render_command(app), lucerna::add_info_command(app)};
#ifdef LUCERNA_HAS_BENCH
    commands.push_back(lucerna::add_bench_command(app));
#endif
#ifdef LUCERNA_HAS_VIEWER
    commands.push_back(lucerna::add_view_command(app));
#endif

    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        if (e.get_exit_code() == 0) return app.exit(e);  // --help, --version
        std::fprintf(stderr, "lucerna: error: %s (see --help)\n", e.what());
        return lucerna::kExitUsageError;
    }
    try {
        for (auto& command : commands)
            if (*command.cli) return command.run();
    } catch (const lucerna::UsageError& e) {
        std::fprintf(stderr, "lucerna: error: %s\n", e.what());
        return lucerna::kExitUsageError;
    } catch (const lucerna::Error& e) {
        std::fprintf(stderr, "lucerna: error: %s\n", e.what());
        return lucerna::kExitRunError;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "lucerna: error: internal error: %s\n", e.what());
        return lucerna::kExitRunError;
    }
    return 0;
}
