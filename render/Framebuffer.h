#pragma once
// An off-screen colour + depth target the viewport draws into; ImGui shows its texture, and the
// screenshot hook reads its pixels. Sizes in pixels.
#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <vector>

#include "render/Gl.h"

namespace momask::render {

class Framebuffer {
public:
    Framebuffer() = default;
    ~Framebuffer();
    Framebuffer(const Framebuffer&) = delete;
    Framebuffer& operator=(const Framebuffer&) = delete;

    // (Re)allocates when the size changes.
    void resize(int width, int height);
    void bind() const;
    static void unbind();

    int width() const { return width_; }
    int height() const { return height_; }
    GLuint colorTexture() const { return color_; }

    // RGBA8, top row first.
    std::vector<uint8_t> readPixels() const;

private:
    void release();
    int width_ = 0, height_ = 0;
    GLuint fbo_ = 0, color_ = 0, depth_ = 0;
};

// Writes RGBA8 pixels (top row first) as PNG, atomically (temp file + rename). Throws momask::Error.
void writePng(const std::filesystem::path& path, int width, int height, const std::vector<uint8_t>& rgba);

}  // namespace momask::render
