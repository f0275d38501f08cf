#include "assets/gltf_accessor.hpp"

#include <algorithm>
#include <cstring>

#include "assets/tinygltf_config.hpp"
#include "core/error.hpp"

namespace lucerna::gltf {

namespace {

int component_size(int type) {
    switch (type) {
        case TINYGLTF_COMPONENT_TYPE_BYTE:
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
            return 1;
        case TINYGLTF_COMPONENT_TYPE_SHORT:
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT:
            return 2;
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
        case TINYGLTF_COMPONENT_TYPE_FLOAT:
            return 4;
        default:
            return 0;
    }
}

const char* component_name(int type) {
    switch (type) {
        case TINYGLTF_COMPONENT_TYPE_BYTE:
            return "BYTE";
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
            return "UNSIGNED_BYTE";
        case TINYGLTF_COMPONENT_TYPE_SHORT:
            return "SHORT";
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT:
            return "UNSIGNED_SHORT";
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
            return "UNSIGNED_INT";
        case TINYGLTF_COMPONENT_TYPE_FLOAT:
            return "FLOAT";
        default:
            return "unknown component type";
    }
}

int type_components(int type) {
    switch (type) {
        case TINYGLTF_TYPE_SCALAR:
            return 1;
        case TINYGLTF_TYPE_VEC2:
            return 2;
        case TINYGLTF_TYPE_VEC3:
            return 3;
        case TINYGLTF_TYPE_VEC4:
        case TINYGLTF_TYPE_MAT2:
            return 4;
        case TINYGLTF_TYPE_MAT3:
            return 9;
        case TINYGLTF_TYPE_MAT4:
            return 16;
        default:
            return 0;
    }
}

const char* type_name(int type) {
    switch (type) {
        case TINYGLTF_TYPE_SCALAR:
            return "SCALAR";
        case TINYGLTF_TYPE_VEC2:
            return "VEC2";
        case TINYGLTF_TYPE_VEC3:
            return "VEC3";
        case TINYGLTF_TYPE_VEC4:
            return "VEC4";
        case TINYGLTF_TYPE_MAT2:
            return "MAT2";
        case TINYGLTF_TYPE_MAT3:
            return "MAT3";
        case TINYGLTF_TYPE_MAT4:
            return "MAT4";
        default:
            return "unknown type";
    }
}

// One component, as a float; normalized integers per the glTF spec (signed: max(c / MAX, -1)).
float component(const std::uint8_t* p, int type, bool normalized) {
    switch (type) {
        case TINYGLTF_COMPONENT_TYPE_BYTE: {
            const auto v = std::int8_t(*p);
            return normalized ? std::max(float(v) / 127.0f, -1.0f) : float(v);
        }
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
            return normalized ? float(*p) / 255.0f : float(*p);
        case TINYGLTF_COMPONENT_TYPE_SHORT: {
            std::int16_t v;
            std::memcpy(&v, p, 2);
            return normalized ? std::max(float(v) / 32767.0f, -1.0f) : float(v);
        }
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
            std::uint16_t v;
            std::memcpy(&v, p, 2);
            return normalized ? float(v) / 65535.0f : float(v);
        }
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: {
            std::uint32_t v;
            std::memcpy(&v, p, 4);
            return normalized ? float(double(v) / 4294967295.0) : float(v);
        }
        default: {
            float v;
            std::memcpy(&v, p, 4);
            return v;
        }
    }
}

std::uint32_t unsigned_component(const std::uint8_t* p, int type) {
    switch (type) {
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
            return *p;
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
            std::uint16_t v;
            std::memcpy(&v, p, 2);
            return v;
        }
        default: {
            std::uint32_t v;
            std::memcpy(&v, p, 4);
            return v;
        }
    }
}

struct Fail {
    const std::string& file;
    std::string where;
    [[noreturn]] void operator()(const std::string& message) const { throw Error(file, 0, where + ": " + message); }
};

// A checked byte range of a buffer view: `count` elements of `element_size` bytes, `stride` apart, from `offset`.
struct Span {
    const std::uint8_t* data = nullptr;
    std::size_t stride = 0;
};

Span view_span(const tinygltf::Model& model, int view_index, std::size_t offset, std::size_t count,
               std::size_t element_size, std::size_t alignment, bool allow_stride, const Fail& fail) {
    if (view_index < 0 || std::size_t(view_index) >= model.bufferViews.size())
        fail("bufferView " + std::to_string(view_index) + " does not exist (" +
             std::to_string(model.bufferViews.size()) + " buffer views)");
    const tinygltf::BufferView& view = model.bufferViews[std::size_t(view_index)];
    const std::string view_path = "/bufferViews/" + std::to_string(view_index);
    if (view.buffer < 0 || std::size_t(view.buffer) >= model.buffers.size())
        fail(view_path + ": buffer " + std::to_string(view.buffer) + " does not exist");
    const std::vector<unsigned char>& buffer = model.buffers[std::size_t(view.buffer)].data;
    if (view.byteOffset > buffer.size() || view.byteLength > buffer.size() - view.byteOffset)
        fail(view_path + ": bytes [" + std::to_string(view.byteOffset) + ", " +
             std::to_string(view.byteOffset + view.byteLength) + ") past the end of buffer " +
             std::to_string(view.buffer) + " (" + std::to_string(buffer.size()) + " bytes)");
    std::size_t stride = element_size;
    if (view.byteStride != 0) {
        if (!allow_stride) fail(view_path + ": byteStride is not allowed here");
        if (view.byteStride < element_size)
            fail(view_path + ": byteStride " + std::to_string(view.byteStride) + " is smaller than an element (" +
                 std::to_string(element_size) + " bytes)");
        stride = view.byteStride;
    }
    if (alignment > 1 && ((view.byteOffset + offset) % alignment != 0 || stride % alignment != 0))
        fail("data not aligned to its component size (" + std::to_string(alignment) + " bytes)");
    if (count > 0) {
        // Last element's end, computed without overflow (count and stride are bounded).
        const unsigned long long end =
            (unsigned long long)offset + (unsigned long long)(count - 1) * stride + element_size;
        if (end > view.byteLength)
            fail(std::to_string(count) + " elements need " + std::to_string(end) + " bytes but " + view_path + " has " +
                 std::to_string(view.byteLength));
    }
    return {buffer.data() + view.byteOffset + offset, stride};
}

const tinygltf::Accessor& get_accessor(const tinygltf::Model& model, int index, const Fail& fail) {
    if (index < 0 || std::size_t(index) >= model.accessors.size())
        fail("accessor " + std::to_string(index) + " does not exist (" + std::to_string(model.accessors.size()) +
             " accessors)");
    const tinygltf::Accessor& a = model.accessors[std::size_t(index)];
    if (a.count > kMaxAccessorCount)
        fail("accessor " + std::to_string(index) + " count " + std::to_string(a.count) + " is too large (limit " +
             std::to_string(kMaxAccessorCount) + ")");
    return a;
}

template <typename T>
bool contains(const std::vector<T>& v, T x) {
    return std::find(v.begin(), v.end(), x) != v.end();
}

// Applies an accessor's sparse substitution to `out` (count elements of `components` floats).
void apply_sparse(const tinygltf::Model& model, const tinygltf::Accessor& a, int components, std::vector<float>& out,
                  const Fail& fail) {
    const auto& sp = a.sparse;
    if (sp.count <= 0 || std::size_t(sp.count) > a.count)
        fail("sparse count " + std::to_string(sp.count) + " out of range (accessor count " + std::to_string(a.count) +
             ")");
    const int index_type = sp.indices.componentType;
    if (index_type != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE && index_type != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
        index_type != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT)
        fail(std::string("sparse indices have component type ") + component_name(index_type) +
             " (needs an unsigned integer type)");
    if (sp.indices.byteOffset < 0 || sp.values.byteOffset < 0) fail("negative sparse byteOffset");
    const std::size_t isize = std::size_t(component_size(index_type));
    const std::size_t csize = std::size_t(component_size(a.componentType));
    const Span idx = view_span(model, sp.indices.bufferView, std::size_t(sp.indices.byteOffset), std::size_t(sp.count),
                               isize, isize, false, fail);
    const Span val = view_span(model, sp.values.bufferView, std::size_t(sp.values.byteOffset), std::size_t(sp.count),
                               csize * std::size_t(components), csize, false, fail);
    for (std::size_t i = 0; i < std::size_t(sp.count); ++i) {
        const std::uint32_t target = unsigned_component(idx.data + i * idx.stride, index_type);
        if (target >= a.count)
            fail("sparse index " + std::to_string(target) + " past the accessor count " + std::to_string(a.count));
        for (int c = 0; c < components; ++c)
            out[std::size_t(target) * std::size_t(components) + std::size_t(c)] =
                component(val.data + i * val.stride + std::size_t(c) * csize, a.componentType, a.normalized);
    }
}

}  // namespace

std::size_t accessor_count(const tinygltf::Model& model, int index, const std::string& file, const std::string& where) {
    return get_accessor(model, index, Fail{file, where}).count;
}

std::vector<float> read_floats(const tinygltf::Model& model, int index, const AccessorRequest& request,
                               const std::string& file, const std::string& where, int& components) {
    const Fail fail{file, where + " (accessor " + std::to_string(index) + ")"};
    const tinygltf::Accessor& a = get_accessor(model, index, Fail{file, where});
    if (!contains(request.types, a.type)) fail(std::string(request.what) + " has type " + type_name(a.type));
    if (!contains(request.component_types, a.componentType))
        fail(std::string(request.what) + " has component type " + component_name(a.componentType));
    if (request.integers_must_be_normalized && a.componentType != TINYGLTF_COMPONENT_TYPE_FLOAT && !a.normalized)
        fail(std::string(request.what) + " uses " + component_name(a.componentType) + " without normalized: true");
    components = type_components(a.type);
    const std::size_t csize = std::size_t(component_size(a.componentType));
    // Data-backed counts are bounded by the buffer's size (checked below); an accessor without a bufferView (zeros,
    // or sparse) is not, so it gets a tighter limit before anything is allocated.
    if (a.bufferView < 0 && a.count > kMaxUnbackedCount)
        fail("accessor without bufferView has count " + std::to_string(a.count) + " (limit " +
             std::to_string(kMaxUnbackedCount) + ")");
    std::vector<float> out(a.count * std::size_t(components), 0.0f);
    if (a.bufferView >= 0) {
        const Span span =
            view_span(model, a.bufferView, a.byteOffset, a.count, csize * std::size_t(components), csize, true, fail);
        for (std::size_t i = 0; i < a.count; ++i) {
            const std::uint8_t* p = span.data + i * span.stride;
            for (int c = 0; c < components; ++c)
                out[i * std::size_t(components) + std::size_t(c)] =
                    component(p + std::size_t(c) * csize, a.componentType, a.normalized);
        }
    }  // else: all zeros unless sparse (glTF: "When undefined, the accessor MUST be initialized with zeros")
    if (a.sparse.isSparse) apply_sparse(model, a, components, out, fail);
    return out;
}

std::vector<std::uint32_t> read_indices(const tinygltf::Model& model, int index, const std::string& file,
                                        const std::string& where) {
    const Fail fail{file, where + " (accessor " + std::to_string(index) + ")"};
    const tinygltf::Accessor& a = get_accessor(model, index, Fail{file, where});
    if (a.type != TINYGLTF_TYPE_SCALAR) fail(std::string("indices have type ") + type_name(a.type) + " (needs SCALAR)");
    const int ct = a.componentType;
    if (ct != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE && ct != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
        ct != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT)
        fail(std::string("indices have component type ") + component_name(ct) +
             " (needs UNSIGNED_BYTE, UNSIGNED_SHORT or UNSIGNED_INT)");
    if (a.sparse.isSparse) fail("sparse index accessors are not supported");
    if (a.bufferView < 0) fail("indices have no bufferView");
    const std::size_t csize = std::size_t(component_size(ct));
    const Span span = view_span(model, a.bufferView, a.byteOffset, a.count, csize, csize, true, fail);
    std::vector<std::uint32_t> out(a.count);
    for (std::size_t i = 0; i < a.count; ++i) out[i] = unsigned_component(span.data + i * span.stride, ct);
    return out;
}

}  // namespace lucerna::gltf
