#pragma once
// Help ▸ Keyboard shortcuts: the shortcut table (ui/Shortcuts.h), one row per action, and the
// viewport's mouse gestures.
#include <string>
#include <vector>

namespace momask::ui {

struct ShortcutRow {
    std::string keys;     // "Ctrl+Shift+Z, Ctrl+Y"
    std::string action;   // what it does
    std::string where;    // where it works
};

// The rows the window shows, in the table's order.
std::vector<ShortcutRow> shortcutRows();

class ShortcutsWindow {
public:
    // Draws the window while *open (its close box clears it).
    void draw(bool* open);
};

}  // namespace momask::ui
