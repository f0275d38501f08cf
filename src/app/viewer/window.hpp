#pragma once
// The viewer's window and its OpenGL 4.5 core context (GLFW). Owns glfwInit/glfwTerminate, so it must outlive every
// GL object the viewer creates. Input that arrives through callbacks (wheel, key presses, dropped files) is queued
// and handed out once per frame by poll().
#include <string>
#include <utility>
#include <vector>

struct GLFWwindow;

namespace lucerna::viewer {

struct WindowOptions {
    int width = 1280;
    int height = 720;
    std::string title = "Lucerna";
    bool debug = false;  // debug context (for --debug-gl)
};

struct WindowEvents {
    double scroll = 0.0;               // wheel steps since the last poll (positive = away from the user)
    std::vector<int> pressed;          // GLFW key codes pressed since the last poll
    std::vector<std::string> dropped;  // paths dropped onto the window
};

class Window {
public:
    explicit Window(const WindowOptions& options);
    ~Window();
    Window(const Window&) = delete;
    Window& operator=(const Window&) = delete;

    GLFWwindow* handle() const { return window_; }
    // Processes pending window-system events and returns what arrived since the last call.
    WindowEvents poll();
    bool should_close() const;
    void request_close();
    std::pair<int, int> framebuffer_size() const;
    void set_vsync(bool on);
    void swap();

private:
    GLFWwindow* window_ = nullptr;
    WindowEvents pending_;
};

}  // namespace lucerna::viewer
