// Drives the `momask` command line as a user would: exit codes, one-line errors, printed results.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "TestData.h"
#include "engine/character/GltfReader.h"
#include "engine/SyntheticMotion.h"
#include "engine/motion/Bvh.h"

namespace {

struct CliRun {
    int exitCode = 0;
    std::string out;   // stdout and stderr together
};

CliRun runMomask(const std::string& args) {
    const std::string cmd = "'" MOMASK_CLI_EXE "' " + args + " 2>&1";
    CliRun r;
    FILE* pipe = popen(cmd.c_str(), "r");
    char buffer[4096];
    size_t n;
    while ((n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0) r.out.append(buffer, n);
    const int status = pclose(pipe);
    r.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    return r;
}

int lines(const std::string& s) {
    int n = 0;
    for (char c : s) n += c == '\n';
    return n;
}

}  // namespace

TEST(Cli, HelpOnEveryCommand) {
    for (const std::string cmd : {"", "bvh", "bvh info", "bvh roundtrip", "bvh retarget", "dataset", "dataset build", "dataset captions",
                                  "train", "train tokenizer", "train transformer", "train refiner", "generate", "eval",
                                  "eval prompts", "eval tokenizer", "bench", "bench dataset", "bench generate", "character",
                                  "character build", "character info", "export", "timeline", "timeline build",
                                  "timeline report", "inpaint", "rewrite"}) {
        const CliRun r = runMomask(cmd + " --help");
        EXPECT_EQ(r.exitCode, 0) << cmd;
        EXPECT_NE(r.out.find("Usage"), std::string::npos) << cmd << ": " << r.out;
    }
}

TEST(Cli, BrokenBvhIsOneClearLine) {
    const auto dir = momask::test::scratchDir();
    std::ofstream(dir / "bad.bvh") << "HIERARCHY\nROOT Hips\n{\n  OFFSET 0 0 0\n  CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation\n";
    const CliRun r = runMomask("bvh info '" + (dir / "bad.bvh").string() + "'");
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_EQ(lines(r.out), 1) << r.out;
    EXPECT_NE(r.out.find("bad.bvh:"), std::string::npos) << r.out;
}

TEST(Cli, RewriteAgainstNoServerIsOneLineNamingTheUrl) {
    const CliRun r = runMomask("rewrite 'guy waves' --base-url http://127.0.0.1:9/v1 --timeout 2");
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_EQ(lines(r.out), 1) << r.out;
    EXPECT_NE(r.out.find("http://127.0.0.1:9/v1/chat/completions"), std::string::npos) << r.out;
    EXPECT_NE(runMomask("rewrite x --base-url https://api.example.com/v1").out.find("https is not supported"), std::string::npos);
}

TEST(Cli, MissingFileAndUnknownCommandFail) {
    EXPECT_NE(runMomask("bvh info /nonexistent/file.bvh").exitCode, 0);
    EXPECT_NE(runMomask("frobnicate").exitCode, 0);
}

TEST(Cli, InfoAndRoundTripOfASyntheticTake) {
    const auto dir = momask::test::scratchDir();
    const auto character = momask::test::bandaiLikeCharacter();
    momask::motion::writeBvh(momask::test::walkingMotion(character, 120, 30.0f), dir / "walk.bvh");
    const CliRun info = runMomask("bvh info '" + (dir / "walk.bvh").string() + "'");
    ASSERT_EQ(info.exitCode, 0) << info.out;
    EXPECT_NE(info.out.find("frames 120 at 30 fps"), std::string::npos) << info.out;
    EXPECT_NE(info.out.find("root 'Hips'"), std::string::npos) << info.out;

    const CliRun rt = runMomask("bvh roundtrip '" + (dir / "walk.bvh").string() + "' '" + (dir / "out.bvh").string() + "'");
    ASSERT_EQ(rt.exitCode, 0) << rt.out;
    double maxCm = -1, meanCm = -1;
    const size_t at = rt.out.find("max ");
    ASSERT_NE(at, std::string::npos) << rt.out;
    std::sscanf(rt.out.c_str() + at, "max %lf cm", &maxCm);
    std::sscanf(rt.out.c_str() + rt.out.find("mean "), "mean %lf cm", &meanCm);
    EXPECT_GE(maxCm, 0.0);
    EXPECT_LT(maxCm, 0.5);
    EXPECT_LT(meanCm, 0.1);
    EXPECT_TRUE(std::filesystem::exists(dir / "out.bvh"));
}

TEST(Cli, DatasetBuildAndCaptionsOnAPlainFolder) {
    const auto dir = momask::test::scratchDir();
    const auto character = momask::test::bandaiLikeCharacter();
    std::filesystem::create_directories(dir / "takes" / "mine");
    for (int i = 0; i < 3; ++i) {
        const std::string stem = "walk_" + std::to_string(i);
        momask::motion::writeBvh(momask::test::walkingMotion(character, 150, 30.0f), dir / "takes" / "mine" / (stem + ".bvh"));
        std::ofstream(dir / "takes" / "mine" / (stem + ".txt")) << "a person walks forward at an easy pace\nsomeone strolls ahead\n";
    }
    const CliRun built = runMomask("dataset build --root '" + (dir / "takes").string() + "' --out '" + (dir / "ds").string() + "'");
    ASSERT_EQ(built.exitCode, 0) << built.out;
    EXPECT_NE(built.out.find("clips            6 (3 originals + 3 mirrored)"), std::string::npos) << built.out;
    const CliRun again = runMomask("dataset build --root '" + (dir / "takes").string() + "' --out '" + (dir / "ds").string() + "'");
    EXPECT_NE(again.out.find("loaded from cache"), std::string::npos) << again.out;

    const CliRun caps = runMomask("dataset captions mine/walk_1 --data '" + (dir / "ds").string() + "'");
    ASSERT_EQ(caps.exitCode, 0) << caps.out;
    EXPECT_NE(caps.out.find("[human] someone strolls ahead"), std::string::npos) << caps.out;
    EXPECT_NE(runMomask("dataset captions nope --data '" + (dir / "ds").string() + "'").exitCode, 0);
}

// The shipped default model (assets/models/default), found next to the build tree's executable.
TEST(Cli, GenerateWithTheDefaultModelWritesAReadableBvhOfTheAskedLength) {
    const auto dir = momask::test::scratchDir();
    const std::string out = (dir / "wave.bvh").string();
    const CliRun gen = runMomask("generate 'a person waves with the right hand' --seconds 2 --steps 4 --seed 3 --threads 2 -o '" + out + "'");
    ASSERT_EQ(gen.exitCode, 0) << gen.out;
    EXPECT_NE(gen.out.find("64 frames (2.13 s at 30 fps), 4 steps"), std::string::npos) << gen.out;
    EXPECT_NE(gen.out.find("step 4/4  scale0 100%  scale1 100%  scale2 100%"), std::string::npos) << gen.out;
    const momask::motion::Motion m = momask::motion::readBvh(out);
    EXPECT_EQ(m.frameCount(), 64);
    EXPECT_EQ(m.skeleton().jointCount(), 21);

    const CliRun zero = runMomask("generate 'a walk' --seconds 0 -o '" + out + "'");
    EXPECT_NE(zero.exitCode, 0);
    EXPECT_NE(zero.out.find("--seconds"), std::string::npos) << zero.out;
    const CliRun noModel = runMomask("generate 'a walk' --seconds 2 --model '" + (dir / "none").string() + "' -o '" + out + "'");
    EXPECT_EQ(noModel.exitCode, 1);
    EXPECT_EQ(lines(noModel.out), 1) << noModel.out;
    EXPECT_NE(noModel.out.find((dir / "none").string()), std::string::npos) << noModel.out;
}

TEST(Cli, EvalPromptsMeasuresEveryMotionAndWritesAReport) {
    const auto dir = momask::test::scratchDir();
    std::ofstream(dir / "checks.json") << R"([{"prompt": "a person walks forward", "seconds": 2, "expect": {"moves": true}}])";
    const std::string report = (dir / "report.md").string();
    const CliRun r = runMomask("eval prompts '" + (dir / "checks.json").string() + "' --samples 2 --steps 4 --threads 2 --report '" +
                               report + "'");
    ASSERT_EQ(r.exitCode, 0) << r.out;
    EXPECT_NE(r.out.find("/2 obey  \"a person walks forward\" (moves yes)"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("of 2 motions obey their prompt"), std::string::npos) << r.out;
    std::ifstream in(report);
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    EXPECT_NE(text.find("| 1 | a person walks forward | 2 | moves yes |"), std::string::npos) << text;

    // With a category, without the root refiner, and the verdicts as JSON.
    std::ofstream(dir / "walk.json") << R"([{"prompt": "a person walks forward", "seconds": 2, "category": "walk", "expect": {"moves": true, "gait": "walk"}}])";
    const std::string json = (dir / "verdicts.json").string();
    const CliRun raw = runMomask("eval prompts '" + (dir / "walk.json").string() + "' --samples 2 --steps 4 --threads 2 --no-refine --json '" +
                                 json + "'");
    ASSERT_EQ(raw.exitCode, 0) << raw.out;
    EXPECT_NE(raw.out.find("(moves yes, gait walk)  [walk]"), std::string::npos) << raw.out;
    EXPECT_NE(raw.out.find("| category | prompts | motions obey |"), std::string::npos) << raw.out;
    EXPECT_NE(raw.out.find("| walk | 1 | "), std::string::npos) << raw.out;
    std::ifstream jsonIn(json);
    const nlohmann::json verdicts = nlohmann::json::parse(jsonIn);
    EXPECT_EQ(verdicts["refined"], false);
    EXPECT_EQ(verdicts["motions"], 2);
    ASSERT_EQ(verdicts["checks"].size(), 1u);
    EXPECT_EQ(verdicts["checks"][0]["category"], "walk");
    ASSERT_EQ(verdicts["checks"][0]["samples"].size(), 2u);
    EXPECT_EQ(verdicts["checks"][0]["samples"][0]["criteria"][0]["name"], "moves");
    EXPECT_TRUE(verdicts["checks"][0]["samples"][0]["facts"].contains("foot_skate_cm_s"));
    EXPECT_EQ(verdicts["categories"][0]["category"], "walk");

    std::ofstream(dir / "bad.json") << R"([{"prompt": "x", "seconds": 2, "expect": {"turn": "up"}}])";
    const CliRun bad = runMomask("eval prompts '" + (dir / "bad.json").string() + "'");
    EXPECT_NE(bad.exitCode, 0);
    EXPECT_NE(bad.out.find("bad.json: entry 1: expect: field 'turn'"), std::string::npos) << bad.out;
}

// The shipped default character is what `momask character build` makes from the documented pose
// (assets/characters/README.md), within float noise of another machine's libm.
TEST(Cli, CharacterBuildReproducesTheShippedCharacter) {
    MOMASK_REQUIRE_MOCAP(mocap);
    const auto dir = momask::test::scratchDir();
    const auto pose = mocap / "bandai-namco" / "dataset-1" / "data" / "dataset-1_bow_normal_001.bvh";
    const CliRun r = runMomask("character build --pose '" + pose.string() + "' --frame 0 -o '" + (dir / "default.glb").string() + "'");
    ASSERT_EQ(r.exitCode, 0) << r.out;
    const auto built = momask::character::readGltf(dir / "default.glb");
    const auto shipped = momask::character::readGltf(momask::test::assetsDir() / "characters" / "default.glb");
    ASSERT_EQ(built.vertexCount(), shipped.vertexCount());
    ASSERT_EQ(built.jointNames, shipped.jointNames);
    float worst = 0.0f;
    for (int v = 0; v < built.vertexCount(); ++v) worst = std::max(worst, glm::distance(built.positions[v], shipped.positions[v]));
    EXPECT_LT(worst, 1e-2f) << "cm; rebuild assets/characters/default.glb with the command in its README";
    EXPECT_EQ(built.joints, shipped.joints);
}

TEST(Cli, CharacterInfoNamesTheBodyRoles) {
    const CliRun r = runMomask("character info '" + (momask::test::assetsDir() / "characters" / "default.glb").string() + "'");
    ASSERT_EQ(r.exitCode, 0) << r.out;
    EXPECT_NE(r.out.find("21 joints"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("left thigh       UpperLeg_L"), std::string::npos) << r.out;
    const CliRun bad = runMomask("character info '" + (momask::test::assetsDir() / "characters" / "README.md").string() + "'");
    EXPECT_NE(bad.exitCode, 0);
    EXPECT_NE(bad.out.find("README.md"), std::string::npos) << bad.out;
}

// Issue 6's headless path with the shipped model: three generated clips joined by the model's
// in-betweening, the seams measured, exported to BVH and glb (validated), re-imported.
TEST(Cli, ThreeClipTimelineWithModelInbetweensExportsCleanly) {
    const auto dir = momask::test::scratchDir();
    const std::string project = (dir / "three.momask").string();
    const CliRun built = runMomask("timeline build 'a person walks forward' 'a person stands still and waves with the right hand' "
                                   "'a person jogs forward' --seconds 3 --seed 3 --transition inbetween --window 1 -o '" + project + "'");
    ASSERT_EQ(built.exitCode, 0) << built.out;
    EXPECT_NE(built.out.find("2 windows regenerated by the model"), std::string::npos) << built.out;
    const size_t at = built.out.find("seams vs inside: joint speed");
    ASSERT_NE(at, std::string::npos) << built.out;
    float seam = 0, inside = 0;
    ASSERT_EQ(std::sscanf(built.out.c_str() + at, "seams vs inside: joint speed %f / %f", &seam, &inside), 2) << built.out;
    EXPECT_LT(seam, 1.5f * inside) << "a seam is a visible jump: " << built.out;

    const CliRun bvh = runMomask("export '" + project + "' -o '" + (dir / "three.bvh").string() + "'");
    ASSERT_EQ(bvh.exitCode, 0) << bvh.out;
    const momask::motion::Motion back = momask::motion::readBvh(dir / "three.bvh");
    EXPECT_GT(back.durationSeconds(), 7.0f);
    const CliRun glb = runMomask("export '" + project + "' -o '" + (dir / "three.glb").string() + "' --in-place --foot-cleanup");
    ASSERT_EQ(glb.exitCode, 0) << glb.out;
    MOMASK_EXPECT_VALID_GLTF(dir / "three.glb");
}

TEST(Cli, InpaintKeepsEverythingOutsideTheRange) {
    const auto dir = momask::test::scratchDir();
    ASSERT_EQ(runMomask("generate 'a person walks forward' --seconds 4 --seed 1 -o '" + (dir / "walk.bvh").string() + "'").exitCode, 0);
    const CliRun r = runMomask("inpaint '" + (dir / "walk.bvh").string() + "' 'a person raises both arms' --from 1.5 --to 2.5 -o '" +
                               (dir / "raised.bvh").string() + "'");
    ASSERT_EQ(r.exitCode, 0) << r.out;
    EXPECT_NE(r.out.find("largest change outside the window 0.000000"), std::string::npos) << r.out;
    const CliRun bad = runMomask("inpaint '" + (dir / "walk.bvh").string() + "' 'x' --from 3 --to 9 -o '" + (dir / "bad.bvh").string() + "'");
    EXPECT_NE(bad.exitCode, 0);
    EXPECT_NE(bad.out.find("not inside the clip"), std::string::npos) << bad.out;
}
