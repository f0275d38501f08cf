// OBJ loading: our validating scan, our MTL parser, tinyobjloader for the geometry, our mesh building.
#include "assets/obj_loader.hpp"

#include <tiny_obj_loader.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>

#include "assets/mtl_parser.hpp"
#include "assets/obj_mesh_builder.hpp"
#include "assets/obj_scan.hpp"
#include "assets/text_scan.hpp"
#include "core/error.hpp"

namespace lucerna {

namespace {

// A read-only, seekable stream over memory, so load_obj_from_string does not copy the text.
class MemoryBuffer : public std::streambuf {
public:
    MemoryBuffer(const char* data, std::size_t size) {
        char* p = const_cast<char*>(data);  // never written: this buffer has no put area
        setg(p, p, p + size);
    }

protected:
    pos_type seekoff(off_type off, std::ios_base::seekdir dir, std::ios_base::openmode) override {
        const off_type base = dir == std::ios_base::beg   ? 0
                              : dir == std::ios_base::cur ? gptr() - eback()
                                                          : egptr() - eback();
        const off_type target = base + off;
        if (target < 0 || target > egptr() - eback()) return pos_type(off_type(-1));
        setg(eback(), eback() + target, egptr());
        return pos_type(target);
    }
    pos_type seekpos(pos_type pos, std::ios_base::openmode which) override {
        return seekoff(off_type(pos), std::ios_base::beg, which);
    }
};

// Materials of every mtllib, in tinyobjloader's material id order, and the names usemtl finds them by.
struct MaterialLibrary {
    std::vector<Material> materials;
    std::map<std::string, int> ids;  // first token of the name (what tinyobjloader's usemtl reads) -> index
};

std::string usemtl_key(const std::string& name) {
    std::string_view rest = name;
    return std::string(text::next_token(rest));
}

void load_mtl_file(const std::string& path, const std::string& obj_name, int mtllib_line, MaterialLibrary& lib,
                   Diagnostics& diag) {
    // Only regular files: an mtllib naming a device or a fifo (/dev/zero) must not hang or exhaust memory.
    std::error_code ec;
    const bool regular = std::filesystem::is_regular_file(path, ec);
    std::ifstream in;
    if (regular) in.open(path, std::ios::binary);
    if (!regular || !in) {
        const std::string why = !std::filesystem::exists(path, ec) ? "not found"
                                : !regular                         ? "not a regular file"
                                                                   : std::strerror(errno);
        diag.warn(
            obj_name, mtllib_line,
            "cannot open material file '" + path + "' (" + why + "); its materials fall back to the default material");
        return;
    }
    const std::filesystem::path base = std::filesystem::path(path).parent_path();
    for (Material& m : parse_mtl(in, path, base, diag)) {
        const std::string key = usemtl_key(m.name);
        auto [it, fresh] = lib.ids.emplace(key, int(lib.materials.size()));
        if (!fresh) {
            const Material& first = lib.materials[std::size_t(it->second)];
            diag.warn(m.file, m.line,
                      "material '" + m.name + "' is defined again; the first definition (" + first.file + ":" +
                          std::to_string(first.line) + ") is used");
            continue;
        }
        lib.materials.push_back(std::move(m));
    }
}

// Every mtllib statement may name several files; a name with spaces is tried whole first.
MaterialLibrary load_materials(const ObjScan& scan, const std::string& obj_name, const std::filesystem::path& base_dir,
                               Diagnostics& diag) {
    MaterialLibrary lib;
    std::vector<std::string> loaded;
    auto load = [&](const std::string& path, int line) {
        for (const auto& p : loaded)
            if (p == path) return;
        loaded.push_back(path);
        load_mtl_file(path, obj_name, line, lib, diag);
    };
    for (const ObjStatement& s : scan.mtllibs) {
        if (s.text.empty()) {
            diag.warn(obj_name, s.line, "mtllib without a file name ignored");
            continue;
        }
        const std::string whole = resolve_asset_path(s.text, base_dir);
        std::error_code ec;
        if (s.text.find_first_of(" \t") != std::string::npos && std::filesystem::is_regular_file(whole, ec)) {
            load(whole, s.line);
            continue;
        }
        std::string_view rest = s.text;
        for (std::string_view t = text::next_token(rest); !t.empty(); t = text::next_token(rest))
            load(resolve_asset_path(std::string(t), base_dir), s.line);
    }
    return lib;
}

void warn_unknown_materials(const ObjScan& scan, const MaterialLibrary& lib, const std::string& name,
                            Diagnostics& diag) {
    // tinyobjloader only knows the materials once it has read an mtllib line.
    const int first_mtllib = scan.mtllibs.empty() ? 0 : scan.mtllibs.front().line;
    for (const ObjStatement& u : scan.usemtls) {
        if (u.text.empty()) {
            diag.warn(name, u.line, "usemtl without a name: the default material is used");
        } else if (!lib.ids.count(u.text)) {
            diag.warn(name, u.line,
                      "usemtl " + text::printable(u.text) + ": no such material in the MTL files; " +
                          "the default material is used");
        } else if (first_mtllib == 0 || u.line < first_mtllib) {
            diag.warn(name, u.line,
                      "usemtl " + u.text + " comes before the first mtllib; the default material is used");
        }
    }
}

// Hands our materials to tinyobjloader by name, so its usemtl handling assigns our material ids.
class RegisterMaterials final : public tinyobj::MaterialReader {
public:
    explicit RegisterMaterials(const MaterialLibrary& lib) : lib_(lib) {}
    bool operator()(const std::string&, std::vector<tinyobj::material_t>* materials, std::map<std::string, int>* ids,
                    std::string*, std::string*) override {
        // The MTL files were read before; the first mtllib statement registers all their materials.
        if (done_ || !materials || !ids) return true;
        done_ = true;
        materials->resize(lib_.materials.size());
        for (const auto& [key, id] : lib_.ids) (*ids)[key] = id;
        return true;
    }

private:
    const MaterialLibrary& lib_;
    bool done_ = false;
};

int line_in(const std::string& message) {
    static const std::regex line_number(R"(line:? (\d+))");
    std::smatch m;
    if (!std::regex_search(message, m, line_number)) return 0;
    return text::line_int(std::strtol(m[1].str().c_str(), nullptr, 10));
}

std::string first_line(const std::string& s) {
    const auto end = s.find('\n');
    return end == std::string::npos ? s : s.substr(0, end);
}

[[noreturn]] void throw_tinyobj_error(const std::string& name, const std::string& err) {
    const int line = line_in(err);
    if (err.find("`l' line") != std::string::npos) throw Error(name, line, "l: invalid vertex index");
    if (err.find("`p' line") != std::string::npos) throw Error(name, line, "p: invalid vertex index");
    if (err.find("`f' line") != std::string::npos) throw Error(name, line, "f: invalid vertex index");
    if (err.find("`vw' line") != std::string::npos) throw Error(name, line, "vw: negative joint id");
    throw Error(name, line, "cannot parse: " + text::printable(first_line(err), 200));
}

// tinyobjloader's warnings that our scan and material handling already report (better, with lines) are dropped.
void keep_new_warnings(const std::string& warn, const std::string& name, Diagnostics& diag) {
    static const char* known[] = {"material [",
                                  "Degenerated face",
                                  "Face with invalid vertex index",
                                  "out of bounds",
                                  "Failed to load material",
                                  "Material file [",
                                  "Looks like empty filename",
                                  "Empty group name",
                                  "."};
    std::istringstream lines(warn);
    std::string line;
    while (std::getline(lines, line)) {
        if (text::trim(line).empty()) continue;
        bool dup = false;
        for (const char* k : known) dup |= line.rfind(k, 0) == 0;
        if (!dup) diag.warn(name, line_in(line), "tinyobjloader: " + text::printable(line, 200));
    }
}

MeshData load_stream(std::istream& in, const std::string& name, const std::filesystem::path& base_dir,
                     const ObjLoadOptions& options) {
    MeshData mesh;
    mesh.source = name;
    const ObjScan scan = scan_obj(in, name, mesh.diagnostics);
    if (scan.bytes == 0) throw Error(name, 0, "empty file");
    if (scan.faces == 0) {
        std::string why = "no faces";
        if (scan.lines_and_points)
            why += " (only lines/points, which are not rendered)";
        else if (scan.dropped_faces)
            why += " (every face has fewer than 3 vertices)";
        else if (scan.positions == 0)
            why += " (no vertices either: is this an OBJ file?)";
        throw Error(name, 0, why);
    }

    MaterialLibrary lib = load_materials(scan, name, base_dir, mesh.diagnostics);
    warn_unknown_materials(scan, lib, name, mesh.diagnostics);

    in.clear();
    in.seekg(0);
    if (!in) throw Error(name, 0, "cannot rewind the input for parsing");
    tinyobj::attrib_t attrib;
    std::vector<tinyobj::shape_t> shapes;
    std::vector<tinyobj::material_t> tiny_materials;
    RegisterMaterials reader(lib);
    std::string warn, err;
    const bool ok = tinyobj::LoadObj(&attrib, &shapes, &tiny_materials, &warn, &err, &in, &reader,
                                     /*triangulate=*/true, /*default_vcols_fallback=*/false);
    if (!ok) throw_tinyobj_error(name, err);
    keep_new_warnings(warn, name, mesh.diagnostics);

    build_mesh(attrib, shapes, std::move(lib.materials), scan, options, name, mesh);
    return mesh;
}

}  // namespace

MeshData load_obj(const std::filesystem::path& path, const ObjLoadOptions& options) {
    const std::string name = path.string();
    std::error_code ec;
    if (!std::filesystem::exists(path, ec)) throw Error(name, 0, "file not found");
    if (std::filesystem::is_directory(path, ec)) throw Error(name, 0, "is a folder, not an OBJ file");
    // The file is read twice (scan, then tinyobjloader): it must be a regular file, not a pipe or a device.
    if (!std::filesystem::is_regular_file(path, ec)) throw Error(name, 0, "is not a regular file");
    std::ifstream in(path, std::ios::binary);
    if (!in) throw Error(name, 0, std::string("cannot open: ") + std::strerror(errno));
    return load_stream(in, name, path.parent_path(), options);
}

MeshData load_obj_from_string(const std::string& obj_text, const std::string& name,
                              const std::filesystem::path& base_dir, const ObjLoadOptions& options) {
    MemoryBuffer buffer(obj_text.data(), obj_text.size());
    std::istream in(&buffer);
    return load_stream(in, name, base_dir, options);
}

}  // namespace lucerna
