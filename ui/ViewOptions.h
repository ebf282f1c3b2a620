#pragma once
// What the viewport draws (ViewportPanel) and the app remembers between runs (StudioSettings):
// plain switches, in a header of their own so that the settings file can be read without the
// renderer's headers.
namespace momask::ui {

struct ViewOptions {
    bool character = true;      // the skinned character
    bool figure = true;         // the stick figure
    bool sideBySide = true;     // stick figure beside the character (else overlaid, drawn on top)
    bool centreFigure = false;  // side by side: the stick figure walks in place
    bool trail = true;          // root path on the floor
    bool contacts = true;       // feet in contact this frame
    bool follow = true;         // the camera target follows the root
    // Viewport pixels per window pixel, in (0, 1]; the image is scaled up to the panel. Not
    // remembered: ViewportPanel picks it from the renderer (0.5 under a software rasteriser, where a
    // frame's cost grows with its pixels; 1 on a GPU).
    float resolution = 1.0f;
};

}  // namespace momask::ui
