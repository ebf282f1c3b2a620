#include "DatasetTestFixtures.h"

#include <cstdio>
#include <fstream>

#include <gtest/gtest.h>

#include "SyntheticMotion.h"
#include "engine/motion/Bvh.h"

namespace momask::test {

namespace fs = std::filesystem;

motion::Motion fixtureMotion(int frames, float fps, bool wave) {
    static const SyntheticCharacter character = bandaiLikeCharacter();
    return wave ? wavingMotion(character, frames, fps) : walkingMotion(character, frames, fps);
}

void writeText(const fs::path& file, const std::string& text) {
    fs::create_directories(file.parent_path());
    std::ofstream out(file, std::ios::binary);
    out << text;
    ASSERT_TRUE(out.good()) << file;
}

void writePlainTake(const fs::path& folder, const std::string& name, const motion::Motion& motion,
                    const std::optional<std::vector<std::string>>& captions, const std::optional<std::string>& labelsJson) {
    fs::create_directories(folder);
    motion::writeBvh(motion, folder / (name + ".bvh"));
    if (captions) {
        std::string text;
        for (const std::string& caption : *captions) text += caption + "\n";
        writeText(folder / (name + ".txt"), text);
    }
    if (labelsJson) writeText(folder / (name + ".json"), *labelsJson);
}

std::vector<std::string> writeBandaiDataset(const fs::path& folder, const std::vector<std::string>& contents,
                                            const std::vector<std::string>& styles, const std::vector<BandaiTake>& takes) {
    const std::string dataset = folder.filename().string();
    for (const auto& [file, labels] : {std::pair{"content_label.txt", &contents}, std::pair{"style_label.txt", &styles}}) {
        std::string text;
        for (size_t i = 0; i < labels->size(); ++i) text += (i ? "\n" : "") + dataset + "_" + (*labels)[i];
        writeText(folder / "cfg" / file, text);
    }
    std::vector<std::string> stems;
    for (const BandaiTake& take : takes) {
        char number[8];
        std::snprintf(number, sizeof(number), "%03d", take.take);
        const std::string stem = dataset + "_" + contents.at(take.content) + "_" + styles.at(take.style) + "_" + number;
        fs::create_directories(folder / "data");
        motion::writeBvh(fixtureMotion(take.frames, 30.0f, take.content % 2 == 1), folder / "data" / (stem + ".bvh"));
        writeText(folder / "data" / (stem + ".json"),
                  "{\"content\": " + std::to_string(take.content) + ", \"style\": " + std::to_string(take.style) + "}");
        stems.push_back(stem);
    }
    return stems;
}

void expectSameDataset(const data::Dataset& a, const data::Dataset& b) {
    EXPECT_EQ(a.takes, b.takes);
    ASSERT_EQ(a.skipped.size(), b.skipped.size());
    for (size_t i = 0; i < a.skipped.size(); ++i) {
        EXPECT_EQ(a.skipped[i].path, b.skipped[i].path);
        EXPECT_EQ(a.skipped[i].reason, b.skipped[i].reason);
    }
    ASSERT_EQ(a.clips.size(), b.clips.size());
    for (size_t c = 0; c < a.clips.size(); ++c) {
        const data::Clip& x = a.clips[c];
        const data::Clip& y = b.clips[c];
        SCOPED_TRACE(x.id);
        EXPECT_EQ(x.id, y.id);
        EXPECT_EQ(x.source, y.source);
        EXPECT_EQ(x.dataset, y.dataset);
        EXPECT_EQ(x.scenario, y.scenario);
        EXPECT_EQ(x.mirrored, y.mirrored);
        EXPECT_EQ(x.split, y.split);
        EXPECT_EQ(x.firstFrame, y.firstFrame);
        EXPECT_EQ(x.endFrame, y.endFrame);
        ASSERT_EQ(x.labels.has_value(), y.labels.has_value());
        if (x.labels) {
            EXPECT_EQ(x.labels->content, y.labels->content);
            EXPECT_EQ(x.labels->style, y.labels->style);
        }
        ASSERT_EQ(x.captions.size(), y.captions.size());
        for (size_t i = 0; i < x.captions.size(); ++i) {
            EXPECT_EQ(x.captions[i].text, y.captions[i].text);
            EXPECT_EQ(x.captions[i].human, y.captions[i].human);
        }
        const motion::Motion& m = x.motion;
        const motion::Motion& n = y.motion;
        ASSERT_EQ(m.frameCount(), n.frameCount());
        ASSERT_EQ(m.jointCount(), n.jointCount());
        EXPECT_EQ(m.fps(), n.fps());
        for (int j = 0; j < m.jointCount(); ++j) {
            EXPECT_EQ(m.skeleton().joint(j).name, n.skeleton().joint(j).name);
            EXPECT_EQ(m.skeleton().joint(j).offset, n.skeleton().joint(j).offset);
            EXPECT_EQ(m.skeleton().joint(j).endSite, n.skeleton().joint(j).endSite);
            EXPECT_EQ(m.skeleton().joint(j).rotationOrder, n.skeleton().joint(j).rotationOrder);
        }
        bool same = true;
        for (int t = 0; t < m.frameCount() && same; ++t) {
            same = m.rootPosition(t) == n.rootPosition(t);
            for (int j = 0; j < m.jointCount() && same; ++j) same = m.localRotation(t, j) == n.localRotation(t, j);
        }
        EXPECT_TRUE(same) << "motions differ";
    }
}

}  // namespace momask::test
