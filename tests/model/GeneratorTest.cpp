// Text to motion end to end on a tiny random model directory: durations, progress, cancellation,
// seeds, batches, the root refiner and foot planting.
#include "engine/generate/Generator.h"

#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <memory>
#include <utility>
#include <vector>

#include "GeneratorTestModel.h"
#include "TestData.h"
#include "engine/motion/ForwardKinematics.h"
#include "engine/model/ModelDirectory.h"
#include "engine/timeline/FootPlanter.h"
#include "engine/util/Error.h"

namespace momask::generate {
namespace {

class GeneratorTest : public testing::Test {
protected:
    void SetUp() override {
        torch::set_num_threads(1);
        model = std::make_shared<model::MotionModel>(model::MotionModel::load(test::writeTinyModel(test::scratchDir() / "model")));
    }
    GenerationRequest request(std::vector<std::string> prompts, double seconds = 1.0, int steps = 4) const {
        GenerationRequest r;
        r.prompts = std::move(prompts);
        r.seconds = seconds;
        r.options.decoding.steps = steps;
        r.options.decoding.seed = 11;
        return r;
    }
    // `r` generated with the root refiner and foot planting both off, then again with `stage` on.
    std::pair<GenerationResult, GenerationResult> offThenOn(GenerationRequest r, bool GenerationOptions::*stage) const {
        Generator generator(model);
        r.options.refine = false;
        r.options.plantFeet = false;
        GenerationResult off = generator.generate(r);
        r.options.*stage = true;
        return {std::move(off), generator.generate(r)};
    }
    std::shared_ptr<model::MotionModel> model;
};

// Largest absolute difference of local rotations (quaternion components) and root positions (cm).
struct MotionDifference {
    double rotation = 0.0, root = 0.0, rootXZ = 0.0, nonRootRotation = 0.0;
};
MotionDifference difference(const motion::Motion& a, const motion::Motion& b) {
    MotionDifference d;
    for (int t = 0; t < a.frameCount(); ++t) {
        for (int j = 0; j < a.jointCount(); ++j) {
            const glm::quat p = a.localRotation(t, j), q = b.localRotation(t, j);
            const double sameSign = std::abs(glm::dot(p, q));   // q and -q are one rotation
            const double delta = 1.0 - std::min(1.0, sameSign);
            d.rotation = std::max(d.rotation, delta);
            if (j > 0) d.nonRootRotation = std::max(d.nonRootRotation, delta);
        }
        const glm::vec3 r = a.rootPosition(t) - b.rootPosition(t);
        d.root = std::max({d.root, static_cast<double>(std::abs(r.x)), static_cast<double>(std::abs(r.y)),
                           static_cast<double>(std::abs(r.z))});
        d.rootXZ = std::max({d.rootXZ, static_cast<double>(std::abs(r.x)), static_cast<double>(std::abs(r.z))});
    }
    return d;
}

bool finite(const motion::Motion& m) {
    for (int t = 0; t < m.frameCount(); ++t) {
        if (!std::isfinite(m.rootPosition(t).x + m.rootPosition(t).y + m.rootPosition(t).z)) return false;
        for (int j = 0; j < m.jointCount(); ++j) {
            const glm::quat q = m.localRotation(t, j);
            if (!std::isfinite(q.w + q.x + q.y + q.z)) return false;
        }
    }
    return true;
}

TEST_F(GeneratorTest, AMotionOfTheRequestedDurationOnTheModelSkeleton) {
    Generator generator(model);
    const GenerationResult result = generator.generate(request({"a person walks forward."}, 1.0));
    EXPECT_EQ(result.status, DecodeStatus::Completed);
    EXPECT_EQ(result.stepsCompleted, 4);
    ASSERT_EQ(result.motions.size(), 1u);
    const motion::Motion& m = result.motions[0].motion;
    EXPECT_EQ(result.frames, 32);   // 30 frames rounded to the 16-frame unit
    EXPECT_EQ(m.frameCount(), 32);
    EXPECT_FLOAT_EQ(m.fps(), 30.0f);
    EXPECT_TRUE(m.skeleton().sameAs(model->skeleton()));
    EXPECT_TRUE(finite(m));
    EXPECT_TRUE(result.refined);
    EXPECT_GT(result.timings.textEncodingMs, 0.0);
    EXPECT_GT(result.timings.transformerMs, 0.0);
    EXPECT_GT(result.timings.decodingMs, 0.0);
    EXPECT_GT(result.timings.refinementMs, 0.0);
}

TEST_F(GeneratorTest, DurationsBecomeWholeFrameUnitsWithinTheModelsMaximum) {
    const Generator generator(model);
    EXPECT_EQ(generator.framesFor(0.1), 16);    // at least one unit
    EXPECT_EQ(generator.framesFor(1.0), 32);    // 30 frames -> nearest multiple of 16
    EXPECT_EQ(generator.framesFor(1.3), 32);    // 39 frames: 2.4 units
    EXPECT_EQ(generator.framesFor(1.4), 48);    // 42 frames: 2.6 units
    EXPECT_EQ(generator.framesFor(100.0), 64);  // the tokenizer's maxFrames
    EXPECT_THROW(generator.framesFor(0.0), Error);
    EXPECT_THROW(generator.framesFor(std::nan("")), Error);
}

TEST_F(GeneratorTest, ProgressIsMonotonePerScaleAndEndsWithEveryTokenFixed) {
    Generator generator(model);
    std::vector<std::shared_ptr<const GenerationProgress>> events;
    GenerationRequest r = request({"a person waves.", "someone jumps."}, 2.0, 6);
    generator.generate(r, [&](std::shared_ptr<const GenerationProgress> p) { events.push_back(std::move(p)); });
    ASSERT_EQ(events.size(), 6u);
    for (size_t i = 0; i < events.size(); ++i) {
        EXPECT_EQ(events[i]->step, static_cast<int>(i));
        EXPECT_EQ(events[i]->steps, 6);
        ASSERT_EQ(events[i]->prompts.size(), 2u);
        for (size_t b = 0; b < 2; ++b) {
            const PromptProgress& now = events[i]->prompts[b];
            ASSERT_EQ(now.scaleFraction.size(), 3u);
            for (size_t s = 0; s < 3; ++s) {
                if (i > 0) {
                    EXPECT_GE(now.scaleFraction[s], events[i - 1]->prompts[b].scaleFraction[s]) << i << " " << s;
                }
                EXPECT_EQ(now.scaleTokens[s].size(), static_cast<size_t>(16 >> (2 - s)));   // 64 frames: 16 latent steps / {4, 2, 1}
            }
        }
    }
    for (const PromptProgress& p : events.back()->prompts) {
        for (double f : p.scaleFraction) EXPECT_DOUBLE_EQ(f, 1.0);
        for (const auto& tokens : p.scaleTokens)
            for (int32_t code : tokens) EXPECT_GE(code, 0);
    }
    EXPECT_LT(events.front()->promptFraction(0), 1.0);
}

TEST_F(GeneratorTest, CancellingAfterStepKStopsThereWithNoMotion) {
    Generator generator(model);
    std::atomic<bool> cancel{false};
    int seen = 0;
    const GenerationResult result = generator.generate(
        request({"a person turns around."}, 1.0, 8),
        [&](std::shared_ptr<const GenerationProgress> p) {
            seen = p->step + 1;
            if (seen == 3) cancel = true;
        },
        &cancel);
    EXPECT_EQ(result.status, DecodeStatus::Cancelled);
    EXPECT_EQ(result.stepsCompleted, 3);
    EXPECT_EQ(seen, 3);
    EXPECT_TRUE(result.motions.empty());
    EXPECT_EQ(result.timings.decodingMs, 0.0);
}

TEST_F(GeneratorTest, TheSameSeedGivesTheSameMotionAndAnotherSeedAnotherOne) {
    Generator generator(model);
    GenerationRequest r = request({"a person kicks."});
    const motion::Motion first = generator.generate(r).motions.at(0).motion;
    const motion::Motion again = generator.generate(r).motions.at(0).motion;
    const MotionDifference same = difference(first, again);
    EXPECT_LT(same.rotation, 1e-5);   // the same tokens; float rounding of threaded kernels aside
    EXPECT_LT(same.root, 1e-4);
    r.options.decoding.seed = 12;
    const MotionDifference other = difference(first, generator.generate(r).motions.at(0).motion);
    EXPECT_GT(other.rotation, 1e-3);
}

TEST_F(GeneratorTest, ABatchOfPromptsGivesOneMotionPerPromptAndSample) {
    Generator generator(model);
    const GenerationResult three = generator.generate(request({"a person walks.", "a person runs.", "a person bows."}));
    ASSERT_EQ(three.motions.size(), 3u);
    for (int i = 0; i < 3; ++i) {
        EXPECT_EQ(three.motions[i].prompt, i);
        EXPECT_EQ(three.motions[i].sample, 0);
        EXPECT_EQ(three.motions[i].motion.frameCount(), 32);
    }
    EXPECT_GT(difference(three.motions[0].motion, three.motions[1].motion).rotation, 1e-3);

    GenerationRequest r = request({"a person walks.", "a person runs."});
    r.options.samplesPerPrompt = 2;
    const GenerationResult four = generator.generate(r);
    ASSERT_EQ(four.motions.size(), 4u);
    EXPECT_EQ(four.motions[1].prompt, 0);
    EXPECT_EQ(four.motions[1].sample, 1);
    EXPECT_EQ(four.motions[2].prompt, 1);
    EXPECT_EQ(four.motions[2].sample, 0);
    EXPECT_GT(difference(four.motions[0].motion, four.motions[1].motion).rotation, 1e-3);
}

TEST_F(GeneratorTest, TheRefinerReplacesTheRootTrajectoryAndKeepsThePose) {
    const auto [plain, refined] = offThenOn(request({"a person walks in a circle."}, 2.0), &GenerationOptions::refine);
    EXPECT_FALSE(plain.refined);
    EXPECT_EQ(plain.timings.refinementMs, 0.0);
    EXPECT_TRUE(refined.refined);
    const MotionDifference d = difference(plain.motions.at(0).motion, refined.motions.at(0).motion);
    EXPECT_LT(d.nonRootRotation, 1e-4);   // re-extracted features decode to the same joint rotations
    EXPECT_GT(d.rootXZ, 1e-3);            // the trajectory comes from the refiner's XZ velocity
}

TEST_F(GeneratorTest, PlantingHoldsAnklesStillAndChangesOnlyTheLegs) {
    // The tiny model's contact dims decode to 1 everywhere: both feet down throughout.
    const auto dir = test::writeTinyModel(test::scratchDir() / "planted");
    const auto statsFile = model::ModelDirectory(dir).file(model::ModelPart::Stats);
    const features::FeatureStats stats = features::FeatureStats::load(statsFile);
    std::vector<float> mean = stats.mean(), stddev = stats.stddev();
    for (int d = stats.layout().contactOffset(); d < stats.layout().dim(); ++d) {
        mean[static_cast<size_t>(d)] = 1.0f;
        stddev[static_cast<size_t>(d)] = 1e-3f;
    }
    features::FeatureStats(stats.layout(), mean, stddev, stats.frames()).save(statsFile);
    model = std::make_shared<model::MotionModel>(model::MotionModel::load(dir));
    const auto [raw, planted] = offThenOn(request({"a person walks forward."}, 3.0), &GenerationOptions::plantFeet);
    EXPECT_FALSE(raw.feetPlanted);
    EXPECT_TRUE(planted.feetPlanted);
    const motion::Motion& a = raw.motions.at(0).motion;
    const motion::Motion& b = planted.motions.at(0).motion;
    const timeline::FootPlanter planter(model->codec().skeleton());
    std::vector<bool> leg(static_cast<size_t>(a.jointCount()), false);
    for (int side = 0; side < 2; ++side)
        for (int j = planter.ankle(side), k = 0; k < 3; j = a.skeleton().parent(j), ++k) leg[static_cast<size_t>(j)] = true;
    int held = 0;
    for (int t = 0; t < a.frameCount(); ++t) {
        EXPECT_LT(glm::length(a.rootPosition(t) - b.rootPosition(t)), 1e-5f) << t;
        for (int j = 0; j < a.jointCount(); ++j)
            if (!leg[static_cast<size_t>(j)]) {
                EXPECT_GT(std::abs(glm::dot(a.localRotation(t, j), b.localRotation(t, j))), 1.0f - 1e-6f) << t << " " << j;
            }
        if (t == 0) continue;
        const motion::GlobalPose before = motion::forwardKinematics(b, t - 1), now = motion::forwardKinematics(b, t);
        const motion::GlobalPose rawBefore = motion::forwardKinematics(a, t - 1), rawNow = motion::forwardKinematics(a, t);
        for (int side = 0; side < 2; ++side) {
            const int ankle = planter.ankle(side);
            const float moved = glm::length(now.positions[ankle] - before.positions[ankle]);
            const float rawMoved = glm::length(rawNow.positions[ankle] - rawBefore.positions[ankle]);
            if (moved < 1e-2f && rawMoved > 0.1f) ++held;   // still where the raw foot slid
        }
    }
    EXPECT_GT(held, 0) << "no frame where planting held a sliding foot";
}

TEST_F(GeneratorTest, APromptIsReadInTheWordsOfTheModelsCaptionsWhenItHasThem) {
    if (!lexicon::WordNet::instance()) GTEST_SKIP() << "WordNet's data is not installed (Debian wordnet-base)";
    Generator literal(model);
    EXPECT_EQ(literal.model().reworder(), nullptr);   // no caption_words.txt
    EXPECT_TRUE(literal.generate(request({"a person strolls"})).readings.front().swaps.empty());

    const std::filesystem::path dir = model->directory().path();
    lexicon::CaptionVocabulary::fromCaptions(std::vector<std::string>(20, "a person walks"))
        .save(model::ModelDirectory(dir).file(model::ModelPart::CaptionWords));
    Generator reworded(std::make_shared<model::MotionModel>(model::MotionModel::load(dir)));
    const GenerationResult r = reworded.generate(request({"a person strolls"}));
    ASSERT_EQ(r.readings.size(), 1u);
    EXPECT_EQ(r.readings[0].text, "a person walks");
    ASSERT_EQ(r.readings[0].swaps.size(), 1u);
    // The text encoder got the reworded prompt: the motion is the one of the captions' wording.
    const GenerationResult same = literal.generate(request({"a person walks"}));
    EXPECT_LT(difference(r.motions[0].motion, same.motions[0].motion).rotation, 1e-5);
    GenerationRequest off = request({"a person strolls"});
    off.options.rewordPrompts = false;
    const GenerationResult asWritten = reworded.generate(off);
    EXPECT_EQ(asWritten.readings[0].text, "a person strolls");
    EXPECT_TRUE(asWritten.readings[0].swaps.empty());
}

TEST_F(GeneratorTest, WhatAPromptSaysAboutTheSettingIsLeftOutBeforeTheTextEncoderReadsIt) {
    if (!lexicon::WordNet::instance()) GTEST_SKIP() << "WordNet's data is not installed (Debian wordnet-base)";
    Generator generator(model);
    const GenerationResult r = generator.generate(request({"a person in a red coat walks along the dark alley"}));
    ASSERT_EQ(r.readings.size(), 1u);
    EXPECT_EQ(r.readings[0].text, "A person walks.");
    EXPECT_EQ(r.readings[0].dropped, (std::vector<std::string>{"in a red coat", "along the dark alley"}));
    // The text encoder got the condensed prompt.
    const GenerationResult same = generator.generate(request({"A person walks."}));
    EXPECT_LT(difference(r.motions[0].motion, same.motions[0].motion).rotation, 1e-5);
    GenerationRequest off = request({"a person in a red coat walks"});
    off.options.condensePrompts = false;
    const GenerationResult asWritten = generator.generate(off);
    EXPECT_EQ(asWritten.readings[0].text, "a person in a red coat walks");
    EXPECT_TRUE(asWritten.readings[0].dropped.empty());
}

TEST_F(GeneratorTest, EmptyPromptsAndBadOptionsAreClearErrors) {
    Generator generator(model);
    EXPECT_THROW(generator.generate(request({})), Error);
    try {
        generator.generate(request({"a person walks.", "  "}));
        ADD_FAILURE() << "no error";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("prompt 2"), std::string::npos) << e.what();
    }
    GenerationRequest r = request({"a person walks."});
    r.options.samplesPerPrompt = 0;
    EXPECT_THROW(generator.generate(r), Error);
    r = request({"a person walks."});
    r.options.decoding.steps = 0;
    EXPECT_THROW(generator.generate(r), Error);
}

}  // namespace
}  // namespace momask::generate
