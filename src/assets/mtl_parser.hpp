#pragma once
// Our own MTL reader: tinyobjloader's MTL support drops the line numbers and the position of options written after
// the file name, and cannot tell a normal map from a height map; the statement set is small enough to read ourselves.
#include <filesystem>
#include <istream>
#include <string>
#include <vector>

#include "assets/material.hpp"
#include "core/diagnostics.hpp"

namespace lucerna {

// Parses MTL text. `file` names it in messages; texture paths are resolved against `base_dir`.
// Malformed numbers throw lucerna::Error("file:line: ..."); unknown statements are warned about.
std::vector<Material> parse_mtl(std::istream& in, const std::string& file, const std::filesystem::path& base_dir,
                                Diagnostics& diagnostics);

// Parses one texture statement's arguments ("-s 2 2 1 bricks.tga -bm 0.5"), options before or after the file name.
TextureMap parse_texture_statement(const std::string& args, const std::string& file, int line,
                                   const std::filesystem::path& base_dir);
// Same, and warns about options it does not know (they are skipped) instead of staying silent.
TextureMap parse_texture_statement(const std::string& args, const std::string& file, int line,
                                   const std::filesystem::path& base_dir, Diagnostics& diagnostics);

// Resolves a file name written in an OBJ/MTL file (backslashes allowed) against the folder of that file.
std::string resolve_asset_path(const std::string& name, const std::filesystem::path& base_dir);

}  // namespace lucerna
