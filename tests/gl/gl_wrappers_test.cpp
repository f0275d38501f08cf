// The RAII wrappers own exactly one GL object each: moving transfers it, destruction deletes it once.
#include <gtest/gtest.h>

#include "core/error.hpp"
#include "gl/buffer.hpp"
#include "gl/framebuffer.hpp"
#include "gl/texture.hpp"
#include "support/gl_fixture.hpp"

namespace lucerna::test {
namespace {

class GlWrappers : public GlTest {};

TEST_F(GlWrappers, BufferMoveTransfersOwnershipAndDestructionDeletes) {
    GLuint id = 0;
    {
        gl::Buffer a(64, nullptr, GL_DYNAMIC_STORAGE_BIT, "test buffer");
        id = a.id();
        ASSERT_TRUE(glIsBuffer(id));
        gl::Buffer b = std::move(a);
        EXPECT_EQ(b.id(), id);
        EXPECT_EQ(a.id(), 0u);  // NOLINT(bugprone-use-after-move): the moved-from state is the point
        EXPECT_TRUE(glIsBuffer(id));
        const float data[4] = {1, 2, 3, 4};
        b.update(0, sizeof(data), data);
    }
    EXPECT_FALSE(glIsBuffer(id));
}

TEST_F(GlWrappers, MoveAssignmentDeletesTheOldObject) {
    gl::Texture a(gl::TextureDesc{.width = 4, .height = 4});
    gl::Texture b(gl::TextureDesc{.width = 8, .height = 8});
    const GLuint old = a.id(), kept = b.id();
    a = std::move(b);
    EXPECT_FALSE(glIsTexture(old));
    EXPECT_EQ(a.id(), kept);
    EXPECT_EQ(a.width(), 8);
}

TEST_F(GlWrappers, TextureMipLevelsAndUpload) {
    EXPECT_EQ(gl::Texture::full_mip_levels(1024, 512), 11);
    EXPECT_EQ(gl::Texture::full_mip_levels(1, 1), 1);
    gl::Texture t(gl::TextureDesc{.width = 16,
                                  .height = 8,
                                  .internal_format = GL_SRGB8_ALPHA8,
                                  .levels = 0,
                                  .min_filter = GL_LINEAR_MIPMAP_LINEAR,
                                  .anisotropy = 8.0f});
    Image image(16, 8, 4);
    t.upload(image);
    GLint levels = 0;
    glGetTextureParameteriv(t.id(), GL_TEXTURE_IMMUTABLE_LEVELS, &levels);
    EXPECT_EQ(levels, 5);
    EXPECT_THROW(t.upload(Image(4, 4, 4)), Error);  // wrong size: a clear error, not a GL error
}

TEST_F(GlWrappers, FramebufferReadsBackWhatWasCleared) {
    gl::Framebuffer fb = gl::Framebuffer::create("test fb");
    fb.add_color(4, 2, GL_RGBA8);
    fb.set_depth(4, 2);
    fb.finish();
    const float c[4] = {1.0f, 0.5f, 0.0f, 1.0f};
    glClearNamedFramebufferfv(fb.id(), GL_COLOR, 0, c);
    const Image image = fb.read_rgba8(0, 4, 2);
    EXPECT_EQ(image.at(3, 1)[0], 255);
    EXPECT_EQ(image.at(3, 1)[1], 128);
    EXPECT_EQ(image.at(0, 0)[2], 0);
}

}  // namespace
}  // namespace lucerna::test
