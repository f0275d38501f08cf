// lucerna: render, inspect, benchmark and view OBJ scenes with forward and deferred shading.
#include <cstdio>
#include <vector>

#include "app/command.hpp"
#include "core/error.hpp"

int main(int argc, char** argv) {
    CLI::App app{"Lucerna: forward and deferred rendering of multi-material OBJ scenes"};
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
        return app.exit(e);
    }
    try {
        for (auto& command : commands)
            if (*command.cli) return command.run();
    } catch (const lucerna::Error& e) {
        std::fprintf(stderr, "lucerna: error: %s\n", e.what());
        return 1;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "lucerna: internal error: %s\n", e.what());
        return 2;
    }
    return 0;
}
