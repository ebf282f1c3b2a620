// The app's settings file (ui/StudioSettings.h: StudioSettings::load), and a property: load never
// throws (a bad file is a warning and the defaults), and whatever it gives back survives save and
// load unchanged — the values, and no warning the second time. A broken property abort()s.
#include <cstdio>
#include <cstdlib>
#include <string>

#include "FuzzInput.h"
#include "ui/StudioSettings.h"

namespace {

using momask::ui::StudioSettings;

bool same(const StudioSettings& a, const StudioSettings& b) {
    return a.panels.left == b.panels.left && a.panels.right == b.panels.right && a.panels.bottom == b.panels.bottom &&
           a.view.character == b.view.character && a.view.figure == b.view.figure && a.view.sideBySide == b.view.sideBySide &&
           a.view.centreFigure == b.view.centreFigure && a.view.trail == b.view.trail && a.view.contacts == b.view.contacts &&
           a.view.follow == b.view.follow && a.prompt.prompt == b.prompt.prompt && a.prompt.seconds == b.prompt.seconds &&
           a.prompt.seed == b.prompt.seed && a.prompt.steps == b.prompt.steps && a.prompt.guidance == b.prompt.guidance &&
           a.prompt.variants == b.prompt.variants && a.rewrite.enabled == b.rewrite.enabled &&
           a.rewrite.baseUrl == b.rewrite.baseUrl && a.rewrite.model == b.rewrite.model &&
           a.rewrite.timeoutSeconds == b.rewrite.timeoutSeconds && a.recent.files() == b.recent.files();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    std::string warning;
    const auto file = momask::fuzz::inputFile(data, size, ".json");
    const StudioSettings loaded = StudioSettings::load(file, warning);   // anything thrown escapes: a finding

    const auto saved = std::filesystem::path(file).replace_extension(".saved.json");
    loaded.save(saved);
    std::string again;
    const StudioSettings back = StudioSettings::load(saved, again);
    if (!again.empty() || !same(loaded, back)) {
        std::fprintf(stderr, "settings round trip broken (first load warned: '%s'; second: '%s')\n", warning.c_str(), again.c_str());
        std::abort();
    }
    return 0;
}
