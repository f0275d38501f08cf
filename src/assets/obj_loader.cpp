// OBJ loading: the file mapped once, parsed in parallel chunks (obj_parse), merged in file order (obj_merge), its MTL
// files read (mtl_parser), the mesh built (obj_build); the strict option turns the first warning into the error.
#include "assets/obj_loader.hpp"

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <exception>
#include <fstream>
#include <sstream>
#include <thread>

#include "assets/mikktspace.hpp"
#include "assets/obj_build.hpp"
#include "assets/obj_merge.hpp"
#include "assets/obj_parse.hpp"
#include "assets/text_encoding.hpp"
#include "assets/text_scan.hpp"
#include "core/error.hpp"

namespace lucerna {

namespace {

void throw_if_strict(const Diagnostics& diag, const ObjLoadOptions& options) {
    if (!options.strict) return;
    if (const Diagnostic* w = diag.first_warning()) throw Error(w->file, w->line, w->message);
}

// Pages of a read-only file mapping that the parser has passed are dropped, so the mapped file does not add its
// whole size to the peak memory (the 83 MB grid: peak 105 MB instead of 169 MB, at no measurable cost in time).
struct PageRelease {
    const char* from;
};

void release_pages(const char* upto, void* arg) {
    auto* r = static_cast<PageRelease*>(arg);
    const auto page = std::uintptr_t(sysconf(_SC_PAGESIZE));
    const std::uintptr_t a = (std::uintptr_t(r->from) + page - 1) / page * page;
    const std::uintptr_t b = std::uintptr_t(upto) / page * page;
    if (b > a) madvise(reinterpret_cast<void*>(a), b - a, MADV_DONTNEED);
    if (b > std::uintptr_t(r->from)) r->from = reinterpret_cast<const char*>(b);
}

int thread_count(int requested) {
    return requested > 0 ? requested : int(std::max(1u, std::thread::hardware_concurrency()));
}

std::vector<obj::Chunk> parse_parallel(const char* text, std::size_t size, const ObjLoadOptions& options, bool mapped) {
    // Below min_chunk_bytes per chunk a thread costs more than it saves.
    const auto threads = std::size_t(thread_count(options.threads));
    std::size_t parts = options.chunks > 0 ? std::size_t(options.chunks) : threads;
    parts = std::max<std::size_t>(1, std::min(parts, size / std::max<std::size_t>(1, options.min_chunk_bytes)));
    const std::vector<std::size_t> bounds = obj::chunk_bounds(text, size, parts);
    std::vector<obj::Chunk> chunks(bounds.size() - 1);
    std::vector<std::exception_ptr> errors(chunks.size());
    const std::size_t workers = std::min(threads, chunks.size());
    auto work = [&](std::size_t worker) {
        for (std::size_t i = worker; i < chunks.size(); i += workers) {
            try {
                PageRelease release{text + bounds[i]};
                obj::parse_chunk(text + bounds[i], bounds[i + 1] - bounds[i], chunks[i],
                                 mapped ? release_pages : nullptr, &release);
            } catch (...) {
                errors[i] = std::current_exception();
            }
        }
    };
    std::vector<std::thread> pool;
    for (std::size_t w = 1; w < workers; ++w) pool.emplace_back(work, w);
    work(0);
    for (auto& t : pool) t.join();
    for (auto& e : errors)
        if (e) std::rethrow_exception(e);
    return chunks;
}

std::string read_small_file(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

// A text as UTF-8: BOMs skipped, UTF-16 decoded into `storage`.
std::string_view as_utf8(std::string_view bytes, std::string& storage, const std::string& name, Diagnostics& diag) {
    const text::Encoding e = text::detect_encoding(bytes);
    switch (e) {
        case text::Encoding::Utf8:
            // NUL bytes in text are UTF-16 without a byte-order mark (or not text at all): say so, read on.
            if (std::memchr(bytes.data(), '\0', std::min<std::size_t>(bytes.size(), 4096)))
                diag.warn(name, 0,
                          "the file contains NUL bytes: UTF-16 without a byte-order mark or binary data is not "
                          "supported (read as UTF-8)");
            return bytes;
        case text::Encoding::Utf8Bom:
            return bytes.substr(3);
        case text::Encoding::Utf16Le:
        case text::Encoding::Utf16Be:
            storage = text::utf16_to_utf8(bytes.substr(2), e == text::Encoding::Utf16Be);
            diag.info(name, 0, std::string("decoded from ") + text::encoding_name(e));
            return storage;
    }
    return bytes;
}

void load_mtl_file(const std::string& path, const std::string& obj_name, int mtllib_line, obj::MaterialLibrary& lib,
                   const ObjLoadOptions& options, Diagnostics& diag) {
    // Only regular files: an mtllib naming a device or a fifo (/dev/zero) must not hang or exhaust memory.
    std::error_code ec;
    const bool regular = std::filesystem::is_regular_file(path, ec);
    std::ifstream probe;
    if (regular) probe.open(path, std::ios::binary);
    if (!regular || !probe) {
        const std::string why = !std::filesystem::exists(path, ec) ? "not found"
                                : !regular                         ? "not a regular file"
                                                                   : std::strerror(errno);
        diag.warn(
            obj_name, mtllib_line,
            "cannot open material file '" + path + "' (" + why + "); its materials fall back to the default material");
        return;
    }
    probe.close();
    std::string storage;
    const std::string bytes = read_small_file(path);
    std::istringstream in(std::string(as_utf8(bytes, storage, path, diag)));
    const std::filesystem::path base = std::filesystem::path(path).parent_path();
    MtlOptions mtl_options;
    mtl_options.colors = options.mtl_colors;
    for (Material& m : parse_mtl(in, path, base, diag, mtl_options)) {
        std::string_view rest = m.name;
        const std::string key(text::next_token(rest));  // usemtl reads one token
        auto [it, fresh] = lib.ids.emplace(key, int(lib.materials.size()));
        if (!fresh) {
            const Material& first = lib.materials[std::size_t(it->second)];
            diag.warn(m.file, m.line,
                      "material '" + m.name + "' is defined again; the first definition (" + first.file + ":" +
                          std::to_string(first.line) + ") is used");
            continue;
        }
        if (m.name == kUnnamedMaterial) lib.ids.emplace("", it->second);
        lib.materials.push_back(std::move(m));
    }
}

// An mtllib's file names: split at blanks, `\ ` is a blank inside a name (and `\\` a backslash).
std::vector<std::string> mtllib_names(const std::string& args) {
    std::vector<std::string> names;
    std::string current;
    for (std::size_t i = 0; i < args.size(); ++i) {
        const char c = args[i];
        if (c == '\\' && i + 1 < args.size() && (text::is_blank(args[i + 1]) || args[i + 1] == '\\')) {
            current += args[++i];
        } else if (text::is_blank(c)) {
            if (!current.empty()) names.push_back(std::move(current));
            current.clear();
        } else {
            current += c;
        }
    }
    if (!current.empty()) names.push_back(std::move(current));
    return names;
}

// Every mtllib statement (wherever it is in the file) may name several files; a name with spaces is tried whole.
obj::MaterialLibrary load_materials(const obj::Geometry& g, const std::string& obj_name,
                                    const std::filesystem::path& base_dir, const ObjLoadOptions& options,
                                    Diagnostics& diag) {
    obj::MaterialLibrary lib;
    std::vector<std::string> loaded;
    auto load = [&](const std::string& path, int line) {
        for (const auto& p : loaded)
            if (p == path) return;
        loaded.push_back(path);
        load_mtl_file(path, obj_name, line, lib, options, diag);
    };
    for (const obj::Statement& s : g.mtllibs) {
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
        for (const std::string& n : mtllib_names(s.text)) load(find_asset(n, base_dir, obj_name, s.line, diag), s.line);
    }
    return lib;
}

[[noreturn]] void throw_no_faces(const obj::Geometry& g, const std::string& name, const Diagnostics& diag) {
    // When faces were dropped for bad indices the first such warning says why: it becomes the error.
    for (const Diagnostic& d : diag.items())
        if (d.message.find("face dropped") != std::string::npos)
            throw Error(d.file, d.line, d.message + " (no faces left to draw)");
    std::string why = "no faces";
    if (g.lines_points)
        why += " (only lines/points, which are not rendered)";
    else if (g.dropped_faces)
        why += " (every face has fewer than 3 vertices)";
    else if (g.positions.empty())
        why += " (no vertices either: is this an OBJ file?)";
    throw Error(name, 0, why);
}

MeshData load_text(const char* data, std::size_t size, const std::string& name, const std::filesystem::path& base_dir,
                   const ObjLoadOptions& options, bool mapped) {
    MeshData mesh;
    mesh.source = name;
    if (size == 0) throw Error(name, 0, "empty file");
    std::string decoded;
    const std::string_view text = as_utf8(std::string_view(data, size), decoded, name, mesh.diagnostics);
    const bool still_mapped = mapped && text.data() >= data && text.data() < data + size;

    obj::Geometry g =
        obj::merge_chunks(parse_parallel(text.data(), text.size(), options, still_mapped), name, mesh.diagnostics);
    std::string().swap(decoded);
    throw_if_strict(mesh.diagnostics, options);
    if (g.faces == 0) throw_no_faces(g, name, mesh.diagnostics);

    obj::MaterialLibrary lib = load_materials(g, name, base_dir, options, mesh.diagnostics);
    throw_if_strict(mesh.diagnostics, options);
    try {
        const bool mikktspace = options.tangent_method == VertexTangents::MikkTSpace;
        obj::build_mesh(g, std::move(lib), options.compute_tangents && !mikktspace, thread_count(options.threads), name,
                        mesh);
        if (options.compute_tangents && mikktspace) compute_mikktspace_tangents(mesh);
    } catch (const Error&) {
        throw_if_strict(mesh.diagnostics, options);
        if (mesh.indices.empty()) throw_no_faces(g, name, mesh.diagnostics);
        throw;
    }
    throw_if_strict(mesh.diagnostics, options);
    return mesh;
}

// A read-only mapping of a whole file, unmapped on scope exit.
class MappedFile {
public:
    MappedFile(const std::string& name, int fd, std::size_t size) : size_(size) {
        if (size == 0) return;
        // Not MAP_POPULATE: faulting the page-cache pages in up front measured no faster (docs/performance.md,
        // "What each loader trick buys"); the parser drops the pages behind it (release_pages) for the peak memory.
        void* p = mmap(nullptr, size, PROT_READ, MAP_PRIVATE, fd, 0);
        if (p == MAP_FAILED) throw Error(name, 0, std::string("cannot map the file: ") + std::strerror(errno));
        data_ = static_cast<const char*>(p);
        madvise(p, size, MADV_SEQUENTIAL);
    }
    ~MappedFile() {
        if (data_) munmap(const_cast<char*>(data_), size_);
    }
    MappedFile(const MappedFile&) = delete;
    MappedFile& operator=(const MappedFile&) = delete;
    const char* data() const { return data_; }

private:
    const char* data_ = nullptr;
    std::size_t size_ = 0;
};

class FileDescriptor {
public:
    explicit FileDescriptor(int fd) : fd_(fd) {}
    ~FileDescriptor() {
        if (fd_ >= 0) close(fd_);
    }
    FileDescriptor(const FileDescriptor&) = delete;
    FileDescriptor& operator=(const FileDescriptor&) = delete;
    int get() const { return fd_; }

private:
    int fd_;
};

}  // namespace

MeshData load_obj(const std::filesystem::path& path, const ObjLoadOptions& options) {
    const std::string name = path.string();
    std::error_code ec;
    if (!std::filesystem::exists(path, ec)) throw Error(name, 0, "file not found");
    if (std::filesystem::is_directory(path, ec)) throw Error(name, 0, "is a folder, not an OBJ file");
    // Mapped whole: it must be a regular file, not a pipe or a device.
    if (!std::filesystem::is_regular_file(path, ec)) throw Error(name, 0, "is not a regular file");
    FileDescriptor fd(open(name.c_str(), O_RDONLY | O_CLOEXEC));
    if (fd.get() < 0) throw Error(name, 0, std::string("cannot open: ") + std::strerror(errno));
    struct stat st {};
    if (fstat(fd.get(), &st) != 0) throw Error(name, 0, std::string("cannot read: ") + std::strerror(errno));
    const auto size = std::size_t(st.st_size);
    MappedFile file(name, fd.get(), size);
    return load_text(file.data(), size, name, path.parent_path(), options, true);
}

MeshData load_obj_from_string(const std::string& obj_text, const std::string& name,
                              const std::filesystem::path& base_dir, const ObjLoadOptions& options) {
    return load_text(obj_text.data(), obj_text.size(), name, base_dir, options, false);
}

}  // namespace lucerna
