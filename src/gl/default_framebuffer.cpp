#include "gl/default_framebuffer.hpp"

namespace lucerna::gl {

void present_to_default_framebuffer(const Framebuffer& source, int width, int height) {
    glDisable(GL_FRAMEBUFFER_SRGB);  // the renderer turns it on for its own target; here it would re-encode
    glDisable(GL_SCISSOR_TEST);      // scissoring clips blits too
    glBlitNamedFramebuffer(source.id(), 0, 0, 0, width, height, 0, 0, width, height, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glViewport(0, 0, width, height);
}

Image read_default_framebuffer(int width, int height) {
    Image image(width, height, 4);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
    glReadBuffer(GL_BACK);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, image.pixels.data());
    // A window without alpha bits reads back as opaque anyway; one with them may hold blending leftovers.
    for (std::size_t i = 3; i < image.pixels.size(); i += 4) image.pixels[i] = 255;
    return image;
}

}  // namespace lucerna::gl
