#pragma once
// An immutable snapshot of a training run, handed to the progress callback (e.g. the app's
// fine-tune panel, which polls the latest one from its UI thread) and printed as one line:
//   step 1200/6000  loss 0.4213  val 0.4511  3.1 steps/s  ETA 25m40s
#include <cmath>
#include <cstdint>
#include <map>
#include <string>

namespace momask::train {

struct TrainingProgress {
    std::string stage;                 // "tokenizer", "transformer", "refiner"
    int64_t step = 0;                  // optimiser steps done (resumed runs include the earlier ones)
    int64_t totalSteps = 0;
    double loss = NAN;                 // mean training loss over the steps since the previous snapshot
    double valLoss = NAN;              // latest validation loss; NaN before the first validation
    double bestValLoss = NAN;          // lowest validation loss so far
    double learningRate = 0.0;         // of the last step
    double stepsPerSecond = 0.0;       // over the steps since the previous snapshot (validation excluded)
    double elapsedSeconds = 0.0;       // wall time of this run (not of earlier, resumed ones)
    double etaSeconds = NAN;           // to totalSteps or to the time budget, whichever comes first
    std::map<std::string, double> metrics;      // mean training metrics since the previous snapshot
    std::map<std::string, double> valMetrics;   // of the latest validation
};

// "step 1200/6000  loss 0.4213  val 0.4511  3.1 steps/s  ETA 25m40s" ("val -" before the first
// validation, "ETA -" while unknown).
std::string progressLine(const TrainingProgress& progress);
// 45s, 3m05s, 25m40s, 1h02m.
std::string formatDuration(double seconds);

}  // namespace momask::train
