#include "gl/shader_source.hpp"

#include <fstream>
#include <set>
#include <sstream>

#include "core/error.hpp"

namespace lucerna::gl {

namespace {

struct Expander {
    std::filesystem::path root;
    LoadedShaderSource out;
    std::set<std::filesystem::path> included;  // #pragma once semantics for every file

    void expand(const std::filesystem::path& file, std::string& text, int depth) {
        if (depth > 32) throw Error(file.string(), 0, "#include nested too deeply (a cycle?)");
        std::ifstream in(file);
        if (!in) throw Error(file.string(), 0, "cannot open shader file");
        out.dependencies.push_back(file);
        const int index = int(out.stage.file_names.size());
        out.stage.file_names.push_back(std::filesystem::relative(file, root).string());
        text += "#line 1 " + std::to_string(index) + "\n";
        std::string line;
        int number = 0;
        while (std::getline(in, line)) {
            ++number;
            std::string trimmed = line.substr(std::min(line.find_first_not_of(" \t"), line.size()));
            if (trimmed.rfind("#include", 0) != 0) {
                if (trimmed.rfind("#version", 0) == 0) line = "// " + line;  // the loader writes #version
                text += line + "\n";
                continue;
            }
            auto open = trimmed.find('"');
            auto close = trimmed.rfind('"');
            if (open == std::string::npos || close == open)
                throw Error(file.string(), number, "malformed #include (expected #include \"file\")");
            std::filesystem::path name = trimmed.substr(open + 1, close - open - 1);
            std::filesystem::path target = file.parent_path() / name;
            if (!std::filesystem::exists(target)) target = root / name;
            if (!std::filesystem::exists(target))
                throw Error(file.string(), number, "included file '" + name.string() + "' not found");
            target = std::filesystem::weakly_canonical(target);
            if (included.insert(target).second) expand(target, text, depth + 1);
            text += "#line " + std::to_string(number + 1) + " " + std::to_string(index) + "\n";
        }
    }
};

}  // namespace

LoadedShaderSource load_shader_source(const std::filesystem::path& root, const std::filesystem::path& file,
                                      GLenum stage, const std::vector<std::string>& defines) {
    Expander expander;
    expander.root = std::filesystem::weakly_canonical(root);
    expander.out.stage.stage = stage;
    std::string text = "#version 450 core\n";
    for (const auto& define : defines) text += "#define " + define + "\n";
    auto path = file.is_absolute() ? file : expander.root / file;
    path = std::filesystem::weakly_canonical(path);
    expander.included.insert(path);
    expander.expand(path, text, 0);
    expander.out.stage.source = std::move(text);
    return std::move(expander.out);
}

}  // namespace lucerna::gl
