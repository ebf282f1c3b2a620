#include "TinyHfT5.h"

#include <cmath>
#include <cstring>
#include <fstream>
#include <random>

#include <torch/torch.h>

#include "TextTestCorpus.h"
#include "engine/util/SafeTensors.h"

namespace momask::test {
namespace {

constexpr int kModel = 16, kKv = 4, kHeads = 3, kFf = 24, kLayers = 2, kBuckets = 16, kMaxDistance = 20;
constexpr int kInner = kKv * kHeads;

// A float tensor as RawTensor of `dtype` (values must be exact in that dtype).
RawTensor raw(const std::vector<float>& values, const std::vector<int64_t>& shape, DType dtype) {
    if (dtype == DType::F32) return RawTensor::fromFloats(values, shape);
    const torch::Tensor t = torch::tensor(values).to(dtype == DType::BF16 ? torch::kBFloat16 : torch::kFloat16);
    RawTensor r;
    r.dtype = dtype;
    r.shape = shape;
    r.bytes.resize(static_cast<size_t>(t.nbytes()));
    std::memcpy(r.bytes.data(), t.data_ptr(), r.bytes.size());
    return r;
}

float toBf16Exact(float v) {
    uint32_t bits;
    std::memcpy(&bits, &v, 4);
    bits &= 0xFFFF0000u;
    std::memcpy(&v, &bits, 4);
    return v;
}

float toF16Exact(float v) { return std::round(std::clamp(v, -1.9f, 1.9f) * 256.0f) / 256.0f; }

// HF _relative_position_bucket (bidirectional), scalar, in float like the original.
int bucket(int64_t relative) {
    const int half = kBuckets / 2, maxExact = half / 2;
    int result = relative > 0 ? half : 0;
    const int64_t distance = std::llabs(relative);
    if (distance < maxExact) return result + static_cast<int>(distance);
    const float scaled = std::log(static_cast<float>(distance) / maxExact) /
                         static_cast<float>(std::log(static_cast<double>(kMaxDistance) / maxExact)) * (half - maxExact);
    return result + std::min(maxExact + static_cast<int>(scaled), half - 1);
}

using Rows = std::vector<std::vector<double>>;   // [L][width]

Rows linear(const Rows& x, const std::vector<float>& w, int out) {
    Rows y(x.size(), std::vector<double>(static_cast<size_t>(out)));
    for (size_t i = 0; i < x.size(); ++i)
        for (int o = 0; o < out; ++o) {
            double s = 0;
            for (size_t k = 0; k < x[i].size(); ++k) s += x[i][k] * w[static_cast<size_t>(o) * x[i].size() + k];
            y[i][static_cast<size_t>(o)] = s;
        }
    return y;
}

Rows rmsNorm(const Rows& x, const std::vector<float>& g) {
    Rows y = x;
    for (auto& row : y) {
        double ms = 0;
        for (double v : row) ms += v * v;
        const double scale = 1.0 / std::sqrt(ms / static_cast<double>(row.size()) + 1e-6);
        for (size_t d = 0; d < row.size(); ++d) row[d] *= scale * g[d];
    }
    return y;
}

void addInto(Rows& x, const Rows& y) {
    for (size_t i = 0; i < x.size(); ++i)
        for (size_t d = 0; d < x[i].size(); ++d) x[i][d] += y[i][d];
}

}  // namespace

TinyHfT5 TinyHfT5::write(const std::filesystem::path& dir, uint32_t seed) {
    std::filesystem::create_directories(dir);
    trainTestTokenizer(dir, 60, "spiece.model");
    std::mt19937 rng(seed);
    std::normal_distribution<float> normal(0.0f, 1.0f);

    TinyHfT5 t5;
    // The tokenizer trained on the corpus has at most 60 pieces.
    const int vocab = 68;
    t5.config = {{"architectures", {"T5ForConditionalGeneration"}},
                 {"d_ff", kFf},
                 {"d_kv", kKv},
                 {"d_model", kModel},
                 {"decoder_start_token_id", 0},
                 {"dropout_rate", 0.1},
                 {"eos_token_id", 1},
                 {"feed_forward_proj", "gated-gelu"},
                 {"initializer_factor", 1.0},
                 {"is_encoder_decoder", true},
                 {"layer_norm_epsilon", 1e-06},
                 {"model_type", "t5"},
                 {"num_decoder_layers", 1},
                 {"num_heads", kHeads},
                 {"num_layers", kLayers},
                 {"output_past", true},
                 {"pad_token_id", 0},
                 {"relative_attention_max_distance", kMaxDistance},
                 {"relative_attention_num_buckets", kBuckets},
                 {"tie_word_embeddings", false},
                 {"vocab_size", vocab}};
    const auto add = [&](const std::string& name, std::vector<int64_t> shape, float stddev, float mean = 0.0f) {
        int64_t n = 1;
        for (int64_t s : shape) n *= s;
        std::vector<float> values(static_cast<size_t>(n));
        for (float& v : values) v = mean + stddev * normal(rng);
        t5.weights[name] = values;
        t5.shapes[name] = shape;
    };
    add("shared.weight", {vocab, kModel}, 1.0f);
    for (int i = 0; i < kLayers; ++i) {
        const std::string b = "encoder.block." + std::to_string(i) + ".layer.";
        for (const char* p : {"q", "k", "v"}) add(b + "0.SelfAttention." + p + ".weight", {kInner, kModel}, 0.4f);
        add(b + "0.SelfAttention.o.weight", {kModel, kInner}, 0.3f);
        add(b + "0.layer_norm.weight", {kModel}, 0.2f, 1.0f);
        add(b + "1.DenseReluDense.wi_0.weight", {kFf, kModel}, 0.3f);
        add(b + "1.DenseReluDense.wi_1.weight", {kFf, kModel}, 0.3f);
        add(b + "1.DenseReluDense.wo.weight", {kModel, kFf}, 0.2f);
        add(b + "1.layer_norm.weight", {kModel}, 0.2f, 1.0f);
    }
    add("encoder.block.0.layer.0.SelfAttention.relative_attention_bias.weight", {kBuckets, kHeads}, 1.0f);
    add("encoder.final_layer_norm.weight", {kModel}, 0.2f, 1.0f);

    const std::string bf16 = "encoder.block.1.layer.0.SelfAttention.k.weight";
    const std::string f16 = "encoder.block.0.layer.1.DenseReluDense.wi_1.weight";
    for (float& v : t5.weights[bf16]) v = toBf16Exact(v);
    for (float& v : t5.weights[f16]) v = toF16Exact(v);

    SafeTensorsFile file;
    for (const auto& [name, values] : t5.weights)
        file.tensors[name] = raw(values, t5.shapes[name], name == bf16 ? DType::BF16 : name == f16 ? DType::F16 : DType::F32);
    file.tensors["decoder.block.0.layer.0.SelfAttention.q.weight"] = RawTensor::fromFloats(std::vector<float>(kInner * kModel, 0.5f), {kInner, kModel});
    file.tensors["lm_head.weight"] = RawTensor::fromFloats(std::vector<float>(vocab * kModel, 0.1f), {vocab, kModel});
    file.metadata["format"] = "pt";
    writeSafeTensors(file, dir / "model.safetensors");
    std::ofstream(dir / "config.json") << t5.config.dump(2);
    return t5;
}

std::vector<float> TinyHfT5::reference(const std::vector<int64_t>& ids, const std::vector<bool>& mask) const {
    const auto& w = weights;
    const size_t length = ids.size();
    Rows h(length);
    for (size_t i = 0; i < length; ++i)
        for (int d = 0; d < kModel; ++d)
            h[i].push_back(w.at("shared.weight")[static_cast<size_t>(ids[i] * kModel + d)]);
    const std::vector<float>& table = w.at("encoder.block.0.layer.0.SelfAttention.relative_attention_bias.weight");

    for (int layer = 0; layer < kLayers; ++layer) {
        const std::string b = "encoder.block." + std::to_string(layer) + ".layer.";
        const Rows x = rmsNorm(h, w.at(b + "0.layer_norm.weight"));
        const Rows q = linear(x, w.at(b + "0.SelfAttention.q.weight"), kInner);
        const Rows k = linear(x, w.at(b + "0.SelfAttention.k.weight"), kInner);
        const Rows v = linear(x, w.at(b + "0.SelfAttention.v.weight"), kInner);
        Rows mixed(length, std::vector<double>(kInner, 0.0));
        for (int head = 0; head < kHeads; ++head)
            for (size_t i = 0; i < length; ++i) {
                std::vector<double> score(length, 0.0);
                double top = -1e300;
                for (size_t j = 0; j < length; ++j) {
                    if (!mask[j]) continue;
                    double s = table[static_cast<size_t>(bucket(static_cast<int64_t>(j) - static_cast<int64_t>(i)) * kHeads + head)];
                    for (int d = 0; d < kKv; ++d) s += q[i][static_cast<size_t>(head * kKv + d)] * k[j][static_cast<size_t>(head * kKv + d)];
                    score[j] = s;
                    top = std::max(top, s);
                }
                double total = 0;
                for (size_t j = 0; j < length; ++j)
                    if (mask[j]) total += (score[j] = std::exp(score[j] - top));
                for (size_t j = 0; j < length; ++j) {
                    if (!mask[j]) continue;
                    for (int d = 0; d < kKv; ++d)
                        mixed[i][static_cast<size_t>(head * kKv + d)] += score[j] / total * v[j][static_cast<size_t>(head * kKv + d)];
                }
            }
        addInto(h, linear(mixed, w.at(b + "0.SelfAttention.o.weight"), kModel));

        const Rows y = rmsNorm(h, w.at(b + "1.layer_norm.weight"));
        Rows gate = linear(y, w.at(b + "1.DenseReluDense.wi_0.weight"), kFf);
        const Rows up = linear(y, w.at(b + "1.DenseReluDense.wi_1.weight"), kFf);
        for (size_t i = 0; i < length; ++i)
            for (int f = 0; f < kFf; ++f) {
                const double g = gate[i][static_cast<size_t>(f)];
                const double gelu = 0.5 * g * (1.0 + std::tanh(std::sqrt(2.0 / M_PI) * (g + 0.044715 * g * g * g)));
                gate[i][static_cast<size_t>(f)] = gelu * up[i][static_cast<size_t>(f)];
            }
        addInto(h, linear(gate, w.at(b + "1.DenseReluDense.wo.weight"), kModel));
    }
    const Rows out = rmsNorm(h, w.at("encoder.final_layer_norm.weight"));
    std::vector<float> flat;
    for (const auto& row : out)
        for (double value : row) flat.push_back(static_cast<float>(value));
    return flat;
}

}  // namespace momask::test
