#include "app/cli/ProgressBar.h"

#include <cstdio>

namespace momask::cli {

ProgressBar::ProgressBar(std::string label) : label_(std::move(label)), start_(std::chrono::steady_clock::now()) {}

void ProgressBar::update(long done, long total) {
    done_ = done;
    total_ = total;
    const auto now = std::chrono::steady_clock::now();
    if (drawn_ && now - lastDraw_ < std::chrono::milliseconds(100)) return;
    lastDraw_ = now;
    draw();
}

void ProgressBar::draw() {
    constexpr int kWidth = 30;
    const double fraction = total_ > 0 ? static_cast<double>(done_) / total_ : 0.0;
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    const int filled = static_cast<int>(fraction * kWidth);
    std::string bar(filled, '#');
    bar.append(kWidth - filled, '.');
    char eta[32] = "";
    if (fraction > 0.0 && fraction < 1.0) std::snprintf(eta, sizeof eta, "  ETA %.0f s", elapsed * (1.0 - fraction) / fraction);
    std::fprintf(stderr, "\r%s [%s] %ld/%ld %3.0f%%  %.1f s%s   ", label_.c_str(), bar.c_str(), done_, total_, fraction * 100.0,
                 elapsed, eta);
    std::fflush(stderr);
    drawn_ = true;
}

void ProgressBar::finish() {
    draw();
    std::fputc('\n', stderr);
}

}  // namespace momask::cli
