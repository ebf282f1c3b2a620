#include "ImGuiDriver.h"

namespace momask::test {

ImGuiDriver::ImGuiDriver(ImVec2 display) {
    ImGui::CreateContext();
    ImGuiIO& io = ImGui::GetIO();
    io.IniFilename = nullptr;
    io.DisplaySize = display;
    unsigned char* pixels = nullptr;
    int w = 0, h = 0;
    io.Fonts->GetTexDataAsRGBA32(&pixels, &w, &h);
    io.KeyMap[ImGuiKey_Tab] = 258;   // GLFW_KEY_* codes, as imgui_impl_glfw maps them
    io.KeyMap[ImGuiKey_Enter] = 257;
    io.KeyMap[ImGuiKey_Escape] = 256;
    io.KeyMap[ImGuiKey_Space] = 32;
    io.KeyMap[ImGuiKey_RightArrow] = 262;
    io.KeyMap[ImGuiKey_LeftArrow] = 263;
    io.KeyMap[ImGuiKey_Backspace] = 259;
    io.MousePos = ImVec2(-1, -1);
}

ImGuiDriver::~ImGuiDriver() { ImGui::DestroyContext(); }

void ImGuiDriver::frame(const std::function<void(double)>& ui) {
    ImGui::GetIO().DeltaTime = 1.0f / 60.0f;
    time_ += 1.0 / 60.0;
    ImGui::NewFrame();
    ui(time_);
    ImGui::Render();
}

void ImGuiDriver::press(int key, bool ctrl, bool shift, const std::function<void(double)>& ui) {
    ImGuiIO& io = ImGui::GetIO();
    frame(ui);
    io.KeysDown[key] = true;
    io.KeyCtrl = ctrl;
    io.KeyShift = shift;
    frame(ui);
    io.KeysDown[key] = false;
    io.KeyCtrl = io.KeyShift = false;
    frame(ui);
}

void ImGuiDriver::click(ImVec2 at, const std::function<void(double)>& ui) {
    ImGuiIO& io = ImGui::GetIO();
    io.MousePos = at;
    frame(ui);
    io.MouseDown[0] = true;
    frame(ui);
    io.MouseDown[0] = false;
    frame(ui);
}

}  // namespace momask::test
