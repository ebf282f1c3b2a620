// Every glTF file the project writes passes Khronos' glTF validator with no errors or warnings:
// the shipped default character, and characters with and without an animation. A corrupted file
// fails, so the check itself is live.
#include <gtest/gtest.h>

#include <fstream>
#include <iterator>

#include "Mannequin.h"
#include "TestData.h"
#include "engine/SyntheticMotion.h"
#include "engine/character/CharacterBuilder.h"
#include "engine/character/GltfWriter.h"

namespace momask::character {
namespace {

TEST(GltfValidator, ShippedDefaultCharacterIsValid) {
    const auto file = test::assetsDir() / "characters" / "default.glb";
    ASSERT_TRUE(std::filesystem::exists(file)) << file;
    MOMASK_EXPECT_VALID_GLTF(file);
}

TEST(GltfValidator, MannequinWithAWalkIsValidInMetresAndCentimetres) {
    const auto dir = test::scratchDir();
    const test::SyntheticCharacter c = test::bandaiLikeCharacter();
    const SkinnedMesh mesh = test::bandaiMannequin();
    writeGlb(mesh, dir / "walk.glb", test::walkingMotion(c, 45, 30.0f));
    GlbOptions cm;
    cm.metresPerUnit = 1.0f;
    cm.rootMotion = false;
    writeGlb(mesh, dir / "walk-cm-in-place.glb", test::walkingMotion(c, 45, 30.0f), cm);
    writeGlb(mesh, dir / "still.glb");
    MOMASK_EXPECT_VALID_GLTF(dir / "walk.glb");
    MOMASK_EXPECT_VALID_GLTF(dir / "walk-cm-in-place.glb");
    MOMASK_EXPECT_VALID_GLTF(dir / "still.glb");
}

TEST(GltfValidator, ACorruptedFileFails) {
    const auto dir = test::scratchDir();
    writeGlb(test::bandaiMannequin(), dir / "ok.glb");
    std::ifstream in(dir / "ok.glb", std::ios::binary);
    std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const size_t at = bytes.find("\"count\":");
    ASSERT_NE(at, std::string::npos);
    bytes[at + 8] = '9';   // an accessor now claims more elements than its buffer view holds
    bytes[at + 9] = '9';
    std::ofstream(dir / "bad.glb", std::ios::binary) << bytes;
    const auto validation = test::validateGltf(dir / "bad.glb");
    if (!validation) GTEST_SKIP() << "needs Khronos' gltf-validator (npm; scripts/setup.sh installs it)";
    EXPECT_FALSE(validation->clean) << validation->report;
}

}  // namespace
}  // namespace momask::character
