#pragma once
// Dear ImGui bound to the viewer's window (GLFW input, OpenGL 3 backend). One per window; create it after the
// window has installed its own input callbacks (ImGui chains to them) and destroy it before the window.
struct GLFWwindow;

namespace lucerna::viewer {

class ImGuiLayer {
public:
    // Without `use_mouse` ImGui ignores the pointer (scripted runs: where Xvfb's pointer happens to rest must not
    // hover a widget and open a tooltip in the screenshot).
    ImGuiLayer(GLFWwindow* window, bool use_mouse);
    ~ImGuiLayer();
    ImGuiLayer(const ImGuiLayer&) = delete;
    ImGuiLayer& operator=(const ImGuiLayer&) = delete;

    void begin_frame();
    // Draws the frame's UI into the currently bound (default) framebuffer.
    void end_frame();
    // True while ImGui uses the mouse or keyboard, so the camera must not react to it as well.
    bool wants_mouse() const;
    bool wants_keyboard() const;
};

}  // namespace lucerna::viewer
