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

// How Ka/Kd/Ks values are read: linear (as Blender reads and writes them) or sRGB-encoded (as three.js's MTLLoader
// reads them; converted to linear on reading).
enum class MtlColors { Linear, Srgb };
const char* to_string(MtlColors colors);  // "linear" / "srgb"

struct MtlOptions {
    bool strict = false;  // the first warning (not info) is thrown as a lucerna::Error with the same message
    MtlColors colors = MtlColors::Linear;
};

// The name given to a material whose `newmtl` has none (a `usemtl` without a name finds it).
inline constexpr const char* kUnnamedMaterial = "(unnamed)";

// Parses MTL text. `file` names it in messages; texture paths are resolved against `base_dir`.
// Problems are warnings with file:line and the statement is skipped (malformed numbers, missing values, bad texture
// options) or given a default (`newmtl` without a name); unknown statements are warned about once per keyword.
// `d` wins over `Tr` in either order; `Ns 0` with a non-zero `Ks` is an info-level note.
std::vector<Material> parse_mtl(std::istream& in, const std::string& file, const std::filesystem::path& base_dir,
                                Diagnostics& diagnostics, const MtlOptions& options = {});

// Parses one texture statement's arguments ("-s 2 2 1 bricks.tga -bm 0.5"), options before or after the file name.
TextureMap parse_texture_statement(const std::string& args, const std::string& file, int line,
                                   const std::filesystem::path& base_dir);
// Same, and warns about options it does not know (they are skipped) instead of staying silent.
TextureMap parse_texture_statement(const std::string& args, const std::string& file, int line,
                                   const std::filesystem::path& base_dir, Diagnostics& diagnostics);

// Resolves a file name written in an OBJ/MTL file (backslashes allowed) against the folder of that file.
std::string resolve_asset_path(const std::string& name, const std::filesystem::path& base_dir);
// resolve_asset_path, but a path that does not exist while a file of the same name is in base_dir (paths written on
// the machine a file was exported on, such as C:/Users/me/models/wood.png or /home/me/scene.mtl) gives that file,
// with a warning at file:line (the statement naming it) that says which file is used instead.
std::string find_asset(const std::string& name, const std::filesystem::path& base_dir, const std::string& file,
                       int line, Diagnostics& diagnostics);

}  // namespace lucerna
