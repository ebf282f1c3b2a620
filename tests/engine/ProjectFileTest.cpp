// .momask project files: an exact save/load round trip, load errors that name the file and field,
// atomic saves (a failed save and a SIGKILL mid-save leave the previous file readable), autosave and
// recovery.
#include <gtest/gtest.h>

#include <csignal>
#include <fstream>

#include <sys/wait.h>
#include <unistd.h>

#include "TestData.h"
#include "engine/TimelineFixtures.h"
#include "engine/timeline/Autosave.h"
#include "engine/timeline/ProjectFile.h"
#include "engine/util/AtomicFile.h"
#include "engine/util/Error.h"

namespace momask::timeline {
namespace {

Project sampleProject(int frames = 90) {
    Project p;
    p.timeline = test::walkWaveWalk(TransitionKind::Blend, frames);
    const test::SyntheticCharacter c = test::bandaiLikeCharacter();
    p.timeline.trim(1, 3, frames - 4);
    GenerationSettings s;
    s.prompt = "a person waves with the right hand";
    s.seconds = 3.0f;
    s.seed = 12345678901ull;
    s.steps = 12;
    s.guidance = 4.5f;
    p.timeline.replaceMotion(0, p.timeline.clip(0).motion, s);
    Transition in;
    in.kind = TransitionKind::Inbetween;
    in.windowSeconds = 0.4f;
    in.prompt = "turns to wave";
    in.generated = test::shared(test::sinusoidMotion(c.skeleton, 12, 30.0f, 3));
    p.timeline.setTransition(0, in);
    Transition cut;
    cut.kind = TransitionKind::Cut;
    p.timeline.setTransition(1, cut);
    p.character = CharacterBinding{"characters/robot.glb", 1.0f, {{"pelvis", "Hips"}, {"head_jnt", "Head"}}};
    p.view = {{"camera", {{"yaw", 0.5}, {"distance", 400}}}, {"show_trail", true}};
    return p;
}

void expectSameMotion(const motion::Motion& a, const motion::Motion& b) {
    ASSERT_EQ(a.frameCount(), b.frameCount());
    ASSERT_EQ(a.jointCount(), b.jointCount());
    EXPECT_EQ(a.fps(), b.fps());
    for (int t = 0; t < a.frameCount(); ++t) {
        ASSERT_EQ(a.rootPosition(t), b.rootPosition(t)) << "frame " << t;
        for (int j = 0; j < a.jointCount(); ++j) ASSERT_EQ(a.localRotation(t, j), b.localRotation(t, j)) << "frame " << t << " joint " << j;
    }
}

void expectSameProject(const Project& a, const Project& b) {
    const Timeline &x = a.timeline, &y = b.timeline;
    EXPECT_EQ(x.fps(), y.fps());
    ASSERT_EQ(x.clipCount(), y.clipCount());
    EXPECT_EQ(x.nextIdNumber(), y.nextIdNumber());
    const motion::Skeleton &sx = x.skeleton(), &sy = y.skeleton();
    ASSERT_TRUE(sx.sameAs(sy, 0.0f));
    for (int j = 0; j < sx.jointCount(); ++j) {
        EXPECT_EQ(sx.joint(j).rotationOrder, sy.joint(j).rotationOrder);
        EXPECT_EQ(sx.joint(j).endSite, sy.joint(j).endSite);
    }
    for (int i = 0; i < x.clipCount(); ++i) {
        const Clip &c = x.clip(i), &d = y.clip(i);
        EXPECT_EQ(c.id, d.id);
        EXPECT_EQ(c.name, d.name);
        EXPECT_EQ(c.source, d.source);
        EXPECT_EQ(c.settings, d.settings);
        EXPECT_EQ(c.trimFirst, d.trimFirst);
        EXPECT_EQ(c.trimLast, d.trimLast);
        expectSameMotion(*c.motion, *d.motion);
    }
    for (int i = 0; i + 1 < x.clipCount(); ++i) {
        const Transition &s = x.transition(i), &t = y.transition(i);
        EXPECT_EQ(s.kind, t.kind);
        EXPECT_EQ(s.windowSeconds, t.windowSeconds);
        EXPECT_EQ(s.prompt, t.prompt);
        ASSERT_EQ(static_cast<bool>(s.generated), static_cast<bool>(t.generated));
        if (s.generated) expectSameMotion(*s.generated, *t.generated);
    }
    EXPECT_EQ(a.character, b.character);
    EXPECT_EQ(a.view, b.view);
}

TEST(ProjectFile, SaveLoadRoundTripIsExact) {
    const auto dir = test::scratchDir();
    const Project p = sampleProject();
    saveProject(p, dir / "show.momask");
    const Project q = loadProject(dir / "show.momask");
    expectSameProject(p, q);
    saveProject(q, dir / "again.momask");
    EXPECT_EQ(readFileBytes(dir / "show.momask"), readFileBytes(dir / "again.momask")) << "saving is deterministic";
    std::printf("[project] 3 clips x 90 frames x 21 joints: %zu bytes\n", readFileBytes(dir / "show.momask").size());
    // Renders the same track.
    const RenderedTrack a = p.timeline.render(), b = q.timeline.render();
    expectSameMotion(a.motion, b.motion);

    Project empty;
    saveProject(empty, dir / "empty.momask");
    EXPECT_EQ(loadProject(dir / "empty.momask").timeline.clipCount(), 0);
}

// Saves the sample, lets `edit` change its JSON, and returns loadProject's error.
std::string loadErrorAfter(const std::function<void(nlohmann::json&)>& edit) {
    const auto dir = test::scratchDir();
    nlohmann::json j = projectToJson(sampleProject(30));
    edit(j);
    writeFileAtomically(dir / "project.momask", j.dump());
    return test::errorOf([&] { loadProject(dir / "project.momask"); });
}

TEST(ProjectFile, LoadErrorsNameTheFileAndTheField) {
    std::string e = loadErrorAfter([](nlohmann::json& j) { j["clips"][2]["motion"]["frames"][10].erase(5); });
    EXPECT_NE(e.find("project.momask: clips[2].motion.frames[10]: expected 87 numbers (root xyz + 21 quaternions wxyz), got 86"),
              std::string::npos) << e;
    e = loadErrorAfter([](nlohmann::json& j) { j["clips"][1]["motion"]["frames"][3][7] = "x"; });
    EXPECT_NE(e.find("clips[1].motion.frames[3][7]: expected a number"), std::string::npos) << e;
    e = loadErrorAfter([](nlohmann::json& j) { j["clips"][0]["motion"]["frames"][0][3] = 0, j["clips"][0]["motion"]["frames"][0][4] = 0,
                                                j["clips"][0]["motion"]["frames"][0][5] = 0, j["clips"][0]["motion"]["frames"][0][6] = 0; });
    EXPECT_NE(e.find("clips[0].motion.frames[0]: quaternion 0 (joint 'Hips') has zero length"), std::string::npos) << e;
    e = loadErrorAfter([](nlohmann::json& j) { j.erase("fps"); });
    EXPECT_NE(e.find("project.momask: fps: missing"), std::string::npos) << e;
    e = loadErrorAfter([](nlohmann::json& j) { j["transitions"].erase(1); });
    EXPECT_NE(e.find("transitions: expected 2 transitions for 3 clips, got 1"), std::string::npos) << e;
    e = loadErrorAfter([](nlohmann::json& j) { j["transitions"][1]["kind"] = "wipe"; });
    EXPECT_NE(e.find("transitions[1].kind: unknown transition kind 'wipe'"), std::string::npos) << e;
    e = loadErrorAfter([](nlohmann::json& j) { j["clips"][1]["trim"] = {20, 10}; });
    EXPECT_NE(e.find("clips[1].trim: [20, 10)"), std::string::npos) << e;
    e = loadErrorAfter([](nlohmann::json& j) { j["skeleton"][3]["parent"] = 7; });
    EXPECT_NE(e.find("skeleton: skeleton: joint"), std::string::npos) << e;
    e = loadErrorAfter([](nlohmann::json& j) { j["skeleton"][2].erase("offset"); });
    EXPECT_NE(e.find("skeleton[2].offset: missing"), std::string::npos) << e;
    e = loadErrorAfter([](nlohmann::json& j) { j["version"] = 9; });
    EXPECT_NE(e.find("version: the file is format 9"), std::string::npos) << e;
    e = loadErrorAfter([](nlohmann::json& j) { j["character"]["joint_map"]["pelvis"] = "Pelvis"; });
    EXPECT_NE(e.find("character.joint_map.pelvis: the skeleton has no joint 'Pelvis'"), std::string::npos) << e;
    e = loadErrorAfter([](nlohmann::json& j) { j["clips"][2]["id"] = "clip-1"; });
    EXPECT_NE(e.find("clips[2]: timeline: clip 2"), std::string::npos) << e;
    EXPECT_NE(e.find("id is already used"), std::string::npos) << e;

    // Finite doubles beyond a float, and quaternions whose squared length would overflow (issue 16).
    e = loadErrorAfter([](nlohmann::json& j) { j["clips"][0]["motion"]["fps"] = 1e39; });
    EXPECT_NE(e.find("clips[0].motion.fps: 1e+39 is beyond the range of a 32-bit float"), std::string::npos) << e;
    e = loadErrorAfter([](nlohmann::json& j) { j["clips"][0]["motion"]["fps"] = 1e30 / 1e10; });
    EXPECT_NE(e.find("clips[0].motion.fps: expected 0 < fps <= 1000"), std::string::npos) << e;
    e = loadErrorAfter([](nlohmann::json& j) { j["clips"][0]["motion"]["frames"][0][0] = 1e39; });
    EXPECT_NE(e.find("clips[0].motion.frames[0][0]: "), std::string::npos) << e;
    EXPECT_NE(e.find("32-bit float"), std::string::npos) << e;

    const auto dir = test::scratchDir();
    writeFileAtomically(dir / "huge-number.momask", "1e400");
    e = test::errorOf([&] { loadProject(dir / "huge-number.momask"); });
    EXPECT_NE(e.find("huge-number.momask: not a valid project file"), std::string::npos) << e;
    writeFileAtomically(dir / "broken.momask", "{\"format\": \"momask-project\", \"version\": 1, \"fps\": 3");
    e = test::errorOf([&] { loadProject(dir / "broken.momask"); });
    EXPECT_NE(e.find("broken.momask: not a valid project file"), std::string::npos) << e;
    e = test::errorOf([&] { loadProject(dir / "absent.momask"); });
    EXPECT_NE(e.find("absent.momask"), std::string::npos) << e;
}

// Issue 16: integers were narrowed without a range check (a parent 4294967296 became 0, a trim end
// 4294967298 became 2, a version 2^64 - 1 became -1).
TEST(ProjectFile, IntegersBeyondTheirRangeAreErrorsNotWrappedRound) {
    struct Case {
        std::function<void(nlohmann::json&)> edit;
        std::string expected;
    };
    const Case cases[] = {
        {[](nlohmann::json& j) { j["skeleton"][3]["parent"] = 4294967296ull; },
         "project.momask: skeleton[3].parent: expected an integer in -1..2147483647, got 4294967296"},
        {[](nlohmann::json& j) { j["skeleton"][3]["parent"] = -4294967295ll; }, "skeleton[3].parent: expected an integer in -1..2147483647, got -4294967295"},
        {[](nlohmann::json& j) { j["clips"][0]["trim"][1] = 4294967298ull; }, "clips[0].trim[1]: expected an integer in 0..30, got 4294967298"},
        {[](nlohmann::json& j) { j["clips"][0]["trim"][0] = -4294967295ll; }, "clips[0].trim[0]: expected an integer in 0..30, got -4294967295"},
        {[](nlohmann::json& j) { j["next_clip_number"] = 4294967297ull; }, "next_clip_number: expected an integer in 1..2147483647, got 4294967297"},
        {[](nlohmann::json& j) { j["version"] = 18446744073709551615ull; }, "version: expected an integer in 1..2147483647, got 18446744073709551615"},
        {[](nlohmann::json& j) { j["clips"][0]["settings"]["steps"] = 4294967308ull; }, "clips[0].settings.steps: expected an integer in 1..10000, got 4294967308"},
        {[](nlohmann::json& j) { j["clips"][0]["trim"][1] = 3.0; }, "clips[0].trim[1]: expected an integer, got number"},
    };
    for (const Case& c : cases) {
        const std::string e = loadErrorAfter(c.edit);
        EXPECT_NE(e.find(c.expected), std::string::npos) << e;
    }
}

// Issue 16: a motion was allocated for the frames claimed before they were read: 2,000 joints x
// 100,000 empty frames (294 KB) took 3.3 GB.
TEST(ProjectFile, FramesAreCheckedBeforeTheMotionIsAllocated) {
    nlohmann::json skeleton = nlohmann::json::array();
    for (int j = 0; j < 2000; ++j) skeleton.push_back({{"name", "j" + std::to_string(j)}, {"parent", j - 1}, {"offset", {0, 1, 0}}});
    const nlohmann::json project = {
        {"format", "momask-project"}, {"version", 1}, {"fps", 30}, {"skeleton", skeleton},
        {"clips", {{{"id", "c"}, {"name", "c"}, {"trim", {0, 2}}, {"motion", {{"fps", 30}, {"frames", std::vector<nlohmann::json>(100000, nlohmann::json::array())}}}}}},
        {"transitions", nlohmann::json::array()}};
    const auto file = test::scratchDir() / "empty-frames.momask";
    writeFileAtomically(file, project.dump());
    const double peakBefore = test::peakResidentMegabytes();
    const std::string e = test::errorOf([&] { loadProject(file); });
    EXPECT_NE(e.find("empty-frames.momask: clips[0].motion.frames[0]: expected 8003 numbers (root xyz + 2000 quaternions wxyz), got 0"),
              std::string::npos) << e;
    EXPECT_LE(test::peakResidentMegabytes() - peakBefore, 256.0);
}

TEST(ProjectFile, AHugeQuaternionIsNormalisedNotZeroed) {
    Project p = sampleProject();
    nlohmann::json j = projectToJson(p);
    nlohmann::json& frame = j["clips"][0]["motion"]["frames"][0];
    for (int k = 3; k < 7; ++k) frame[k] = 1e20;   // (1e20)^2 overflows a float
    const Project back = projectFromJson(j, "huge.momask");
    const glm::quat q = back.timeline.clips()[0].motion->localRotation(0, 0);
    EXPECT_NEAR(glm::length(q), 1.0f, 1e-5f);
    EXPECT_NEAR(q.w, 0.5f, 1e-5f);
    EXPECT_NEAR(q.x, 0.5f, 1e-5f);
}

TEST(ProjectFile, AFailedSaveLeavesThePreviousFile) {
    const auto dir = test::scratchDir();
    const auto file = dir / "keep.momask";
    saveProject(sampleProject(30), file);
    const std::string before = readFileBytes(file);

    // An error while building the text (a clip name that is not UTF-8): nothing is written.
    Project bad = sampleProject(30);
    bad.timeline.rename(0, std::string("walk \xff\xfe"));
    std::string e = test::errorOf([&] { saveProject(bad, file); });
    EXPECT_NE(e.find("keep.momask: cannot write the project"), std::string::npos) << e;
    EXPECT_EQ(readFileBytes(file), before);

    // The write itself fails (the temporary file's place is taken by a folder; works even as root).
    std::filesystem::create_directories(dir / "keep.momask.tmp" / "blocker");
    e = test::errorOf([&] { saveProject(sampleProject(40), file); });
    EXPECT_NE(e.find("keep.momask"), std::string::npos) << e;
    EXPECT_EQ(readFileBytes(file), before);
    EXPECT_EQ(loadProject(file).timeline.clip(0).motion->frameCount(), 30);
}

TEST(ProjectFile, SigkillDuringRepeatedSavesLeavesTheOldOrTheNewVersion) {
    const auto dir = test::scratchDir();
    const auto file = dir / "big.momask";
    Project old = sampleProject(30);
    old.view = {{"version", "old"}};
    saveProject(old, file);
    // Large versions: 3 clips x 1500 frames (about 4 MB of JSON each).
    Project a = sampleProject(1500), b = sampleProject(1500);
    a.view = {{"version", "a"}};
    b.view = {{"version", "b"}};
    int completedTotal = 0;
    for (int round = 0; round < 4; ++round) {
        int pipeFds[2];
        ASSERT_EQ(::pipe(pipeFds), 0);
        const pid_t child = ::fork();
        ASSERT_GE(child, 0);
        if (child == 0) {
            ::close(pipeFds[0]);
            for (int i = 0;; ++i) {
                try {
                    saveProject(i % 2 ? b : a, file);
                } catch (...) {
                    ::_exit(3);
                }
                const char done = 1;
                if (::write(pipeFds[1], &done, 1) != 1) ::_exit(4);
            }
        }
        ::close(pipeFds[1]);
        ::usleep(150000 + 110000 * round);   // mid-save at different points
        ASSERT_EQ(::kill(child, SIGKILL), 0);
        int status = 0;
        ASSERT_EQ(::waitpid(child, &status, 0), child);
        EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL) << "the child died on its own: status " << status;
        char buffer[256];
        ssize_t got = 0;
        int completed = 0;
        while ((got = ::read(pipeFds[0], buffer, sizeof buffer)) > 0) completed += static_cast<int>(got);
        ::close(pipeFds[0]);
        completedTotal += completed;
        const Project loaded = loadProject(file);   // must never throw
        const std::string version = loaded.view.value("version", "");
        EXPECT_TRUE(version == "old" || version == "a" || version == "b") << version;
        if (completed > 0) {
            EXPECT_NE(version, "old") << "a completed save replaced the file";
        }
        std::printf("[sigkill] round %d: killed after %d completed saves; the file holds version '%s' (%d frames per clip)\n", round,
                    completed, version.c_str(), loaded.timeline.clip(0).motion->frameCount());
    }
    EXPECT_GT(completedTotal, 0) << "the child never finished a save: lengthen the waits";
}

TEST(ProjectFile, AutosaveAndRecovery) {
    const auto dir = test::scratchDir();
    const auto file = dir / "song.momask";
    EXPECT_EQ(autosavePath(file, dir / "settings"), dir / ".song.momask.autosave");
    EXPECT_EQ(autosavePath(std::nullopt, dir / "settings"), dir / "settings" / "untitled.momask.autosave");

    Project p = sampleProject(30);
    saveProject(p, file);
    const auto autosave = autosavePath(file, {});
    EXPECT_FALSE(hasNewerAutosave(file));

    p.timeline.remove(1);   // an edit after the save...
    saveAutosave(p, autosave);
    std::filesystem::last_write_time(autosave, std::filesystem::last_write_time(file) + std::chrono::seconds(5));
    EXPECT_TRUE(hasNewerAutosave(file));   // ...then the app crashes
    const Project recovered = recover(autosave);
    expectSameProject(p, recovered);
    EXPECT_EQ(recovered.timeline.clipCount(), 2);

    // An older autosave (the project was saved after it) is not offered.
    std::filesystem::last_write_time(autosave, std::filesystem::last_write_time(file) - std::chrono::seconds(5));
    EXPECT_FALSE(hasNewerAutosave(file));
    discardAutosave(autosave);
    EXPECT_FALSE(std::filesystem::exists(autosave));
    discardAutosave(autosave);   // no error when absent

    // An unsaved project: its autosave counts as newer than the (missing) file.
    const auto untitled = autosavePath(std::nullopt, dir / "settings");
    saveAutosave(p, untitled);
    EXPECT_TRUE(hasNewerAutosave(dir / "never-saved.momask", untitled));
    EXPECT_EQ(recover(untitled).timeline.clipCount(), 2);
}

}  // namespace
}  // namespace momask::timeline
