#include "render/frame_memory.hpp"

#include <algorithm>

#include "render/gbuffer.hpp"
#include "render/render_target.hpp"

namespace lucerna {

std::size_t bytes_per_texel(GLenum format) {
    switch (format) {
        case GL_RGBA32F:
            return 16;
        case GL_RGBA16F:
        case GL_DEPTH32F_STENCIL8:  // 32-bit depth and 8-bit stencil, padded to 8 bytes as drivers store it
            return 8;
        case GL_R8:
            return 1;
        default:
            return 4;  // SRGB8_ALPHA8, RGBA8, RG16, DEPTH_COMPONENT32F
    }
}

std::size_t texture_bytes(const gl::Texture& texture) {
    if (!texture) return 0;
    return std::size_t(texture.width()) * std::size_t(texture.height()) * std::size_t(texture.samples()) *
           bytes_per_texel(texture.format());
}

FrameMemory measure_frame_memory(const FramePlan& plan, const RenderTarget& target, const GBuffer& gbuffer,
                                 std::size_t light_list_bytes, std::size_t shadow_map_bytes) {
    auto used = [&](FrameResource r) {
        for (const PlannedPass& step : plan.steps)
            if (step.samples_resource(r) || step.reads_resource(r) ||
                std::find(step.writes.begin(), step.writes.end(), r) != step.writes.end())
                return true;
        return false;
    };
    const bool deferred = used(FrameResource::GBufferAlbedo);
    auto resource_bytes = [&](FrameResource r) -> std::size_t {
        switch (r) {
            case FrameResource::Color:
                return texture_bytes(target.draw_framebuffer().color(0));
            case FrameResource::Depth:
                return texture_bytes(target.scene_depth());
            case FrameResource::GBufferAlbedo:
                return deferred ? texture_bytes(gbuffer.geometry().color(0)) : 0;
            case FrameResource::GBufferSpecular:
                return deferred ? texture_bytes(gbuffer.geometry().color(1)) : 0;
            case FrameResource::GBufferNormal:
                return deferred ? texture_bytes(gbuffer.geometry().color(2)) : 0;
            case FrameResource::LightAccumulation:
                return texture_bytes(gbuffer.light_accumulation());
            case FrameResource::LightGrid:
                return light_list_bytes;
            case FrameResource::ShadowMap:
                return shadow_map_bytes;
            case FrameResource::Picture:
                return target.post_aa() ? texture_bytes(target.picture_color()) : 0;
            case FrameResource::Output:
                return texture_bytes(target.framebuffer().color(0));
            case FrameResource::Environment:
            case FrameResource::Vertices:
            case FrameResource::EdgeMask:  // the stencil, inside the depth-stencil texture
                return 0;
        }
        return 0;
    };
    FrameMemory m;
    m.color = texture_bytes(target.framebuffer().color(0)) + (target.msaa() ? texture_bytes(target.scene_color()) : 0);
    m.depth = texture_bytes(target.framebuffer().depth()) + (target.msaa() ? texture_bytes(target.scene_depth()) : 0);
    m.post = (target.hdr() ? texture_bytes(target.hdr_color()) : 0) +
             (target.post_aa() ? texture_bytes(target.picture_color()) : 0);
    m.gbuffer = resource_bytes(FrameResource::GBufferAlbedo) + resource_bytes(FrameResource::GBufferSpecular) +
                resource_bytes(FrameResource::GBufferNormal);
    m.light_accumulation =
        used(FrameResource::LightAccumulation)
            ? resource_bytes(FrameResource::LightAccumulation) +
                  (target.msaa() ? texture_bytes(gbuffer.light_accumulation_depth()) : 0)  // its own depth-stencil
            : 0;
    m.light_lists = used(FrameResource::LightGrid) ? light_list_bytes : 0;
    m.shadow_maps = used(FrameResource::ShadowMap) ? shadow_map_bytes : 0;
    for (const PlannedPass& step : plan.steps) {
        for (FrameResource r : step.writes) m.written += resource_bytes(r);
        for (FrameResource r : step.samples) m.read += resource_bytes(r);
        for (FrameResource r : step.reads)
            if (!step.samples_resource(r)) m.read += resource_bytes(r);
    }
    return m;
}

}  // namespace lucerna
