#include <gtest/gtest.h>

#include "TestData.h"
#include "engine/SyntheticMotion.h"
#include "engine/model/ModelDirectory.h"
#include "engine/util/AtomicFile.h"
#include "engine/util/Error.h"

using namespace momask;

TEST(ModelDirectory, SectionsAreKeptAcrossWrites) {
    const model::ModelDirectory dir(test::scratchDir() / "model");
    dir.setSection("tokenizer", {{"width", 64}});
    dir.setSection("transformer", {{"layers", 2}});
    EXPECT_EQ(dir.section("tokenizer")["width"], 64);
    EXPECT_EQ(dir.section("transformer")["layers"], 2);
    EXPECT_EQ(dir.config()["format"], model::ModelDirectory::kFormat);
    EXPECT_THROW(dir.section("refiner"), Error);
}

TEST(ModelDirectory, SkeletonRoundTrips) {
    const model::ModelDirectory dir(test::scratchDir() / "model");
    const motion::Skeleton skeleton = test::bandaiLikeCharacter().skeleton;
    dir.setSkeleton(skeleton, 30.0f);
    EXPECT_TRUE(dir.skeleton().sameAs(skeleton, 1e-5f));
    EXPECT_EQ(dir.fps(), 30.0f);
}

TEST(ModelDirectory, MissingPartNamesTheFileAndTheCommand) {
    const model::ModelDirectory dir(test::scratchDir() / "model");
    try {
        dir.require(model::ModelPart::Transformer);
        FAIL();
    } catch (const Error& e) {
        const std::string m = e.what();
        EXPECT_NE(m.find("transformer.safetensors"), std::string::npos) << m;
        EXPECT_NE(m.find("momask train transformer"), std::string::npos) << m;
    }
}

TEST(ModelDirectory, BrokenConfigIsAClearError) {
    const auto root = test::scratchDir() / "model";
    writeFileAtomically(root / "config.json", "{\"skeleton\": [");
    const model::ModelDirectory dir(root);
    try {
        dir.config();
        FAIL();
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("config.json"), std::string::npos);
    }
    writeFileAtomically(root / "config.json", R"({"skeleton": [{"name": "Hips", "parent": -1, "offset": [0, 1]}]})");
    try {
        dir.skeleton();
        FAIL();
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("skeleton[0].offset"), std::string::npos) << e.what();
    }
    // A parent index is checked before it is narrowed: 4294967296 would be joint 0 as an int.
    for (const char* parent : {"4294967296", "18446744073709551615", "1", "-2", "0.5"}) {
        writeFileAtomically(root / "config.json", std::string(R"({"skeleton": [{"name": "Hips", "parent": -1, "offset": [0, 1, 0]},)") +
                                                      R"({"name": "Spine", "parent": )" + parent + R"(, "offset": [0, 1, 0]}]})");
        try {
            dir.skeleton();
            ADD_FAILURE() << "parent " << parent << " was accepted";
        } catch (const Error& e) {
            EXPECT_NE(std::string(e.what()).find("skeleton[1].parent"), std::string::npos) << e.what();
        }
    }
}
