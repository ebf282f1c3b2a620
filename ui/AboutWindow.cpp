#include "ui/AboutWindow.h"

#include <imgui.h>

#include "ui/ModelLicence.h"

namespace momask::ui {

std::vector<std::string> aboutText(const std::filesystem::path& modelDir, bool isDefault) {
    std::vector<std::string> text = {
        std::string("MoMask Studio ") + MOMASK_VERSION,
        "Text to 3D character animation with MoMask++ (Guo et al. 2025, SnapMoGen), in-process on libtorch; "
        "Dear ImGui " IMGUI_VERSION ", OpenGL 3.3.",
        "Model in use: " + (isDefault ? std::string("the shipped default, ") : std::string()) +
            (modelDir.empty() ? std::string("(none found)") : modelDir.string()),
    };
    const std::string licence = modelLicence(modelDir);
    text.push_back(licence.empty() ? "Its MODEL.md states no licence." : "Its MODEL.md: " + licence);
    if (isDefault)
        text.push_back(std::string(kDefaultModelLicenceNote) +
                       ". Motions it generates, and what you export from them, come with the same terms.");
    return text;
}

void AboutWindow::draw(bool* open, const std::filesystem::path& modelDir, bool isDefault) {
    if (!*open) return;
    if (text_.empty() || shownModel_ != modelDir) {
        text_ = aboutText(modelDir, isDefault);
        shownModel_ = modelDir;
    }
    const ImGuiViewport* vp = ImGui::GetMainViewport();
    ImGui::SetNextWindowPos(ImVec2(vp->WorkPos.x + vp->WorkSize.x * 0.5f, vp->WorkPos.y + vp->WorkSize.y * 0.4f), ImGuiCond_Appearing,
                            ImVec2(0.5f, 0.5f));
    ImGui::SetNextWindowSize(ImVec2(ImGui::GetFontSize() * 34.0f, 0.0f), ImGuiCond_Appearing);
    if (ImGui::Begin("About MoMask Studio", open, ImGuiWindowFlags_NoCollapse)) {
        for (const std::string& paragraph : text_) {
            ImGui::TextWrapped("%s", paragraph.c_str());
            ImGui::Spacing();
        }
    }
    ImGui::End();
}

}  // namespace momask::ui
