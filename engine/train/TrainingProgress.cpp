#include "engine/train/TrainingProgress.h"

#include <algorithm>
#include <cstdio>

namespace momask::train {

std::string formatDuration(double seconds) {
    const long s = std::lround(std::max(seconds, 0.0));
    char text[32];
    if (s < 60)
        std::snprintf(text, sizeof text, "%lds", s);
    else if (s < 3600)
        std::snprintf(text, sizeof text, "%ldm%02lds", s / 60, s % 60);
    else
        std::snprintf(text, sizeof text, "%ldh%02ldm", s / 3600, (s % 3600) / 60);
    return text;
}

std::string progressLine(const TrainingProgress& p) {
    char val[32] = "-";
    if (std::isfinite(p.valLoss)) std::snprintf(val, sizeof val, "%.4f", p.valLoss);
    char line[160];
    std::snprintf(line, sizeof line, "step %lld/%lld  loss %.4f  val %s  %.1f steps/s  ETA %s",
                  static_cast<long long>(p.step), static_cast<long long>(p.totalSteps), p.loss, val, p.stepsPerSecond,
                  std::isfinite(p.etaSeconds) ? formatDuration(p.etaSeconds).c_str() : "-");
    return line;
}

}  // namespace momask::train
