#pragma once
// An OpenGL 4.5 core context with no window, through EGL: a hardware EGL device when there is one (a real GPU),
// else Mesa's surfaceless platform (llvmpipe). All rendering goes to framebuffer objects.
#include <string>

namespace lucerna::gl {

struct ContextOptions {
    bool debug = false;  // debug context + debug-output callback
    bool echo_debug = false;
};

class HeadlessContext {
public:
    explicit HeadlessContext(const ContextOptions& options = {});
    ~HeadlessContext();
    HeadlessContext(const HeadlessContext&) = delete;
    HeadlessContext& operator=(const HeadlessContext&) = delete;

    // "renderer (version)" as the driver reports it, e.g. "llvmpipe (LLVM 15.0.6, 256 bits) (4.5 (Core Profile)
    // Mesa 22.3.6)".
    std::string description() const;
    const std::string& platform() const { return platform_; }  // "device" or "surfaceless"

private:
    void* display_ = nullptr;
    void* context_ = nullptr;
    std::string platform_;
};

// GL_RENDERER and GL_VERSION of the current context.
std::string renderer_string();
std::string version_string();

}  // namespace lucerna::gl
