#pragma once
// The annotation panel (paper Fig. 7), a window of the app: a plain-layout folder of takes
// (AnnotationSet.h, e.g. the output of `momask dataset import`). Selecting a take plays it on the
// character and the stick figure; its captions are edited, added or removed, drafted proposals are
// accepted, a bad take is flagged. A take's edits are saved when another take is selected, with
// Save, or with Save all; the list marks takes with unsaved edits with '*'.
#include <array>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "engine/data/AnnotationSet.h"
#include "engine/motion/Motion.h"
#include "ui/Notifications.h"

namespace momask::ui {

class AnnotationPanel {
public:
    struct Shown {
        motion::Motion motion;
        std::string name;
    };

    explicit AnnotationPanel(Notifications& notifications) : notifications_(notifications) {}

    // Opens a folder (errors become notifications; the open set is kept). True on success.
    bool open(const std::filesystem::path& folder);
    // Selects take i (saving the previous one's edits); the motion to show, or nullopt on failure.
    std::optional<Shown> select(int take);
    // Draws the window while `visible`; returns the motion to show when a take was selected.
    std::optional<Shown> draw(bool* visible);

    const data::AnnotationSet* set() const { return set_ ? &*set_ : nullptr; }
    int selected() const { return selected_; }

private:
    static constexpr size_t kCaptionBytes = 1024;

    void loadBuffers();
    bool save(int take);
    void drawCaptions();
    void drawDrafts();

    Notifications& notifications_;
    std::optional<data::AnnotationSet> set_;
    int selected_ = -1;
    uint64_t draftSeed_ = 1;
    char folder_[1024] = {};
    std::vector<std::array<char, kCaptionBytes>> buffers_;   // the selected take's captions
};

}  // namespace momask::ui
