#include "engine/features/FeatureStats.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "engine/util/Error.h"
#include "engine/util/SafeTensors.h"

namespace momask::features {
namespace {

void checkRowsLayout(const FeatureLayout& expected, const FeatureRows& rows, const char* what) {
    if (rows.layout.joints != expected.joints)
        throw Error(std::string("feature stats: ") + what + " rows for " + std::to_string(rows.layout.joints) +
                    " joints, the statistics are for " + std::to_string(expected.joints));
    if (rows.values.size() != static_cast<size_t>(rows.frames) * expected.dim())
        throw Error(std::string("feature stats: ") + what + " rows hold " + std::to_string(rows.values.size()) +
                    " values, not " + std::to_string(rows.frames) + " x " + std::to_string(expected.dim()));
}

std::string metadataField(const SafeTensorsFile& f, const std::filesystem::path& path, const std::string& key) {
    const auto it = f.metadata.find(key);
    if (it == f.metadata.end()) throw errorAt(path.string(), 0, "missing metadata field '" + key + "'");
    return it->second;
}

int64_t integerField(const SafeTensorsFile& f, const std::filesystem::path& path, const std::string& key) {
    const std::string text = metadataField(f, path, key);
    size_t used = 0;
    long long value = 0;
    try {
        value = std::stoll(text, &used);
    } catch (const std::exception&) {
        used = 0;
    }
    if (used == 0 || used != text.size())
        throw errorAt(path.string(), 0, "metadata field '" + key + "' must be an integer, got '" + text + "'");
    return value;
}

std::vector<float> vectorTensor(const SafeTensorsFile& f, const std::filesystem::path& path, const std::string& name, int dim) {
    const auto it = f.tensors.find(name);
    if (it == f.tensors.end()) throw errorAt(path.string(), 0, "missing tensor '" + name + "'");
    const RawTensor& t = it->second;
    if (t.dtype != DType::F32) throw errorAt(path.string(), 0, "tensor '" + name + "' must be F32, got " + dtypeName(t.dtype));
    if (t.shape != std::vector<int64_t>{dim})
        throw errorAt(path.string(), 0, "tensor '" + name + "' must have shape [" + std::to_string(dim) + "]");
    return t.toFloats();
}

}  // namespace

FeatureStats::Accumulator::Accumulator(FeatureLayout layout)
    : layout_(layout), sum_(layout.dim(), 0.0), sumSquares_(layout.dim(), 0.0) {}

void FeatureStats::Accumulator::add(const FeatureRows& rows) {
    checkRowsLayout(layout_, rows, "added");
    const int D = layout_.dim();
    if (rows.frames > 0 && shift_.empty()) shift_.assign(rows.row(0), rows.row(0) + D);
    for (int t = 0; t < rows.frames; ++t) {
        const float* r = rows.row(t);
        for (int d = 0; d < D; ++d) {
            const double x = static_cast<double>(r[d]) - shift_[d];
            sum_[d] += x;
            sumSquares_[d] += x * x;
        }
    }
    frames_ += rows.frames;
}

FeatureStats FeatureStats::Accumulator::finish() const {
    if (frames_ == 0) throw Error("feature stats: no feature rows to compute statistics from");
    const int D = layout_.dim();
    const double n = static_cast<double>(frames_);
    std::vector<float> mean(D), stddev(D);
    for (int d = 0; d < D; ++d) {
        const double m = sum_[d] / n;
        const double variance = std::max(0.0, sumSquares_[d] / n - m * m);
        mean[d] = static_cast<float>(shift_[d] + m);
        const double s = std::sqrt(variance);
        stddev[d] = s < kMinStd ? 1.0f : static_cast<float>(s);
    }
    return FeatureStats(layout_, std::move(mean), std::move(stddev), frames_);
}

FeatureStats::FeatureStats(FeatureLayout layout, std::vector<float> mean, std::vector<float> stddev, int64_t frames)
    : layout_(layout), mean_(std::move(mean)), stddev_(std::move(stddev)), frames_(frames) {
    const size_t D = static_cast<size_t>(layout_.dim());
    if (mean_.size() != D || stddev_.size() != D)
        throw Error("feature stats: mean and stddev need " + std::to_string(D) + " entries, got " + std::to_string(mean_.size()) +
                    " and " + std::to_string(stddev_.size()));
    for (size_t d = 0; d < D; ++d) {
        if (!std::isfinite(mean_[d])) throw Error("feature stats: mean of dim " + std::to_string(d) + " is not finite");
        if (!std::isfinite(stddev_[d]) || !(stddev_[d] > 0.0f))
            throw Error("feature stats: std of dim " + std::to_string(d) + " must be finite and positive");
    }
}

FeatureStats FeatureStats::compute(const std::vector<FeatureRows>& clips) {
    if (clips.empty()) throw Error("feature stats: no clips to compute statistics from");
    Accumulator acc(clips.front().layout);
    for (const FeatureRows& rows : clips) acc.add(rows);
    return acc.finish();
}

void FeatureStats::checkLayout(const FeatureRows& rows) const { checkRowsLayout(layout_, rows, "the given"); }

void FeatureStats::normalise(FeatureRows& rows) const {
    checkLayout(rows);
    const int D = layout_.dim();
    for (int t = 0; t < rows.frames; ++t) {
        float* r = rows.row(t);
        for (int d = 0; d < D; ++d) r[d] = (r[d] - mean_[d]) / stddev_[d];
    }
}

void FeatureStats::denormalise(FeatureRows& rows) const {
    checkLayout(rows);
    const int D = layout_.dim();
    for (int t = 0; t < rows.frames; ++t) {
        float* r = rows.row(t);
        for (int d = 0; d < D; ++d) r[d] = r[d] * stddev_[d] + mean_[d];
    }
}

void FeatureStats::save(const std::filesystem::path& path) const {
    SafeTensorsFile f;
    const int64_t D = layout_.dim();
    f.tensors["mean"] = RawTensor::fromFloats(mean_, {D});
    f.tensors["std"] = RawTensor::fromFloats(stddev_, {D});
    f.metadata["feature_layout_version"] = std::to_string(FeatureLayout::kVersion);
    f.metadata["joints"] = std::to_string(layout_.joints);
    f.metadata["dim"] = std::to_string(D);
    f.metadata["frames"] = std::to_string(frames_);
    writeSafeTensors(f, path);
}

FeatureStats FeatureStats::load(const std::filesystem::path& path) {
    const SafeTensorsFile f = readSafeTensors(path);
    const int64_t version = integerField(f, path, "feature_layout_version");
    if (version != FeatureLayout::kVersion)
        throw errorAt(path.string(), 0, "metadata field 'feature_layout_version' is " + std::to_string(version) +
                                            ", this build reads version " + std::to_string(FeatureLayout::kVersion));
    const int64_t joints = integerField(f, path, "joints");
    if (joints < 1 || joints > 10000)
        throw errorAt(path.string(), 0, "metadata field 'joints' is " + std::to_string(joints) + ", expected 1..10000");
    const FeatureLayout layout{static_cast<int>(joints)};
    if (integerField(f, path, "dim") != layout.dim())
        throw errorAt(path.string(), 0, "metadata field 'dim' does not match " + std::to_string(joints) + " joints (" +
                                            std::to_string(layout.dim()) + " dims)");
    const auto frameIt = f.metadata.find("frames");
    const int64_t frames = frameIt == f.metadata.end() ? 0 : integerField(f, path, "frames");
    std::vector<float> mean = vectorTensor(f, path, "mean", layout.dim());
    std::vector<float> stddev = vectorTensor(f, path, "std", layout.dim());
    try {
        return FeatureStats(layout, std::move(mean), std::move(stddev), frames);
    } catch (const Error& e) {
        throw errorAt(path.string(), 0, e.what());
    }
}

}  // namespace momask::features
