#include "gl/headless_context.hpp"

#include <epoxy/egl.h>
#include <epoxy/gl.h>

#include <cstdlib>
#include <cstring>
#include <vector>

#include "core/error.hpp"
#include "gl/debug.hpp"

namespace lucerna::gl {

namespace {

bool has_extension(const char* list, const char* name) {
    if (!list) return false;
    const std::size_t n = std::strlen(name);
    for (const char* p = list; (p = std::strstr(p, name)); p += n)
        if ((p == list || p[-1] == ' ') && (p[n] == ' ' || p[n] == '\0')) return true;
    return false;
}

// A hardware EGL device (skipping Mesa's software device), unless LUCERNA_EGL=surfaceless asks for llvmpipe.
EGLDisplay hardware_device_display() {
    const char* force = std::getenv("LUCERNA_EGL");
    if (force && std::strcmp(force, "surfaceless") == 0) return EGL_NO_DISPLAY;
    const char* client = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
    if (!has_extension(client, "EGL_EXT_device_enumeration") || !has_extension(client, "EGL_EXT_platform_device"))
        return EGL_NO_DISPLAY;
    EGLint count = 0;
    if (!eglQueryDevicesEXT(0, nullptr, &count) || count <= 0) return EGL_NO_DISPLAY;
    std::vector<EGLDeviceEXT> devices(static_cast<std::size_t>(count));
    eglQueryDevicesEXT(count, devices.data(), &count);
    for (EGLDeviceEXT device : devices) {
        const char* ext = eglQueryDeviceStringEXT(device, EGL_EXTENSIONS);
        if (has_extension(ext, "EGL_MESA_device_software")) continue;
        EGLDisplay display = eglGetPlatformDisplayEXT(EGL_PLATFORM_DEVICE_EXT, device, nullptr);
        if (display != EGL_NO_DISPLAY && eglInitialize(display, nullptr, nullptr)) return display;
    }
    return EGL_NO_DISPLAY;
}

EGLDisplay surfaceless_display() {
    EGLDisplay display = EGL_NO_DISPLAY;
    const char* client = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
    if (has_extension(client, "EGL_MESA_platform_surfaceless"))
        display = eglGetPlatformDisplayEXT(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
    if (display == EGL_NO_DISPLAY) display = eglGetDisplay(EGL_DEFAULT_DISPLAY);
    if (display == EGL_NO_DISPLAY || !eglInitialize(display, nullptr, nullptr)) return EGL_NO_DISPLAY;
    return display;
}

}  // namespace

HeadlessContext::HeadlessContext(const ContextOptions& options) {
    EGLDisplay display = hardware_device_display();
    platform_ = "device";
    if (display == EGL_NO_DISPLAY) {
        display = surfaceless_display();
        platform_ = "surfaceless";
    }
    if (display == EGL_NO_DISPLAY)
        throw Error("EGL: no display (is Mesa's libegl-mesa0 installed? see scripts/setup.sh)");
    display_ = display;
    if (!eglBindAPI(EGL_OPENGL_API)) throw Error("EGL: desktop OpenGL is not available");

    // We never draw to an EGL surface, so any OpenGL config will do; EGL_SURFACE_TYPE defaults to windows, which
    // surfaceless and device displays lack, hence the pbuffer bit (or no config at all where that is allowed).
    const EGLint config_attribs[] = {EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_NONE};
    EGLConfig config = nullptr;
    EGLint num_configs = 0;
    if (!eglChooseConfig(display, config_attribs, &config, 1, &num_configs) || num_configs == 0) {
        if (!has_extension(eglQueryString(display, EGL_EXTENSIONS), "EGL_KHR_no_config_context"))
            throw Error("EGL: no OpenGL-capable config");
        config = EGL_NO_CONFIG_KHR;
    }

    const EGLint context_attribs[] = {EGL_CONTEXT_MAJOR_VERSION,
                                      4,
                                      EGL_CONTEXT_MINOR_VERSION,
                                      5,
                                      EGL_CONTEXT_OPENGL_PROFILE_MASK,
                                      EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                                      EGL_CONTEXT_OPENGL_DEBUG,
                                      options.debug ? EGL_TRUE : EGL_FALSE,
                                      EGL_NONE};
    EGLContext context = eglCreateContext(display, config, EGL_NO_CONTEXT, context_attribs);
    if (context == EGL_NO_CONTEXT)
        throw Error("EGL: cannot create an OpenGL 4.5 core context (error 0x" + std::to_string(eglGetError()) +
                    "); Mesa 20+ or a GPU driver is needed");
    context_ = context;
    if (!eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, context))
        throw Error("EGL: cannot make the context current without a surface (EGL_KHR_surfaceless_context)");
    if (options.debug) install_debug_output(options.echo_debug);
}

HeadlessContext::~HeadlessContext() {
    if (display_) {
        eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
        if (context_) eglDestroyContext(display_, context_);
        eglTerminate(display_);
    }
}

std::string HeadlessContext::description() const {
    return renderer_string() + " (" + version_string() + ")";
}

std::string renderer_string() {
    const auto* s = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
    return s ? s : "unknown";
}

std::string version_string() {
    const auto* s = reinterpret_cast<const char*>(glGetString(GL_VERSION));
    return s ? s : "unknown";
}

}  // namespace lucerna::gl
