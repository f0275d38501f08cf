#pragma once
#include "gl/handle.hpp"

namespace lucerna::gl {

// Waits until every command issued so far has finished (wall-clock timing, screenshots, a clean exit).
inline void finish() {
    glFinish();
}

}  // namespace lucerna::gl
