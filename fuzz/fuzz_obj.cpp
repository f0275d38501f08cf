// libFuzzer target: any bytes as an OBJ file. lucerna::Error is the expected way to reject input; anything else
// (a crash, a sanitizer report, another exception escaping) is a bug. Each input is also parsed in up to 5 chunks
// (in turn: threads cost too much per input under ASan; one input in 16 uses 2 threads), which must give exactly the
// one-chunk result (mesh and messages), and strictly, which must fail exactly when the forgiving load has a warning.
// One input in 16 is repeated past 256 KiB (see below).
#include <cstddef>
#include <cstdint>
#include <string>

#include "assets/obj_loader.hpp"
#include "core/error.hpp"
#include "core/paths.hpp"

namespace {

// Everything a load gives, as text, for comparing two loads.
std::string outcome(const std::string& text, const std::filesystem::path& base, const lucerna::ObjLoadOptions& o) {
    try {
        const lucerna::MeshData mesh = lucerna::load_obj_from_string(text, "fuzz.obj", base, o);
        // Whatever loads must be consistent.
        for (std::uint32_t i : mesh.indices)
            if (i >= mesh.vertices.size()) __builtin_trap();
        std::uint32_t next = 0;  // sets are contiguous and cover every index
        for (const lucerna::MaterialSet& set : mesh.sets) {
            if (set.material >= mesh.materials.size() || set.first_index != next || set.index_count % 3)
                __builtin_trap();
            next += set.index_count;
        }
        if (next != mesh.indices.size()) __builtin_trap();
        std::string s = std::to_string(mesh.vertices.size()) + " " + std::to_string(mesh.indices.size()) + "\n";
        // The arrays byte for byte (cheaper than printing them, and exact).
        s.append(reinterpret_cast<const char*>(mesh.vertices.data()), mesh.vertices.size() * sizeof(lucerna::Vertex));
        s.append(reinterpret_cast<const char*>(mesh.indices.data()), mesh.indices.size() * sizeof(std::uint32_t));
        s.append(reinterpret_cast<const char*>(mesh.sets.data()), mesh.sets.size() * sizeof(lucerna::MaterialSet));
        for (const auto& d : mesh.diagnostics.items()) s += d.text() + "\n";
        if (o.strict && mesh.diagnostics.first_warning()) __builtin_trap();  // strict must have refused it
        return s;
    } catch (const lucerna::Error& e) {
        return std::string("error: ") + e.what();
    }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    // mtllib statements resolve against the fixtures, so seeds like cube.obj also exercise their MTL files.
    static const std::filesystem::path base = lucerna::assets_dir() / "obj_fixtures";
    std::string text(reinterpret_cast<const char*>(data), size);
    // Inputs stay under -max_len (64 KiB), but texts of 256 KiB and more take another path (the parser samples them to
    // reserve its arrays): one input in 16, chosen by its last byte, is repeated past that size. Its first byte stays
    // the text's first byte (a text starting with '\n' made the sampler read the byte before it).
    if (size > 0 && data[size - 1] % 16 == 3) {
        constexpr std::size_t kSampled = std::size_t(256) << 10;
        text.reserve((kSampled / size + 1) * size);
        while (text.size() < kSampled) text.append(reinterpret_cast<const char*>(data), size);
    }
    lucerna::ObjLoadOptions serial;
    serial.threads = 1;
    lucerna::ObjLoadOptions chunked;
    chunked.threads = size > 0 && data[0] % 16 == 0 ? 2 : 1;
    chunked.chunks = 5;
    chunked.min_chunk_bytes = 1;
    const std::string one = outcome(text, base, serial);
    if (outcome(text, base, chunked) != one) __builtin_trap();
    lucerna::ObjLoadOptions strict = serial;
    strict.strict = true;
    outcome(text, base, strict);
    return 0;
}
