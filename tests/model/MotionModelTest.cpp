// Loading a model directory for inference: every part, checks between parts, clear errors.
#include "engine/model/MotionModel.h"

#include <gtest/gtest.h>

#include <fstream>

#include "GeneratorTestModel.h"
#include "TestData.h"
#include "engine/model/TensorIO.h"
#include "engine/util/BlasCheck.h"
#include "engine/util/Error.h"

namespace momask::model {
namespace {

namespace fs = std::filesystem;

std::string loadError(const fs::path& dir, InferenceDevice device = InferenceDevice::Cpu) {
    try {
        MotionModel::load(dir, device);
    } catch (const Error& e) {
        return e.what();
    }
    return "(no error)";
}

TEST(MotionModel, LoadsEveryPartOfAModelDirectoryInEvalModeOnTheCpu) {
    const fs::path dir = test::writeTinyModel(test::scratchDir() / "model");
    MotionModel m = MotionModel::load(dir);
    EXPECT_EQ(m.skeleton().jointCount(), 21);
    EXPECT_TRUE(m.skeleton().sameAs(test::bandaiLikeCharacter().skeleton));
    EXPECT_FLOAT_EQ(m.fps(), 30.0f);
    EXPECT_EQ(m.frameUnit(), 16);
    EXPECT_EQ(m.maxFrames(), 64);
    EXPECT_EQ(m.codec().layout().dim(), 260);
    EXPECT_EQ(m.stats().layout().dim(), 260);
    EXPECT_TRUE(m.hasRefiner());
    EXPECT_TRUE(m.device().is_cpu());
    EXPECT_FALSE(m.transformer()->is_training());
    EXPECT_FALSE(m.tokenizer()->is_training());
    EXPECT_FALSE(m.textEncoder()->is_training());
    EXPECT_FALSE(m.refiner()->is_training());
    EXPECT_EQ(m.transformer()->config().codebookSize, m.tokenizer()->config().codebookSize);
    EXPECT_EQ(m.transformer()->config().textDim, m.textEncoder()->featureDim());
}

TEST(MotionModel, WeightsSavedInAnotherDtypeLoadAsCpuFloat32) {
    const fs::path dir = test::writeTinyModel(test::scratchDir() / "model");
    MaskedTransformer wide(transformerConfigFromJson(ModelDirectory(dir).section("transformer")));
    wide->to(torch::kFloat64);
    saveModule(*wide, ModelDirectory(dir).file(ModelPart::Transformer));
    MotionModel m = MotionModel::load(dir);
    for (const torch::Tensor& p : m.transformer()->parameters()) {
        EXPECT_EQ(p.scalar_type(), torch::kFloat32);
        EXPECT_TRUE(p.device().is_cpu());
    }
    const torch::Tensor expected = wide->named_parameters()["head_out.weight"].to(torch::kFloat32);
    EXPECT_TRUE(torch::allclose(m.transformer()->named_parameters()["head_out.weight"], expected));
}

TEST(MotionModel, AModelWithoutRefinerLoadsWithoutOne) {
    const fs::path dir = test::writeTinyModel(test::scratchDir() / "model");
    fs::remove(ModelDirectory(dir).file(ModelPart::Refiner));
    EXPECT_FALSE(MotionModel::load(dir).hasRefiner());
}

TEST(MotionModel, AMissingDirectoryIsOneLineNamingIt) {
    const fs::path dir = test::scratchDir() / "no-such-model";
    const std::string message = loadError(dir);
    EXPECT_NE(message.find(dir.string()), std::string::npos) << message;
    EXPECT_NE(message.find("--model"), std::string::npos) << message;
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
}

TEST(MotionModel, AMissingPartNamesTheFileAndTheCommandThatMakesIt) {
    const fs::path dir = test::writeTinyModel(test::scratchDir() / "model");
    fs::remove(dir / "transformer.safetensors");
    const std::string message = loadError(dir);
    EXPECT_NE(message.find("transformer.safetensors"), std::string::npos) << message;
    EXPECT_NE(message.find("momask train transformer"), std::string::npos) << message;

    fs::remove(dir / "config.json");
    const std::string noConfig = loadError(dir);
    EXPECT_NE(noConfig.find("config.json"), std::string::npos) << noConfig;
    EXPECT_NE(noConfig.find("momask train tokenizer"), std::string::npos) << noConfig;
}

TEST(MotionModel, PartsOfDifferentModelsAreRefused) {
    const fs::path dir = test::writeTinyModel(test::scratchDir() / "model");
    const ModelDirectory directory(dir);
    nlohmann::json transformer = directory.section("transformer");
    transformer["codebook_size"] = 64;
    directory.setSection("transformer", transformer);
    const std::string message = loadError(dir);
    EXPECT_NE(message.find("transformer.codebook_size"), std::string::npos) << message;
    EXPECT_NE(message.find("config.json"), std::string::npos) << message;
}

TEST(MotionModel, CudaIsUsedOnlyWhereAvailable) {
    const fs::path dir = test::writeTinyModel(test::scratchDir() / "model");
    if (!torch::cuda::is_available()) {
        const std::string message = loadError(dir, InferenceDevice::Cuda);
        EXPECT_NE(message.find("--device cuda"), std::string::npos) << message;
        return;
    }
    MotionModel m = MotionModel::load(dir, InferenceDevice::Cuda);
    EXPECT_TRUE(m.device().is_cuda());
    EXPECT_TRUE(m.transformer()->parameters().front().is_cuda());
    EXPECT_TRUE(m.refiner()->parameters().front().is_cuda());
}

TEST(MotionModel, DeviceNames) {
    EXPECT_EQ(inferenceDeviceFromName("cpu", "--device"), InferenceDevice::Cpu);
    EXPECT_EQ(inferenceDeviceFromName("cuda", "--device"), InferenceDevice::Cuda);
    EXPECT_THROW(inferenceDeviceFromName("gpu", "--device"), Error);
}

TEST(MotionModel, TheDefaultModelIsFoundInTheInstallLayoutOrFromItsBuildFolder) {
    const fs::path root = test::scratchDir();
    const BuildTree tree{root / "elsewhere" / "build", root / "src" / "assets"};   // a build folder outside the source tree
    fs::create_directories(tree.binaryDir / "app");
    const std::string none = test::errorOf([&] { defaultModelDirectory(tree.binaryDir / "app", tree); });
    EXPECT_NE(none.find((root / "src" / "assets" / "models" / "default").string()), std::string::npos) << none;
    EXPECT_NE(none.find((tree.binaryDir / "share" / "momask" / "models" / "default").string()), std::string::npos) << none;
    EXPECT_NE(none.find("--model"), std::string::npos) << none;

    fs::create_directories(root / "src" / "assets" / "models" / "default");
    EXPECT_EQ(defaultModelDirectory(tree.binaryDir / "app", tree), root / "src" / "assets" / "models" / "default");

    // An installed copy uses its own share/ and never the source tree: an incomplete install is an error.
    fs::create_directories(root / "prefix" / "bin");
    EXPECT_NE(test::errorOf([&] { defaultModelDirectory(root / "prefix" / "bin", tree); }).find("no default model"), std::string::npos);
    fs::create_directories(root / "prefix" / "share" / "momask" / "models" / "default");
    EXPECT_EQ(defaultModelDirectory(root / "prefix" / "bin", tree), root / "prefix" / "share" / "momask" / "models" / "default");
    EXPECT_TRUE(fs::is_directory(executableDirectory()));
}

TEST(MotionModel, TheProcessCallsABlasThatTheStartupCheckCanName) {
    // model_tests links libtorch, which calls sgemm_ from libblas.so.3.
    const LoadedBlas blas = loadedBlas();
    ASSERT_NE(blas.kind, BlasKind::None);
    EXPECT_TRUE(fs::exists(blas.path)) << blas.path;
    std::printf("BLAS in use: %s (%s)\n", blas.path.c_str(), blas.kind == BlasKind::Reference ? "reference" : "optimised");
}

}  // namespace
}  // namespace momask::model
