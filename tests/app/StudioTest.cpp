// Runs momask-studio under Xvfb as a user would and looks at what it draws.
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <stb_image.h>

#include "TestData.h"
#include "engine/SyntheticMotion.h"
#include "engine/character/CharacterBuilder.h"
#include "engine/character/GltfWriter.h"
#include "engine/motion/Bvh.h"
#include "engine/timeline/ProjectFile.h"

namespace {

struct Image {
    int width = 0, height = 0;
    std::vector<unsigned char> rgb;
    const unsigned char* at(int x, int y) const { return &rgb[(static_cast<size_t>(y) * width + x) * 3]; }
};

Image loadPng(const std::filesystem::path& path) {
    Image img;
    int channels = 0;
    unsigned char* data = stbi_load(path.c_str(), &img.width, &img.height, &channels, 3);
    if (!data) return img;
    img.rgb.assign(data, data + static_cast<size_t>(img.width) * img.height * 3);
    stbi_image_free(data);
    return img;
}

int runStudio(const std::string& args, const std::filesystem::path& log) {
    // xvfb-run's own temporary folder in the test's folder: its clean-up then races with no other test.
    const std::string cmd = "TMPDIR='" + log.parent_path().string() + "' xvfb-run -a -s '-screen 0 1280x720x24' '" MOMASK_STUDIO_EXE "' " +
                            args + " > '" + log.string() + "' 2>&1";
    return std::system(cmd.c_str());
}

// Pixels of the stick figure's colour (orange: red high, blue low) inside a rectangle.
int figurePixels(const Image& img, int x0, int y0, int x1, int y1) {
    int n = 0;
    for (int y = y0; y < y1; ++y)
        for (int x = x0; x < x1; ++x) {
            const unsigned char* p = img.at(x, y);
            if (p[0] > 180 && p[1] > 100 && p[1] < 200 && p[2] < 110) ++n;
        }
    return n;
}

// Pixels of the mannequin's light grey-blue (brighter than the grid, not orange) inside a rectangle.
int characterPixels(const Image& img, int x0, int y0, int x1, int y1) {
    int n = 0;
    for (int y = y0; y < y1; ++y)
        for (int x = x0; x < x1; ++x) {
            const unsigned char* p = img.at(x, y);
            if (p[0] > 150 && p[1] > 150 && p[2] > 150 && std::abs(p[0] - p[2]) < 45) ++n;
        }
    return n;
}

int differingPixels(const Image& a, const Image& b) {
    int n = 0;
    for (size_t i = 0; i + 2 < a.rgb.size(); i += 3)
        if (std::abs(a.rgb[i] - b.rgb[i]) + std::abs(a.rgb[i + 1] - b.rgb[i + 1]) + std::abs(a.rgb[i + 2] - b.rgb[i + 2]) > 30) ++n;
    return n;
}

}  // namespace

TEST(Studio, OpensAndClosesCleanly) {
    const auto dir = momask::test::scratchDir();
    EXPECT_EQ(runStudio("--quit-after-frames 10 --size 1280x720", dir / "log.txt"), 0);
}

TEST(Studio, ScreenshotShowsTheFigureAndItMoves) {
    const auto dir = momask::test::scratchDir();
    const auto character = momask::test::bandaiLikeCharacter();
    momask::motion::writeBvh(momask::test::walkingMotion(character, 90, 30.0f), dir / "walk.bvh");
    const std::string open = "--open '" + (dir / "walk.bvh").string() + "' --size 1280x720 ";
    ASSERT_EQ(runStudio(open + "--frame 0 --screenshot '" + (dir / "a.png").string() + "'", dir / "a.txt"), 0);
    ASSERT_EQ(runStudio(open + "--frame 45 --screenshot '" + (dir / "b.png").string() + "'", dir / "b.txt"), 0);
    const Image a = loadPng(dir / "a.png"), b = loadPng(dir / "b.png");
    ASSERT_EQ(a.width, 1280);
    ASSERT_EQ(a.height, 720);
    // The viewport is the centre of the window, between the side panels and above the timeline.
    EXPECT_GT(figurePixels(a, 320, 40, 960, 560), 200) << "no stick figure drawn in the viewport";
    EXPECT_GT(characterPixels(a, 320, 40, 960, 560), 3000) << "no skinned character drawn in the viewport";
    EXPECT_GT(differingPixels(a, b), 100) << "frames 0 and 45 of a walk look the same";
}

TEST(Studio, BadFileIsAnErrorNotACrash) {
    const auto dir = momask::test::scratchDir();
    {
        std::FILE* f = std::fopen((dir / "broken.bvh").c_str(), "w");
        std::fputs("HIERARCHY\nROOT Hips\n{\n  OFFSET 0 0\n", f);
        std::fclose(f);
    }
    const int rc = runStudio("--open '" + (dir / "broken.bvh").string() + "' --screenshot '" + (dir / "c.png").string() + "'",
                             dir / "log.txt");
    EXPECT_NE(rc, 0) << "a screenshot of a broken file must report failure";
    EXPECT_TRUE(std::filesystem::exists(dir / "c.png")) << "the app must still render (and not crash)";
}

// The same path as the Generate button (StudioApp::startGeneration on the worker) with the shipped
// default model: the generated figure is drawn in the viewport, it moves, and the progress panel
// shows the finished decoding.
TEST(Studio, GeneratesFromAPromptAndShowsTheMotion) {
    const auto dir = momask::test::scratchDir();
    const std::string gen = "--size 1280x720 --prompt 'a person walks forward' --seconds 3 --seed 2 ";
    ASSERT_EQ(runStudio(gen + "--frame 0 --screenshot '" + (dir / "a.png").string() + "'", dir / "a.txt"), 0);
    ASSERT_EQ(runStudio(gen + "--frame 60 --screenshot '" + (dir / "b.png").string() + "'", dir / "b.txt"), 0);
    const Image a = loadPng(dir / "a.png"), b = loadPng(dir / "b.png");
    ASSERT_EQ(a.width, 1280);
    EXPECT_GT(figurePixels(a, 380, 40, 1000, 560), 200) << "no generated figure in the viewport";
    EXPECT_GT(characterPixels(a, 380, 40, 1000, 560), 3000) << "no skinned character for the generated motion";
    EXPECT_GT(differingPixels(a, b), 100) << "frames 0 and 60 of a generated walk look the same";
}

TEST(Studio, MissingModelIsANotificationNotACrash) {
    const auto dir = momask::test::scratchDir();
    const int rc = runStudio("--model '" + (dir / "none").string() + "' --prompt 'a person waves' --screenshot '" +
                                 (dir / "c.png").string() + "'",
                             dir / "log.txt");
    EXPECT_NE(rc, 0) << "a scripted generation that fails must report failure";
    EXPECT_TRUE(std::filesystem::exists(dir / "c.png")) << "the app must still render";
}

// A user's skinned glTF character (here a CMU-layout mannequin in metres, written by our glTF
// writer) is driven by a Bandai-layout motion through the guessed joint mapping.
TEST(Studio, UserGltfCharacterFollowsTheMotion) {
    const auto dir = momask::test::scratchDir();
    const auto bandai = momask::test::bandaiLikeCharacter();
    momask::motion::writeBvh(momask::test::walkingMotion(bandai, 90, 30.0f), dir / "walk.bvh");
    momask::character::writeGlb(momask::character::buildCharacter(momask::test::cmuLikeCharacter().skeleton), dir / "cmu.glb");
    const std::string open = "--open '" + (dir / "walk.bvh").string() + "' --character '" + (dir / "cmu.glb").string() +
                             "' --overlay --size 1280x720 ";
    ASSERT_EQ(runStudio(open + "--frame 0 --screenshot '" + (dir / "a.png").string() + "'", dir / "a.txt"), 0);
    ASSERT_EQ(runStudio(open + "--frame 40 --screenshot '" + (dir / "b.png").string() + "'", dir / "b.txt"), 0);
    const Image a = loadPng(dir / "a.png"), b = loadPng(dir / "b.png");
    EXPECT_GT(characterPixels(a, 320, 40, 960, 560), 3000) << "the user's character is not drawn";
    EXPECT_GT(differingPixels(a, b), 300) << "the user's character does not move with the walk";
}

TEST(Studio, BrokenCharacterFileIsAnErrorNotACrash) {
    const auto dir = momask::test::scratchDir();
    std::FILE* f = std::fopen((dir / "broken.glb").c_str(), "w");
    std::fputs("glTF not really", f);
    std::fclose(f);
    const int rc = runStudio("--character '" + (dir / "broken.glb").string() + "' --screenshot '" + (dir / "c.png").string() + "'",
                             dir / "log.txt");
    EXPECT_NE(rc, 0);
    EXPECT_TRUE(std::filesystem::exists(dir / "c.png"));
}

// A saved three-clip project opens on the timeline: the strip is drawn in the bottom panel and the
// character plays the rendered track.
TEST(Studio, ProjectOpensOnTheTimeline) {
    const auto dir = momask::test::scratchDir();
    const auto c = momask::test::bandaiLikeCharacter();
    momask::timeline::Project project;
    for (const auto& m : {momask::test::walkingMotion(c, 60, 30.0f), momask::test::wavingMotion(c, 60, 30.0f),
                          momask::test::walkingMotion(c, 60, 30.0f)})
        project.timeline.add(momask::timeline::Clip::fromMotion(std::make_shared<const momask::motion::Motion>(m), "clip"));
    momask::timeline::saveProject(project, dir / "three.momask");
    ASSERT_EQ(runStudio("--project '" + (dir / "three.momask").string() + "' --frame 70 --size 1280x720 --screenshot '" +
                            (dir / "t.png").string() + "'",
                        dir / "t.txt"),
              0);
    const Image img = loadPng(dir / "t.png");
    EXPECT_GT(characterPixels(img, 320, 40, 960, 480), 3000) << "the timeline's motion is not on the character";
    int stripPixels = 0;   // the clip boxes: saturated blue / green / brown blocks near the bottom
    for (int y = 500; y < 720; ++y)
        for (int x = 0; x < 1280; ++x) {
            const unsigned char* p = img.at(x, y);
            if ((p[2] > 150 && p[0] < 100) || (p[1] > 120 && p[0] < 110 && p[2] < 120)) ++stripPixels;
        }
    EXPECT_GT(stripPixels, 5000) << "no timeline strip";
}

// The annotation window over a folder of takes: its first take plays in the viewport beside it.
TEST(Studio, AnnotationWindowPlaysTheFirstTake) {
    const auto dir = momask::test::scratchDir();
    std::filesystem::create_directories(dir / "takes");
    momask::motion::writeBvh(momask::test::walkingMotion(momask::test::bandaiLikeCharacter(), 90, 30.0f), dir / "takes" / "walk.bvh");
    const std::string args = "--size 1280x720 --frame 30 --finetune-window --annotate '" + (dir / "takes").string() + "' ";
    ASSERT_EQ(runStudio(args + "--screenshot '" + (dir / "a.png").string() + "'", dir / "a.txt"), 0);
    const Image a = loadPng(dir / "a.png");
    ASSERT_EQ(a.width, 1280);
    EXPECT_GT(figurePixels(a, 580, 40, 960, 560) + characterPixels(a, 580, 40, 960, 560), 1000) << "the take is not playing";
    EXPECT_NE(runStudio("--annotate '" + (dir / "takes" / "walk.bvh").string() + "' --screenshot '" + (dir / "b.png").string() + "'",
                        dir / "b.txt"),
              0)
        << "a file is not a folder of takes";
}
