#pragma once
// An ImGui context fed the way the GLFW backend feeds it (its key map: GLFW key codes, ASCII for
// letters), without a renderer: tests run frames of UI code and press keys or click.
#include <functional>

#include <imgui.h>

namespace momask::test {

class ImGuiDriver {
public:
    explicit ImGuiDriver(ImVec2 display = ImVec2(1280, 720));
    ~ImGuiDriver();
    ImGuiDriver(const ImGuiDriver&) = delete;
    ImGuiDriver& operator=(const ImGuiDriver&) = delete;

    // One frame of 1/60 s: NewFrame, ui(seconds since the first frame), Render.
    void frame(const std::function<void(double)>& ui);
    // Frames with `key` (io.KeysDown index) going down with exactly these modifiers, then up.
    void press(int key, bool ctrl, bool shift, const std::function<void(double)>& ui);
    // Frames with the pointer moved to `at`, the left button pressed there and released.
    void click(ImVec2 at, const std::function<void(double)>& ui);

private:
    double time_ = 0.0;
};

}  // namespace momask::test
