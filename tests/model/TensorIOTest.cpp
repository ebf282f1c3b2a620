#include "engine/model/TensorIO.h"

#include <gtest/gtest.h>

#include "TestData.h"
#include "engine/util/Error.h"

namespace momask::model {
namespace {

struct TwoLayerImpl : torch::nn::Module {
    explicit TwoLayerImpl(int64_t width) {
        first = register_module("first", torch::nn::Linear(4, width));
        second = register_module("second", torch::nn::Linear(width, 2));
        steps = register_buffer("steps", torch::zeros({1}, torch::kInt64));
    }
    torch::nn::Linear first{nullptr}, second{nullptr};
    torch::Tensor steps;
};
TORCH_MODULE(TwoLayer);

using test::errorOf;

TEST(TensorIO, EveryDTypeRoundTripsThroughRawTensor) {
    const std::vector<torch::Tensor> tensors = {
        torch::randn({2, 3}), torch::randn({3}).to(torch::kFloat16), torch::randn({2, 2}).to(torch::kBFloat16),
        torch::randn({4}, torch::kFloat64), torch::arange(5, torch::kInt64), torch::arange(6, torch::kInt32).view({2, 3}),
        torch::arange(7).to(torch::kUInt8), torch::tensor({true, false, true}), torch::tensor(3.5f)};
    for (const torch::Tensor& t : tensors) {
        const RawTensor raw = toRaw(t);
        EXPECT_EQ(raw.shape, std::vector<int64_t>(t.sizes().begin(), t.sizes().end()));
        const torch::Tensor back = toTorch(raw);
        EXPECT_EQ(back.scalar_type(), t.scalar_type());
        EXPECT_TRUE(torch::equal(back, t)) << t;
    }
    EXPECT_EQ(toRaw(torch::tensor({true, false})).dtype, DType::BOOL);
    EXPECT_EQ(toRaw(torch::ones({1}, torch::kFloat16)).dtype, DType::F16);
}

TEST(TensorIO, NonContiguousTensorsAreCopiedInLogicalOrder) {
    const torch::Tensor t = torch::arange(6, torch::kFloat32).view({2, 3}).t();
    EXPECT_EQ(toRaw(t).toFloats(), (std::vector<float>{0, 3, 1, 4, 2, 5}));
}

TEST(TensorIO, RejectsDTypesWithoutSafetensorsNameAndWrongByteCounts) {
    EXPECT_THROW(toRaw(torch::zeros({2}, torch::kComplexFloat)), Error);
    RawTensor raw = RawTensor::fromFloats({1, 2, 3}, {3});
    raw.bytes.pop_back();
    EXPECT_THROW(toTorch(raw), Error);
}

TEST(TensorIO, SavedModuleLoadsIntoAFreshOne) {
    const auto path = test::scratchDir() / "two.safetensors";
    TwoLayer saved(8);
    saved->steps.fill_(42);
    saveModule(*saved, path, {{"kind", "test"}});
    const SafeTensorsFile file = readSafeTensors(path);
    EXPECT_EQ(file.metadata.at("kind"), "test");
    EXPECT_EQ(file.tensors.size(), 5u);
    EXPECT_EQ(file.tensors.at("first.weight").shape, (std::vector<int64_t>{8, 4}));

    TwoLayer loaded(8);
    loadModule(*loaded, path);
    EXPECT_TRUE(torch::equal(loaded->first->weight, saved->first->weight));
    EXPECT_TRUE(torch::equal(loaded->second->bias, saved->second->bias));
    EXPECT_EQ(loaded->steps.item<int64_t>(), 42);
}

TEST(TensorIO, LoadConvertsHalfPrecisionToTheParameterDType) {
    TwoLayer source(8);
    SafeTensorsFile file = moduleTensors(*source);
    for (auto& [name, raw] : file.tensors)
        if (raw.dtype == DType::F32) raw = toRaw(toTorch(raw).to(torch::kBFloat16));
    TwoLayer loaded(8);
    loadModule(*loaded, file, "bf16");
    EXPECT_EQ(loaded->first->weight.scalar_type(), torch::kFloat32);
    EXPECT_TRUE(torch::allclose(loaded->first->weight, source->first->weight, 1e-2, 1e-2));
}

TEST(TensorIO, ErrorsNameTheTensor) {
    TwoLayer source(8);
    const SafeTensorsFile file = moduleTensors(*source);

    TwoLayer wider(9);
    EXPECT_EQ(errorOf([&] { loadModule(*wider, file, "m.safetensors"); }),
              "m.safetensors: tensor 'first.bias' has shape [8], expected [9]");

    SafeTensorsFile missing = file;
    missing.tensors.erase("second.weight");
    TwoLayer target(8);
    EXPECT_EQ(errorOf([&] { loadModule(*target, missing, "m.safetensors"); }),
              "m.safetensors: missing tensor 'second.weight'");

    SafeTensorsFile extra = file;
    extra.tensors.emplace("third.weight", RawTensor::fromFloats({1}, {1}));
    EXPECT_EQ(errorOf([&] { loadModule(*target, extra, "m.safetensors"); }),
              "m.safetensors: unexpected tensor 'third.weight'");
    EXPECT_NO_THROW(loadModule(*target, extra, "m.safetensors", {"", true}));
}

TEST(TensorIO, PrefixSelectsASubtreeOfTheFile) {
    TwoLayer source(8);
    SafeTensorsFile prefixed;
    for (auto& [name, raw] : moduleTensors(*source).tensors) prefixed.tensors.emplace("net." + name, raw);
    prefixed.tensors.emplace("other.weight", RawTensor::fromFloats({1}, {1}));
    TwoLayer loaded(8);
    loadModule(*loaded, prefixed, "p", {"net.", true});
    EXPECT_TRUE(torch::equal(loaded->first->weight, source->first->weight));
    EXPECT_EQ(errorOf([&] { loadModule(*loaded, prefixed, "p", {"net.", false}); }), "p: unexpected tensor 'other.weight'");
}

}  // namespace
}  // namespace momask::model
