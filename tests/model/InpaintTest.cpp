// Temporal inpainting over multi-scale tokens: which slots are kept (analytic), where the segment
// lies, how the regenerated window is put back (exactly outside, placement undone), and the
// generator end to end on a tiny random model.
#include "engine/generate/Generator.h"

#include <gtest/gtest.h>

#include <cmath>

#include "GeneratorTestModel.h"
#include "TestData.h"
#include "engine/generate/InpaintComposer.h"
#include "engine/generate/InpaintWindow.h"
#include "engine/motion/Rotation.h"
#include "engine/util/Error.h"

namespace momask::generate {
namespace {

std::vector<int> maskedSlots(const std::vector<bool>& keep, const model::TokenLayout& layout, int scale) {
    std::vector<int> masked;
    for (int k = 0; k < layout.slots(scale); ++k)
        if (!keep[static_cast<size_t>(layout.firstSlot(scale) + k)]) masked.push_back(k);
    return masked;
}

TEST(InpaintWindow, EveryScaleMasksTheTokensWhoseSpanOverlapsTheWindow) {
    const model::TokenLayout layout{{4, 2, 1}, 16};
    // 64 frames, latent 16; tokens span 16, 8 and 4 frames.
    const std::vector<bool> keep = keptSlots(layout, 16, 4, 16, 32);
    EXPECT_EQ(maskedSlots(keep, layout, 0), (std::vector<int>{1}));
    EXPECT_EQ(maskedSlots(keep, layout, 1), (std::vector<int>{2, 3}));
    EXPECT_EQ(maskedSlots(keep, layout, 2), (std::vector<int>{4, 5, 6, 7}));
    const std::vector<bool> unaligned = keptSlots(layout, 16, 4, 10, 20);
    EXPECT_EQ(maskedSlots(unaligned, layout, 0), (std::vector<int>{0, 1}));
    EXPECT_EQ(maskedSlots(unaligned, layout, 1), (std::vector<int>{1, 2}));
    EXPECT_EQ(maskedSlots(unaligned, layout, 2), (std::vector<int>{2, 3, 4}));
    // A shorter motion: slots past its valid tokens are never kept (they are PAD).
    const std::vector<bool> shorter = keptSlots(layout, 8, 4, 0, 4);
    EXPECT_EQ(maskedSlots(shorter, layout, 0), (std::vector<int>{0, 2, 3})) << "token 1 is outside the window, 2 and 3 are PAD";
    EXPECT_EQ(maskedSlots(shorter, layout, 2).size(), 9u);   // token 0 (window) and 8..15 (PAD)
}

TEST(InpaintWindow, KeptScalesStayWholeInsideTheWindowAndTheFinerOnesAreRegenerated) {
    const model::TokenLayout layout{{4, 2, 1}, 16};
    const std::vector<bool> coarse = keptSlots(layout, 16, 4, 0, 64, 1);   // the whole motion is the window
    EXPECT_TRUE(maskedSlots(coarse, layout, 0).empty());
    EXPECT_EQ(maskedSlots(coarse, layout, 1).size(), 8u);
    EXPECT_EQ(maskedSlots(coarse, layout, 2).size(), 16u);
    const std::vector<bool> two = keptSlots(layout, 8, 4, 16, 32, 2);
    EXPECT_TRUE(maskedSlots(two, layout, 0) == (std::vector<int>{2, 3})) << "PAD slots are never kept";
    EXPECT_EQ(maskedSlots(two, layout, 2), (std::vector<int>{4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15}));
    EXPECT_EQ(keptSlots(layout, 16, 4, 0, 64, 3), std::vector<bool>(static_cast<size_t>(layout.totalSlots()), true));
    EXPECT_NE(test::errorOf([&] { keptSlots(layout, 16, 4, 0, 64, 4); }).find("keep scales 4"), std::string::npos);
    EXPECT_NE(test::errorOf([&] { keptSlots(layout, 16, 4, 0, 64, -1); }).find("[0, 3]"), std::string::npos);
}

TEST(InpaintWindow, SegmentIsCentredOnTheWindowAndClamped) {
    InpaintSegment s = chooseInpaintSegment(200, 100, 110, 64, 16);
    EXPECT_EQ(s.frames, 64);
    EXPECT_EQ(s.start, 73);
    EXPECT_EQ(s.windowFirst, 27);
    EXPECT_EQ(s.windowLast, 37);
    s = chooseInpaintSegment(200, 190, 200, 64, 16);
    EXPECT_EQ(s.start, 136);
    s = chooseInpaintSegment(40, 0, 8, 64, 16);
    EXPECT_EQ(s.frames, 32) << "a short clip: as much of it as fits whole units";
    EXPECT_NE(test::errorOf([] { chooseInpaintSegment(200, 10, 100, 64, 16); }).find("longer"), std::string::npos);
    EXPECT_NE(test::errorOf([] { chooseInpaintSegment(200, 50, 250, 64, 16); }).find("not inside"), std::string::npos);
    EXPECT_NE(test::errorOf([] { chooseInpaintSegment(10, 0, 5, 64, 16); }).find("fewer"), std::string::npos);
}

TEST(InpaintComposer, AMovedCopyOfTheClipComesBackExactlyInPlace) {
    const test::SyntheticCharacter c = test::bandaiLikeCharacter();
    const motion::Motion clip = test::walkingMotion(c, 120, 30.0f);
    const InpaintSegment segment = chooseInpaintSegment(120, 50, 70, 64, 16);
    motion::Motion moved = clip.slice(segment.start, segment.frames);
    const glm::quat turn = motion::quatAboutY(1.1f);
    for (int t = 0; t < moved.frameCount(); ++t) {
        moved.localRotation(t, 0) = turn * moved.localRotation(t, 0);
        moved.rootPosition(t) = turn * moved.rootPosition(t) + glm::vec3(-300.0f, 4.0f, 80.0f);
    }
    const motion::Motion out = composeInpainted(clip, moved, segment);
    double worst = 0.0;
    for (int t = 0; t < clip.frameCount(); ++t) {
        worst = std::max(worst, static_cast<double>(glm::distance(out.rootPosition(t), clip.rootPosition(t))));
        for (int j = 0; j < clip.jointCount(); ++j)
            worst = std::max(worst, 1.0 - std::abs(static_cast<double>(glm::dot(out.localRotation(t, j), clip.localRotation(t, j)))));
    }
    EXPECT_LT(worst, 1e-3);
}

class InpaintTest : public testing::Test {
protected:
    void SetUp() override {
        torch::set_num_threads(1);
        generator = std::make_unique<Generator>(
            std::make_shared<model::MotionModel>(model::MotionModel::load(test::writeTinyModel(test::scratchDir() / "model"))));
    }
    InpaintRequest request(int first, int last, int variants = 1) const {
        InpaintRequest r;
        r.clip = test::walkingMotion(test::bandaiLikeCharacter(), 100, 30.0f);
        r.firstFrame = first;
        r.lastFrame = last;
        r.prompt = "a person waves with the right hand";
        r.options.decoding.steps = 4;
        r.options.samplesPerPrompt = variants;
        return r;
    }
    std::unique_ptr<Generator> generator;
};

TEST_F(InpaintTest, OutsideTheWindowTheClipIsUntouchedAndInsideItIsNew) {
    const InpaintRequest r = request(40, 60, 2);
    const GenerationResult result = generator->inpaint(r);
    ASSERT_EQ(result.status, DecodeStatus::Completed);
    ASSERT_EQ(result.motions.size(), 2u);
    for (const GeneratedMotion& g : result.motions) {
        ASSERT_EQ(g.motion.frameCount(), 100);
        double outside = 0.0, inside = 0.0;
        for (int t = 0; t < 100; ++t) {
            double d = glm::distance(g.motion.rootPosition(t), r.clip.rootPosition(t));
            for (int j = 0; j < r.clip.jointCount(); ++j) {
                const glm::quat a = g.motion.localRotation(t, j), b = r.clip.localRotation(t, j);
                d = std::max(d, static_cast<double>(glm::length(glm::vec4(a.x - b.x, a.y - b.y, a.z - b.z, a.w - b.w))));
            }
            (t >= 40 && t < 60 ? inside : outside) = std::max(t >= 40 && t < 60 ? inside : outside, d);
        }
        EXPECT_EQ(outside, 0.0) << "frames outside the window must be the clip's, bit for bit";
        EXPECT_GT(inside, 1e-3) << "the window was not regenerated";
    }
}

TEST_F(InpaintTest, ProgressStartsWithTheKeptTokensFixedAndCancelWorks) {
    std::vector<double> fractions;
    generator->inpaint(request(30, 50), [&](std::shared_ptr<const GenerationProgress> p) { fractions.push_back(p->promptFraction(0)); });
    ASSERT_EQ(fractions.size(), 4u);
    EXPECT_GT(fractions.front(), 0.3) << "the kept tokens count as fixed from the first step";
    EXPECT_DOUBLE_EQ(fractions.back(), 1.0);
    std::atomic<bool> cancel{true};
    EXPECT_EQ(generator->inpaint(request(30, 50), {}, &cancel).status, DecodeStatus::Cancelled);
}

TEST_F(InpaintTest, BadRequestsNameTheProblem) {
    InpaintRequest r = request(30, 50);
    r.clip = motion::Motion(test::cmuLikeCharacter().skeleton, 100, 30.0f);
    EXPECT_NE(test::errorOf([&] { generator->inpaint(r); }).find("joints"), std::string::npos);
    r = request(30, 50);
    r.clip = test::walkingMotion(test::bandaiLikeCharacter(), 100, 60.0f);
    EXPECT_NE(test::errorOf([&] { generator->inpaint(r); }).find("fps"), std::string::npos);
    EXPECT_NE(test::errorOf([&] { generator->inpaint(request(90, 120)); }).find("not inside"), std::string::npos);
    r = request(30, 50);
    r.prompt = " ";
    EXPECT_NE(test::errorOf([&] { generator->inpaint(r); }).find("prompt"), std::string::npos);
}

}  // namespace
}  // namespace momask::generate
