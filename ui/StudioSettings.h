#pragma once
// What the app remembers between runs: panel sizes, view options and the prompt panel's knobs
// (not the prompt text) and where prompt rewriting asks (never its API key, which comes only from
// the environment: rewrite::kApiKeyVariable). A JSON file in the settings folder ($XDG_CONFIG_HOME/momask-studio or
// ~/.config/momask-studio), written atomically; a missing or unreadable file gives the defaults
// (an unreadable one is reported, not fatal), unknown fields are ignored so older and newer
// versions can share it. The File menu's recent files are kept here too.
#include <filesystem>
#include <string>

#include "engine/rewrite/PromptRewriter.h"
#include "ui/RecentFiles.h"
#include "ui/PromptSettings.h"
#include "ui/ViewOptions.h"

namespace momask::ui {

struct PanelSizes {
    float left = 340.0f, right = 280.0f, bottom = 230.0f;   // pixels before the DPI scale
    void clamp();   // keeps every panel usable: 200..900, 160..900, 90..600
};

struct StudioSettings {
    PanelSizes panels;
    ViewOptions view;
    PromptSettings prompt;
    rewrite::RewriteSettings rewrite;   // timeoutSeconds clamped to 1..300 on load
    RecentFiles recent;                 // "recent_files": entries that are not strings are skipped

    // Defaults when `file` is absent; `warning` gets the reason when it exists but cannot be used
    // (not JSON, not an object, nested deeper than kMaxJsonDepth, a field of the wrong type or a
    // number beyond its field's type). Never throws. What it returns saves and loads back unchanged.
    static StudioSettings load(const std::filesystem::path& file, std::string& warning);
    void save(const std::filesystem::path& file) const;   // throws momask::Error naming the file
};

std::filesystem::path settingsDirectory();

}  // namespace momask::ui
