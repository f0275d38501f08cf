#pragma once
// Texture views: a second name for an existing texture's storage, with its own format and swizzle (no copy).
#include "gl/handle.hpp"
#include "gl/texture.hpp"

namespace lucerna::gl {

using TextureView = Handle<detail::delete_texture>;

// An RGBA8 view of an RGBA8 or SRGB8_ALPHA8 texture with alpha read as 1: the stored bytes, opaque (UI thumbnails:
// ImGui draws without sRGB encoding, and cut-out alpha would fade the thumbnail into the panel). Returns an empty
// view for other formats.
TextureView make_opaque_rgba8_view(const Texture& texture);

}  // namespace lucerna::gl
