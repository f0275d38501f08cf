// EXT_meshopt_compression (what `gltfpack -c` writes): buffer views whose bytes are meshoptimizer-encoded in another
// buffer. Each is decoded (Debian's libmeshoptimizer, its decoders and filters) into a buffer of its own and the view
// pointed at it, before anything reads accessors; the file's fallback buffer (no data) is then never read. Every
// parameter is checked first: the decoders assert on a wrong stride or count rather than report it.
#include <meshoptimizer.h>

#include <algorithm>
#include <string>
#include <vector>

#include "assets/gltf_internal.hpp"
#include "assets/tinygltf_config.hpp"
#include "core/error.hpp"

namespace lucerna::gltf {

namespace {

// Upper bound of a decoded view (a corrupt count must not allocate gigabytes).
constexpr std::size_t kMaxDecodedBytes = std::size_t(1) << 30;

std::size_t number(const tinygltf::Value& ext, const char* key, std::size_t fallback, const std::string& file,
                   const std::string& where) {
    if (!ext.Has(key)) return fallback;
    const tinygltf::Value& v = ext.Get(key);
    const double d = v.IsNumber() ? v.GetNumberAsDouble() : -1.0;
    if (!(d >= 0.0 && d <= double(kMaxDecodedBytes)) || d != double(std::size_t(d)))
        throw Error(file, 0, where + "/" + key + ": expected a non-negative integer");
    return std::size_t(d);
}

std::string text(const tinygltf::Value& ext, const char* key, const char* fallback) {
    return ext.Has(key) && ext.Get(key).IsString() ? ext.Get(key).Get<std::string>() : std::string(fallback);
}

}  // namespace

void decode_meshopt(tinygltf::Model& model, const std::string& file) {
    for (std::size_t i = 0; i < model.bufferViews.size(); ++i) {
        tinygltf::BufferView& view = model.bufferViews[i];
        const auto it = view.extensions.find("EXT_meshopt_compression");
        if (it == view.extensions.end()) continue;
        const tinygltf::Value& ext = it->second;
        const std::string where = "/bufferViews/" + std::to_string(i) + "/extensions/EXT_meshopt_compression";
        auto fail = [&](const std::string& what) { throw Error(file, 0, where + ": " + what); };
        if (!ext.IsObject()) fail("expected an object");
        const std::size_t buffer = number(ext, "buffer", std::size_t(-1), file, where);
        const std::size_t offset = number(ext, "byteOffset", 0, file, where);
        const std::size_t length = number(ext, "byteLength", 0, file, where);
        const std::size_t stride = number(ext, "byteStride", 0, file, where);
        const std::size_t count = number(ext, "count", 0, file, where);
        const std::string mode = text(ext, "mode", ""), filter = text(ext, "filter", "NONE");
        if (buffer >= model.buffers.size()) fail("buffer " + std::to_string(buffer) + " does not exist");
        const std::vector<unsigned char>& source = model.buffers[buffer].data;
        if (offset > source.size() || length > source.size() - offset) fail("the compressed bytes lie outside buffer");
        if (count == 0 || stride == 0 || count > kMaxDecodedBytes / stride)
            fail("count " + std::to_string(count) + " x byteStride " + std::to_string(stride) +
                 " is empty or too large");
        // Neither codec packs more than a few dozen bytes into one (all-zero vertex groups cost 2 bits per 16
        // bytes): a claim far beyond that is a corrupt header, refused before it allocates.
        if (count * stride > std::max<std::size_t>(std::size_t(1) << 20, length * 1024))
            fail("count " + std::to_string(count) + " x byteStride " + std::to_string(stride) + " cannot come from " +
                 std::to_string(length) + " compressed bytes");
        std::vector<unsigned char> decoded(count * stride);
        int rc = -1;
        if (mode == "ATTRIBUTES") {
            if (stride % 4 != 0 || stride > 256)
                fail("ATTRIBUTES need a byteStride that is a multiple of 4, at most 256");
            rc = meshopt_decodeVertexBuffer(decoded.data(), count, stride, source.data() + offset, length);
        } else if (mode == "TRIANGLES" || mode == "INDICES") {
            if (stride != 2 && stride != 4) fail(mode + " need a byteStride of 2 or 4");
            if (mode == "TRIANGLES" && count % 3 != 0) fail("TRIANGLES need a count that is a multiple of 3");
            rc = mode == "TRIANGLES"
                     ? meshopt_decodeIndexBuffer(decoded.data(), count, stride, source.data() + offset, length)
                     : meshopt_decodeIndexSequence(decoded.data(), count, stride, source.data() + offset, length);
        } else {
            fail("unknown mode '" + mode + "' (expected ATTRIBUTES, TRIANGLES or INDICES)");
        }
        if (rc != 0) fail("the compressed data is corrupt (meshoptimizer error " + std::to_string(rc) + ")");
        if (filter == "OCTAHEDRAL") {
            if (mode != "ATTRIBUTES" || (stride != 4 && stride != 8))
                fail("OCTAHEDRAL needs ATTRIBUTES of stride 4 or 8");
            meshopt_decodeFilterOct(decoded.data(), count, stride);
        } else if (filter == "QUATERNION") {
            if (mode != "ATTRIBUTES" || stride != 8) fail("QUATERNION needs ATTRIBUTES of stride 8");
            meshopt_decodeFilterQuat(decoded.data(), count, stride);
        } else if (filter == "EXPONENTIAL") {
            if (mode != "ATTRIBUTES") fail("EXPONENTIAL needs ATTRIBUTES");
            meshopt_decodeFilterExp(decoded.data(), count, stride);
        } else if (filter != "NONE") {
            fail("unknown filter '" + filter + "'");
        }
        if (view.byteLength > decoded.size())
            fail("the view's byteLength " + std::to_string(view.byteLength) + " is more than the " +
                 std::to_string(decoded.size()) + " decoded bytes");
        tinygltf::Buffer out;
        out.data = std::move(decoded);
        model.buffers.push_back(std::move(out));
        view.buffer = int(model.buffers.size() - 1);
        view.byteOffset = 0;
    }
}

}  // namespace lucerna::gltf
