#include "engine/model/RootRefiner.h"

#include <gtest/gtest.h>

#include "TestData.h"
#include "engine/util/Error.h"
#include "engine/util/SafeTensors.h"

namespace momask::model {
namespace {

RootRefinerConfig tinyRefinerConfig() {
    RootRefinerConfig c;
    c.featureDim = 32;   // 2 joints
    c.width = 16;
    c.dilations = {3, 1};
    c.dropout = 0.0;
    return c;
}

TEST(RootRefiner, InputDropsRootVelocityAndContacts) {
    RootRefiner refiner(tinyRefinerConfig());
    EXPECT_EQ(refiner->config().inputDim(), 26);
    const torch::Tensor features = torch::arange(32, torch::kFloat32).view({1, 1, 32}).expand({2, 5, 32});
    const torch::Tensor input = refiner->inputOf(features);
    ASSERT_EQ(input.sizes(), (std::vector<int64_t>{2, 5, 26}));
    std::vector<float> expected = {0};
    for (int d = 3; d < 28; ++d) expected.push_back(static_cast<float>(d));
    EXPECT_TRUE(torch::equal(input[1][4], torch::tensor(expected)));
}

TEST(RootRefiner, RefineReplacesOnlyTheRootVelocity) {
    torch::manual_seed(2);
    RootRefiner refiner(tinyRefinerConfig());
    refiner->eval();
    const torch::Tensor features = torch::randn({3, 20, 32});
    const torch::Tensor refined = refiner->refine(features);
    ASSERT_EQ(refined.sizes(), features.sizes());
    EXPECT_TRUE(torch::equal(refined.narrow(2, 0, 1), features.narrow(2, 0, 1)));
    EXPECT_TRUE(torch::equal(refined.narrow(2, 3, 29), features.narrow(2, 3, 29)));
    EXPECT_TRUE(torch::allclose(refined.narrow(2, 1, 2), refiner->forward(features)));
    EXPECT_FALSE(refined.requires_grad());
    // [T, D] works too and is the same as a batch of one.
    EXPECT_TRUE(torch::allclose(refiner->refine(features[1]), refined[1]));
    // The prediction does not look at the dims it replaces or at the contacts.
    torch::Tensor changed = features.clone();
    changed.narrow(2, 1, 2).normal_();
    changed.narrow(2, 28, 4).normal_();
    EXPECT_TRUE(torch::allclose(refiner->refine(changed).narrow(2, 1, 2), refined.narrow(2, 1, 2)));
    EXPECT_THROW(refiner->refine(torch::zeros({1, 4, 30})), Error);
}

TEST(RootRefiner, SavesAndLoads) {
    torch::manual_seed(3);
    RootRefiner saved(tinyRefinerConfig());
    const auto file = test::scratchDir() / "refiner.safetensors";
    saved->save(file);
    EXPECT_EQ(RootRefinerConfig::fromJson(nlohmann::json::parse(readSafeTensors(file).metadata.at("config"))).toJson(),
              tinyRefinerConfig().toJson());
    RootRefiner loaded(tinyRefinerConfig());
    loaded->load(file);
    saved->eval();
    loaded->eval();
    const torch::Tensor x = torch::randn({1, 12, 32});
    EXPECT_TRUE(torch::equal(saved->forward(x), loaded->forward(x)));
    RootRefinerConfig wider = tinyRefinerConfig();
    wider.width = 24;
    RootRefiner other(wider);
    try {
        other->load(file);
        FAIL() << "no error";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("tensor 'input."), std::string::npos) << e.what();
    }
}

TEST(RootRefinerConfig, StrictJson) {
    const RootRefinerConfig c = tinyRefinerConfig();
    EXPECT_EQ(RootRefinerConfig::fromJson(c.toJson()).toJson(), c.toJson());
    nlohmann::json j = c.toJson();
    j["feature_dim"] = 33;
    EXPECT_THROW(RootRefinerConfig::fromJson(j), Error);
    j = c.toJson();
    j["depth"] = 3;
    try {
        RootRefinerConfig::fromJson(j, "refiner");
        FAIL() << "no error";
    } catch (const Error& e) {
        EXPECT_EQ(std::string(e.what()), "refiner: field 'depth': unknown field");
    }
}

}  // namespace
}  // namespace momask::model
