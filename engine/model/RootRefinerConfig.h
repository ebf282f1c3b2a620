#pragma once
// Every hyper-parameter of the root refiner (spec §4.4, "Global Motion Refinement"), stored in the
// model directory's config.json under "refiner".
//
// Inputs and outputs are normalised feature rows (D = 8 + 12 J dims, FeatureCodec.h layout):
//   input  = dim 0 (root angular velocity) ++ dims [3, D - 4) (root height, rotations, local
//            positions and velocities): D - 6 dims, i.e. without the root XZ velocity and contacts;
//   output = dims 1..2, the root XZ velocity.
// Paper / released GMR: width 512, dilations {9, 3, 1}, dropout 0.2 (3.60 M parameters on 296-dim
// features). Our CPU default: width 192 (about 0.6 M parameters for D = 260).
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace momask::model {

struct RootRefinerConfig {
    int featureDim = 260;                    // D of the feature rows (8 + 12 J)
    int width = 192;                         // channels of every conv (paper 512)
    std::vector<int> dilations = {9, 3, 1};  // Resnet1D: one ResBlock per entry, in order (paper {9, 3, 1})
    double dropout = 0.2;                    // ResBlock dropout (paper 0.2)
    int windowFrames = 120;                  // training crop length in frames (paper 120)
    double inputNoise = 0.1;                 // training: input += N(0, 1) * u * inputNoise, u ~ U(0, 1) per batch (paper 0.1)

    static constexpr int kContactDims = 4;   // trailing foot-contact dims, not an input
    int inputDim() const { return featureDim - 2 - kContactDims; }

    // Throws momask::Error "WHERE: field 'NAME': WHY".
    void validate(const std::string& where = "refiner config") const;
    nlohmann::json toJson() const;   // snake_case keys
    // Strict: every field required, unknown ones rejected, result validated.
    static RootRefinerConfig fromJson(const nlohmann::json& json, const std::string& where = "refiner config");
};

}  // namespace momask::model
