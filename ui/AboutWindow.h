#pragma once
// Help ▸ About: the app's version, the model generations use (its folder and the licence its
// MODEL.md states) and, for the shipped default model, the terms its weights come with.
#include <filesystem>
#include <string>
#include <vector>

namespace momask::ui {

// The window's paragraphs for `modelDir`; isDefault: it is the shipped default model.
std::vector<std::string> aboutText(const std::filesystem::path& modelDir, bool isDefault);

class AboutWindow {
public:
    void draw(bool* open, const std::filesystem::path& modelDir, bool isDefault);

private:
    std::filesystem::path shownModel_;   // the model text_ describes (MODEL.md is read once per model)
    std::vector<std::string> text_;
};

}  // namespace momask::ui
