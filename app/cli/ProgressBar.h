#pragma once
// A one-line terminal progress bar on stderr: "label [#####.....] 1234/3076  40%  12.3 s  ETA 18 s".
// Redraws at most every 100 ms; finish() prints the final state and a newline.
#include <chrono>
#include <string>

namespace momask::cli {

class ProgressBar {
public:
    explicit ProgressBar(std::string label);
    void update(long done, long total);
    void finish();

private:
    void draw();
    std::string label_;
    long done_ = 0, total_ = 0;
    std::chrono::steady_clock::time_point start_, lastDraw_;
    bool drawn_ = false;
};

}  // namespace momask::cli
