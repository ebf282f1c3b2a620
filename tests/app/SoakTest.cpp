// The soak script (`momask-studio --soak`, app/studio/SoakRun.h, docs/SOAK.md) on the tiny random
// model under Xvfb: a dozen generations and inpaints with cancels, fine-tune cancels, and the model
// folder deleted and truncated under the running app.
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <nlohmann/json.hpp>

#include "TestData.h"
#include "engine/SyntheticMotion.h"
#include "engine/motion/Bvh.h"
#include "model/GeneratorTestModel.h"

namespace {

namespace fs = std::filesystem;

std::string readText(const fs::path& file) {
    std::ifstream in(file);
    return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

// Exit status of momask-studio with `args` under Xvfb; its output goes to `log`.
int runStudio(const std::string& args, const fs::path& log) {
    // xvfb-run's own temporary folder in the test's folder: its clean-up then races with no other test.
    const std::string cmd = "TMPDIR='" + log.parent_path().string() + "' xvfb-run -a -s '-screen 0 1280x720x24' '" MOMASK_STUDIO_EXE "' " +
                            args + " > '" + log.string() + "' 2>&1";
    const int status = std::system(cmd.c_str());
    return WIFEXITED(status) ? WEXITSTATUS(status) : 128;
}

// Three walking takes with captions, in the plain layout the fine-tune reads.
fs::path writeTakes(const fs::path& dir) {
    fs::create_directories(dir);
    const auto character = momask::test::bandaiLikeCharacter();
    for (int i = 0; i < 3; ++i) {
        const std::string name = "walk_" + std::to_string(i);
        momask::motion::writeBvh(momask::test::walkingMotion(character, 150 + 30 * i, 30.0f), dir / (name + ".bvh"));
        std::ofstream(dir / (name + ".txt")) << "a person walks forward\n";
    }
    return dir;
}

}  // namespace

TEST(Soak, CancelsAndALostModelFolderLeaveTheAppWorking) {
    const fs::path dir = momask::test::scratchDir();
    const fs::path model = momask::test::writeTinyModel(dir / "model");
    const fs::path takes = writeTakes(dir / "takes");
    const fs::path out = dir / "soak.json";
    // The smallest window and one fine-tune: on software OpenGL the UI's frames take the cores from the
    // workers (nice 10), and a cancelled fine-tune still validates and measures its model, which a
    // busy machine stretches from about a second to minutes (docs/SOAK.md).
    const int rc = runStudio("--size 320x240 --model '" + model.string() + "' --soak '" + out.string() +
                                 "' --soak-rounds 12 --soak-cancels 4 --soak-seed 5 --soak-finetune-data '" + takes.string() +
                                 "' --soak-finetune-cancels 1 --soak-finetune-max-delay 1 --soak-model-loss",
                             dir / "log.txt");
    const std::string log = readText(dir / "log.txt");
    ASSERT_TRUE(fs::exists(out)) << log;
    const nlohmann::json j = nlohmann::json::parse(readText(out));
    EXPECT_EQ(rc, 0) << log << j.dump(2);
    EXPECT_TRUE(j.at("passed").get<bool>()) << j.dump(2);
    EXPECT_TRUE(j.at("errors").empty()) << j.at("errors").dump(2);

    EXPECT_EQ(j.at("rounds").get<int>(), 12);
    EXPECT_GE(j.at("rounds_by_kind").at("inpaint").get<int>(), 1);
    EXPECT_GE(j.at("generations_finished").get<int>(), 8) << "only the 4 cancelled rounds may end otherwise";
    const nlohmann::json& c = j.at("cancels");
    EXPECT_GE(c.at("generate").at("tried").get<int>(), 1);
    EXPECT_GE(c.at("inpaint").at("tried").get<int>(), 1);
    EXPECT_EQ(c.at("generate").at("tried").get<int>() + c.at("inpaint").at("tried").get<int>(), 4);
    for (const char* kind : {"generate", "inpaint", "finetune"}) {
        const nlohmann::json& k = c.at(kind);
        EXPECT_EQ(k.at("failed").get<int>(), 0) << kind;
        EXPECT_EQ(k.at("cancelled").get<int>() + k.at("finished").get<int>(), k.at("tried").get<int>()) << kind;
    }
    EXPECT_GE(c.at("generate").at("cancelled").get<int>() + c.at("inpaint").at("cancelled").get<int>(), 1)
        << "a cancel in the frame the job starts always takes effect";
    EXPECT_EQ(c.at("finetune").at("tried").get<int>(), 1);
    EXPECT_EQ(c.at("finetune").at("cancelled").get<int>(), 1) << "100000 steps never complete first";
    EXPECT_EQ(c.at("finetune").at("output_absent").get<int>() + c.at("finetune").at("output_complete").get<int>(), 1);
    EXPECT_LT(j.at("max_cancel_latency_ms").get<double>(), 30000.0);
    EXPECT_GT(j.at("memory").at("rss_mb_at_baseline").get<double>(), 0.0);

    const nlohmann::json& loss = j.at("model_loss");
    EXPECT_TRUE(loss.at("passed").get<bool>()) << loss.dump(2);
    int failures = 0;
    for (const nlohmann::json& step : loss.at("steps"))
        if (step.at("expected") == "failed") {
            ++failures;
            EXPECT_EQ(step.at("outcome"), "failed") << step.dump();
            EXPECT_NE(step.at("notification").get<std::string>().find("failed"), std::string::npos) << step.dump();
        }
    EXPECT_GE(failures, 8) << "deleted weights, deleted folder, a fine-tune of it, and every truncated file";
    ASSERT_FALSE(loss.at("steps").empty());
    EXPECT_EQ(loss.at("steps").back().at("outcome"), "finished") << "the app generates again on the original model";
}

// A session whose every generation fails is a failed soak, with the reasons in its report.
TEST(Soak, FailingGenerationsFailTheSoak) {
    const fs::path dir = momask::test::scratchDir();
    const fs::path out = dir / "soak.json";
    const int rc = runStudio("--size 320x240 --model '" + (dir / "none").string() + "' --soak '" + out.string() + "' --soak-rounds 3",
                             dir / "log.txt");
    EXPECT_EQ(rc, 1) << readText(dir / "log.txt");
    ASSERT_TRUE(fs::exists(out));
    const nlohmann::json j = nlohmann::json::parse(readText(out));
    EXPECT_FALSE(j.at("passed").get<bool>());
    EXPECT_EQ(j.at("generations_finished").get<int>(), 0);
    EXPECT_GE(j.at("errors").size(), 3u) << j.dump(2);
}
