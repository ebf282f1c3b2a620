#include "engine/model/RootRefinerConfig.h"

#include "engine/model/JsonFields.h"
#include "engine/util/Error.h"

namespace momask::model {

void RootRefinerConfig::validate(const std::string& where) const {
    if (featureDim < 2 + kContactDims + 4 || (featureDim - 8) % 12 != 0)
        throw fieldError(where, "feature_dim", "must be 8 + 12 J for J >= 1 joints, is " + std::to_string(featureDim));
    if (width <= 0) throw fieldError(where, "width", "must be positive");
    if (dilations.empty()) throw fieldError(where, "dilations", "needs at least one ResBlock");
    for (int d : dilations)
        if (d <= 0) throw fieldError(where, "dilations", "every dilation must be positive");
    if (!(dropout >= 0 && dropout < 1)) throw fieldError(where, "dropout", "must be in [0, 1)");
    if (windowFrames < 8) throw fieldError(where, "window_frames", "must be >= 8");
    if (!(inputNoise >= 0)) throw fieldError(where, "input_noise", "must be >= 0");
}

nlohmann::json RootRefinerConfig::toJson() const {
    return {{"feature_dim", featureDim}, {"width", width},
            {"dilations", dilations},    {"dropout", dropout},
            {"window_frames", windowFrames}, {"input_noise", inputNoise}};
}

RootRefinerConfig RootRefinerConfig::fromJson(const nlohmann::json& json, const std::string& where) {
    JsonFields f(json, where);
    RootRefinerConfig c;
    c.featureDim = f.get<int>("feature_dim");
    c.width = f.get<int>("width");
    c.dilations = f.get<std::vector<int>>("dilations");
    c.dropout = f.get<double>("dropout");
    c.windowFrames = f.get<int>("window_frames");
    c.inputNoise = f.get<double>("input_noise");
    f.rejectUnknown();
    c.validate(where);
    return c;
}

}  // namespace momask::model
