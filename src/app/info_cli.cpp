// Registers `lucerna info`; the work is in info_command.cpp.
#include <iostream>
#include <memory>

#include "app/command.hpp"
#include "app/info_command.hpp"
#include "assets/obj_loader.hpp"

namespace lucerna {

Command add_info_command(CLI::App& app) {
    struct Options {
        std::string path;
        bool json = false;
        ObjLoadOptions obj;
    };
    auto options = std::make_shared<Options>();
    auto* cmd = app.add_subcommand("info", "list an OBJ's or glTF's materials, material sets and warnings");
    cmd->add_option("file", options->path, "the .obj, .gltf or .glb file")->required();
    cmd->add_flag("--json", options->json, "machine-readable output");
    add_obj_options(cmd, options->obj);
    return {cmd, [options] { return run_info(options->path, options->json, std::cout, std::cerr, options->obj); }};
}

}  // namespace lucerna
