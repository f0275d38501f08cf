#include "app/viewer/window.hpp"

#include <epoxy/gl.h>
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include "core/error.hpp"
#include "gl/debug.hpp"

namespace lucerna::viewer {

namespace {

std::string g_last_glfw_error;  // GLFW reports errors through a callback; keep the last one for our exception

void on_error(int code, const char* description) {
    g_last_glfw_error =
        std::string(description ? description : "unknown") + " (GLFW error 0x" + std::to_string(code) + ")";
}

WindowEvents& events_of(GLFWwindow* window) {
    return *static_cast<WindowEvents*>(glfwGetWindowUserPointer(window));
}

}  // namespace

Window::Window(const WindowOptions& options) {
    glfwSetErrorCallback(on_error);
    if (!glfwInit())
        throw Error("cannot open a window: " + g_last_glfw_error +
                    " (is DISPLAY set? headless machines can run the viewer under Xvfb, see docs/viewer.md)");
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 4);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 5);
    glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
    glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
    glfwWindowHint(GLFW_OPENGL_DEBUG_CONTEXT, options.debug ? GLFW_TRUE : GLFW_FALSE);
    // The renderer draws into its own sRGB target and the window receives those bytes by a raw blit (with
    // GL_FRAMEBUFFER_SRGB off), so the window's framebuffer needs no sRGB encoding and no depth of its own.
    glfwWindowHint(GLFW_DEPTH_BITS, 0);
    glfwWindowHint(GLFW_STENCIL_BITS, 0);
    window_ = glfwCreateWindow(options.width, options.height, options.title.c_str(), nullptr, nullptr);
    if (!window_) {
        glfwTerminate();
        throw Error("cannot create an OpenGL 4.5 core window: " + g_last_glfw_error);
    }
    glfwMakeContextCurrent(window_);
    if (options.debug) gl::install_debug_output(true);  // before ImGui creates its objects, so it is checked too
    glfwSetWindowUserPointer(window_, &pending_);
    // Installed before ImGui's backend, which chains to them.
    glfwSetScrollCallback(window_, [](GLFWwindow* w, double, double dy) { events_of(w).scroll += dy; });
    glfwSetKeyCallback(window_, [](GLFWwindow* w, int key, int, int action, int) {
        if (action == GLFW_PRESS) events_of(w).pressed.push_back(key);
    });
    glfwSetDropCallback(window_, [](GLFWwindow* w, int count, const char** paths) {
        for (int i = 0; i < count; ++i) events_of(w).dropped.emplace_back(paths[i]);
    });
}

Window::~Window() {
    glfwDestroyWindow(window_);
    glfwTerminate();
}

WindowEvents Window::poll() {
    glfwPollEvents();
    return std::exchange(pending_, WindowEvents{});
}

bool Window::should_close() const {
    return glfwWindowShouldClose(window_);
}
void Window::request_close() {
    glfwSetWindowShouldClose(window_, GLFW_TRUE);
}

std::pair<int, int> Window::framebuffer_size() const {
    int w = 0, h = 0;
    glfwGetFramebufferSize(window_, &w, &h);
    return {w, h};
}

void Window::set_vsync(bool on) {
    glfwSwapInterval(on ? 1 : 0);
}
void Window::swap() {
    glfwSwapBuffers(window_);
}

}  // namespace lucerna::viewer
