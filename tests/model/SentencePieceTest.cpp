#include "engine/model/SentencePiece.h"

#include <cstdlib>
#include <fstream>

#include <gtest/gtest.h>

#include "TestData.h"
#include "TextTestCorpus.h"
#include "engine/util/Error.h"

namespace momask::model {
namespace {

using test::errorOf;

// Runs in a fresh process (threadsafe death-test style re-executes the binary), so the module
// is not loaded yet when the override is set.
TEST(SentencePieceDeathTest, AModuleThatCannotBeFoundIsAClearError) {
    GTEST_FLAG_SET(death_test_style, "threadsafe");
    EXPECT_EXIT(
        {
            setenv("MOMASK_SPM_MODULE", "/nonexistent/momask_spm.so", 1);
            std::cerr << errorOf([] { SentencePiece::load("any.model"); });
            std::exit(3);
        },
        testing::ExitedWithCode(3),
        "cannot load the sentencepiece module momask_spm.so; tried:\n  /nonexistent/momask_spm.so \\(absent\\)");
}

TEST(SentencePiece, ModuleIsFoundRelativeToTheExecutable) {
    const std::filesystem::path exeDir = std::filesystem::read_symlink("/proc/self/exe").parent_path();
    const std::filesystem::path module = SentencePiece::modulePath();
    EXPECT_TRUE(module == exeDir / "momask_spm.so" || module == (exeDir / ".." / "lib" / "momask_spm.so").lexically_normal())
        << module;
}

TEST(SentencePiece, TrainedModelRoundTripsTextAndFollowsT5Ids) {
    const std::filesystem::path path = test::trainTestTokenizer(test::scratchDir(), 100);
    const SentencePiece sp = SentencePiece::load(path);
    EXPECT_EQ(sp.modelFile(), path);
    EXPECT_LE(sp.vocabSize(), 100);
    EXPECT_GT(sp.vocabSize(), 30);
    EXPECT_EQ(sp.padId(), 0);
    EXPECT_EQ(sp.eosId(), 1);
    EXPECT_EQ(sp.unkId(), 2);
    EXPECT_EQ(sp.bosId(), -1);
    for (const std::string text : {"a person walks forward slowly.", "the dancer spins to the left quickly.",
                                   "someone walked in a circle, then jumps backward!"}) {
        const std::vector<int32_t> ids = sp.encode(text);
        ASSERT_FALSE(ids.empty());
        for (int32_t id : ids) EXPECT_TRUE(id >= 0 && id < sp.vocabSize());
        EXPECT_EQ(sp.decode(ids), text);
    }
    // Pieces longer than a character were learnt.
    EXPECT_NE(sp.pieceToId("\u2581walk"), sp.unkId());
}

TEST(SentencePiece, PiecesAndIdsMapBothWays) {
    const SentencePiece sp = SentencePiece::load(test::trainTestTokenizer(test::scratchDir(), 100));
    for (int32_t id = 0; id < sp.vocabSize(); ++id) EXPECT_EQ(sp.pieceToId(sp.idToPiece(id)), id) << id;
    EXPECT_EQ(sp.idToPiece(1), "</s>");
    EXPECT_EQ(sp.pieceToId("no-such-piece"), sp.unkId());
    EXPECT_EQ(sp.decode({sp.padId(), sp.eosId()}), "");
    EXPECT_THROW(sp.idToPiece(sp.vocabSize()), Error);
    EXPECT_THROW(sp.decode({sp.vocabSize() + 5}), Error);
}

TEST(SentencePiece, LoadErrorsNameTheFile) {
    const std::filesystem::path dir = test::scratchDir();
    EXPECT_EQ(errorOf([&] { SentencePiece::load(dir / "absent.model"); }),
              (dir / "absent.model").string() + ": sentencepiece model file not found");
    std::ofstream(dir / "garbage.model") << "this is not a protobuf";
    const std::string message = errorOf([&] { SentencePiece::load(dir / "garbage.model"); });
    EXPECT_EQ(message.rfind((dir / "garbage.model").string() + ": not a sentencepiece model", 0), 0u) << message;
}

TEST(SentencePiece, TrainingErrorsAreMomaskErrors) {
    const std::filesystem::path dir = test::scratchDir();
    EXPECT_THROW(SentencePiece::train({}, 50, dir / "empty.model"), Error);
    const std::string message = errorOf([&] { SentencePiece::train(test::generatedCaptions(), 5, dir / "tiny.model"); });
    EXPECT_NE(message.find("sentencepiece training failed"), std::string::npos) << message;
    EXPECT_NE(message.find("tiny.model"), std::string::npos) << message;
    EXPECT_FALSE(std::filesystem::exists(dir / "tiny.model"));
}

}  // namespace
}  // namespace momask::model
