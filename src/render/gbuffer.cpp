#include "render/gbuffer.hpp"

namespace lucerna {

void GBuffer::resize(int width, int height, const gl::Texture& depth) {
    if (width == width_ && height == height_ && depth.id() == depth_id_) return;
    width_ = width;
    height_ = height;
    depth_id_ = depth.id();
    geometry_ = gl::Framebuffer::create("g-buffer");
    geometry_.add_color(width, height, kAlbedoFormat, "g-buffer albedo + shininess hi");
    geometry_.add_color(width, height, kSpecularFormat, "g-buffer specular + shininess lo");
    geometry_.add_color(width, height, kNormalFormat, "g-buffer octahedral normal");
    geometry_.attach_depth(depth);
    geometry_.finish();
    lights_ = gl::Framebuffer::create("light accumulation");
    lights_.add_color(width, height, GL_RGBA32F, "light accumulation");
    lights_.attach_depth(depth);
    lights_.finish();
}

void GBuffer::bind_textures(unsigned first_unit, const gl::Texture& depth) const {
    for (int i = 0; i < geometry_.color_count(); ++i)
        glBindTextureUnit(first_unit + unsigned(i), geometry_.color(i).id());
    glBindTextureUnit(first_unit + unsigned(geometry_.color_count()), depth.id());
}

}  // namespace lucerna
