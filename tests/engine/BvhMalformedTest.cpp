// Every broken BVH gives one momask::Error naming the file, the line and what was expected.
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "TestData.h"
#include "engine/motion/Bvh.h"
#include "engine/util/Error.h"

using namespace momask;

namespace {

const char* const kSource = "broken.bvh";

// Line numbers are part of the expectations below.
const std::string kValid =
    "HIERARCHY\n"                                                                // 1
    "ROOT Hips\n"                                                                // 2
    "{\n"                                                                        // 3
    "  OFFSET 0 90 0\n"                                                          // 4
    "  CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n"  // 5
    "  JOINT Spine\n"                                                            // 6
    "  {\n"                                                                      // 7
    "    OFFSET 0 10 0\n"                                                        // 8
    "    CHANNELS 3 Zrotation Xrotation Yrotation\n"                             // 9
    "    End Site\n"                                                             // 10
    "    {\n"                                                                    // 11
    "      OFFSET 0 5 0\n"                                                       // 12
    "    }\n"                                                                    // 13
    "  }\n"                                                                      // 14
    "}\n"                                                                        // 15
    "MOTION\n"                                                                   // 16
    "Frames: 2\n"                                                                // 17
    "Frame Time: 0.0333333\n"                                                    // 18
    "1 90 2 0 0 0 10 20 30\n"                                                    // 19
    "1 91 3 0 0 90 0 0 0\n";                                                     // 20

std::string replaced(std::string text, const std::string& from, const std::string& to) {
    const size_t at = text.find(from);
    if (at == std::string::npos) throw std::logic_error("fixture has no '" + from + "'");
    return text.replace(at, from.size(), to);
}
std::string withoutLine(const std::string& text, int line) {
    size_t begin = 0;
    for (int l = 1; l < line; ++l) begin = text.find('\n', begin) + 1;
    return std::string(text).erase(begin, text.find('\n', begin) + 1 - begin);
}
std::string firstLines(const std::string& text, int lines) {
    size_t end = 0;
    for (int l = 0; l < lines; ++l) end = text.find('\n', end) + 1;
    return text.substr(0, end);
}

// The message of the one error parsing `text` gives ("" when it parses).
std::string errorOf(const std::string& text) {
    try {
        motion::parseBvh(text, kSource);
    } catch (const Error& e) {
        return e.what();
    }
    return "";
}

// "broken.bvh:LINE: ..." containing `expected`.
void expectError(const std::string& text, int line, const std::string& expected) {
    const std::string message = errorOf(text);
    const std::string where = std::string(kSource) + ":" + std::to_string(line) + ": ";
    EXPECT_EQ(message.rfind(where, 0), 0u) << "message: " << message << "\nexpected to start with: " << where;
    EXPECT_NE(message.find(expected), std::string::npos) << "message: " << message << "\nexpected to contain: " << expected;
}

}  // namespace

TEST(BvhMalformed, TheFixtureItselfIsValid) { EXPECT_EQ(errorOf(kValid), ""); }

TEST(BvhMalformed, EmptyFile) {
    for (const std::string text : {"", "  \n\t\r\n"}) {
        const std::string message = errorOf(text);
        EXPECT_EQ(message.rfind(std::string(kSource) + ": ", 0), 0u) << message;
        EXPECT_NE(message.find("the file is empty"), std::string::npos) << message;
    }
}

TEST(BvhMalformed, MissingHierarchy) { expectError(withoutLine(kValid, 1), 1, "expected 'HIERARCHY' at the start of the file, got 'ROOT'"); }

TEST(BvhMalformed, MissingMotion) {
    expectError(firstLines(kValid, 15), 15, "expected 'MOTION' after the hierarchy, got end of file");
    expectError(replaced(kValid, "MOTION", "MOTIONS"), 16, "expected 'MOTION' after the hierarchy, got 'MOTIONS'");
}

TEST(BvhMalformed, TruncatedHierarchy) {
    expectError(firstLines(kValid, 9), 9, "expected 'JOINT', 'End Site' or '}' closing joint 'Spine', got end of file");
    expectError(firstLines(kValid, 4) + "  CHANNELS 6 Xposition", 5, "a channel name");
    expectError(firstLines(kValid, 3) + "  OFFSET 0 90", 4, "expected a number (OFFSET of joint 'Hips'), got end of file");
}

TEST(BvhMalformed, WrongChannelCount) {
    expectError(replaced(kValid, "CHANNELS 3", "CHANNELS 4"), 9, "expected 3 or 6 channels for joint 'Spine', got '4'");
    expectError(replaced(kValid, "CHANNELS 3 Zrotation Xrotation Yrotation", "CHANNELS 6 Zrotation Xrotation Yrotation"), 10,
                "a channel name");
    expectError(replaced(kValid, "CHANNELS 3 Zrotation Xrotation Yrotation", "CHANNELS 3 Xposition Yposition Zposition"), 9,
                "expected 3 rotation channels in joint 'Spine'");
    expectError(replaced(kValid, "Zrotation Xrotation Yrotation\n    End", "Zrotation Xrotation Zrotation\n    End"), 9,
                "each channel once in joint 'Spine'");
}

TEST(BvhMalformed, UnknownChannelName) {
    expectError(replaced(kValid, "Zrotation Xrotation Yrotation\n    End", "Zrotation Wrotation Yrotation\n    End"), 9,
                "expected a channel name (Xposition, Yposition, Zposition, Xrotation, Yrotation or Zrotation) for joint 'Spine', "
                "got 'Wrotation'");
}

TEST(BvhMalformed, NonNumericValue) {
    expectError(replaced(kValid, "10 20 30", "10 abc 30"), 19, "expected a number (value 8 of frame 0 (Spine Xrotation)), got 'abc'");
    expectError(replaced(kValid, "OFFSET 0 10 0", "OFFSET 0 1O 0"), 8, "expected a number (OFFSET of joint 'Spine'), got '1O'");
    expectError(replaced(kValid, "10 20 30", "10 2,5 30"), 19, "got '2,5'");
}

TEST(BvhMalformed, NonFiniteValue) {
    expectError(replaced(kValid, "10 20 30", "10 nan 30"), 19, "expected a finite number (value 8 of frame 0");
    expectError(replaced(kValid, "0 0 90 0 0 0", "0 0 90 0 0 -inf"), 20, "expected a finite number (value 9 of frame 1");
    expectError(replaced(kValid, "10 20 30", "10 1e999 30"), 19, "expected a finite number");
}

TEST(BvhMalformed, RowWithTooFewOrTooManyValues) {
    expectError(replaced(kValid, "10 20 30", "10 20"), 19, "frame 0 has 8 values, expected 9 (the sum of CHANNELS)");
    expectError(replaced(kValid, "10 20 30", "10 20 30 40"), 19, "frame 0 has more than the 9 values the CHANNELS declare");
}

TEST(BvhMalformed, FewerOrMoreRowsThanDeclared) {
    expectError(replaced(kValid, "Frames: 2", "Frames: 3"), 17, "'Frames:' declares 3 frames but the file ends after 2 rows");
    expectError(replaced(kValid, "Frames: 2", "Frames: 1"), 20, "more frame rows than the 1 declared by 'Frames:' on line 17");
}

TEST(BvhMalformed, AbsurdFrameCountIsRejectedBeforeAllocating) {
    expectError(replaced(kValid, "Frames: 2", "Frames: 1099511627776"), 17,
                "'Frames: 1099511627776' declares more frames than the rest of the file can hold");
    expectError(replaced(kValid, "Frames: 2", "Frames: 2000000"), 17, "declares more frames than the rest of the file can hold");
    expectError(replaced(kValid, "Frames: 2", "Frames: -2"), 17, "expected a whole number of frames after 'Frames:', got '-2'");
    expectError(replaced(kValid, "Frames: 2", "Frames: two"), 17, "expected a whole number of frames");
}

// Issue 16: errors in files with a byte order mark, "\r\n" or lone "\r" line ends name the same lines.
TEST(BvhMalformed, LineNumbersWithAByteOrderMarkAndCrOrCrlfLineEnds) {
    const auto withLineEnds = [](const std::string& text, const std::string& end) {
        std::string out;
        for (char ch : text) out += ch == '\n' ? end : std::string(1, ch);
        return out;
    };
    const std::string broken = replaced(kValid, "0.0333333", "0");
    for (const std::string end : {"\n", "\r\n", "\r"}) {
        SCOPED_TRACE(end == "\r" ? "CR" : end == "\n" ? "LF" : "CRLF");
        EXPECT_EQ(errorOf(withLineEnds(kValid, end)), "");
        EXPECT_EQ(errorOf("\xEF\xBB\xBF" + withLineEnds(kValid, end)), "");
        expectError(withLineEnds(broken, end), 18, "expected a positive Frame Time in seconds, got '0'");
        expectError("\xEF\xBB\xBF" + withLineEnds(replaced(kValid, "1 91 3", "1 91 x"), end), 20, "got 'x'");
        expectError(withLineEnds(replaced(kValid, "Frame Time: 0.0333333", "Frame Time: 0.0333333 7"), end), 18,
                    "expected the end of the 'Frame Time:' line, got '7'");
    }
}

TEST(BvhMalformed, ZeroOrNegativeFrameTime) {
    expectError(replaced(kValid, "0.0333333", "0"), 18, "expected a positive Frame Time in seconds, got '0'");
    expectError(replaced(kValid, "0.0333333", "-0.0333333"), 18, "expected a positive Frame Time in seconds, got '-0.0333333'");
    expectError(replaced(kValid, "0.0333333", "1e-30"), 18, "expected a Frame Time of at least 0.001 s (1000 fps), got '1e-30'");
    expectError(replaced(kValid, "0.0333333", "1e-39"), 18, "expected a Frame Time of at least 0.001 s (1000 fps), got '1e-39'");
    expectError(replaced(kValid, "Frame Time: 0.0333333", "Frame Time:"), 18, "expected the Frame Time in seconds after 'Frame Time:'");
    expectError(replaced(kValid, "Frames: 2", "Frames:"), 17, "expected the number of frames after 'Frames:'");
}

TEST(BvhMalformed, TruncatedLastRow) {
    const std::string text = kValid.substr(0, kValid.size() - std::string("0 90 0 0 0\n").size());
    expectError(text, 20, "frame 1 has 4 values, expected 9");
}

TEST(BvhMalformed, MissingEndSiteBrace) {
    expectError(withoutLine(kValid, 11), 11, "expected '{' after 'End Site' of joint 'Spine', got 'OFFSET'");
    expectError(replaced(kValid, "OFFSET 0 5 0\n    }", "OFFSET 0 5 0\n    JOINT Neck"), 13,
                "expected '}' closing the End Site of joint 'Spine', got 'JOINT'");
    // Without its closing brace the End Site takes the joint's, and the root's brace is then missing.
    expectError(withoutLine(kValid, 13), 15, "expected 'JOINT', 'End Site' or '}' closing joint 'Hips', got 'MOTION'");
    expectError(replaced(kValid, "End Site", "End Sight"), 10, "expected 'Site' after 'End', got 'Sight'");
}

TEST(BvhMalformed, OtherStructuralMistakes) {
    expectError(replaced(kValid, "JOINT Spine", "JOINT Hips"), 6, "joint name 'Hips' appears twice");
    expectError(replaced(kValid, "Frames: 2", "Frame: 2"), 17, "expected 'Frames:' after MOTION, got 'Frame:'");
    expectError(replaced(kValid, "Frame Time: 0.0333333", "Frame Time: 0.0333333 30"), 18, "expected the end of the 'Frame Time:' line, got '30'");
    expectError(replaced(kValid, "ROOT Hips", "ROOT"), 3, "expected a joint name after ROOT, got '{'");
    expectError(replaced(kValid, "  OFFSET 0 10 0", "  CHANNELS 3"), 8, "expected 'OFFSET' in joint 'Spine', got 'CHANNELS'");
    expectError(replaced(kValid, "}\nMOTION", "}\nROOT Other\nMOTION"), 16, "expected 'MOTION' after the hierarchy, got 'ROOT'");
}

TEST(BvhMalformed, AnimatedNonRootPositionIsAnError) {
    // Hips has two children, so it is no carrier: Spine's moving position channels are an error.
    std::string text = replaced(kValid, "CHANNELS 3 Zrotation Xrotation Yrotation", "CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation");
    text = replaced(text, "  }\n}\nMOTION", "  }\n  JOINT Leg\n  {\n    OFFSET 0 -40 0\n    CHANNELS 3 Zrotation Xrotation Yrotation\n  }\n}\nMOTION");
    text = replaced(text, "10 20 30", "0 10 0 10 20 30 0 0 0");
    text = replaced(text, "0 0 90 0 0 0", "0 0 90 0 14 0 0 0 0 0 0 0");
    expectError(text, 25, "joint 'Spine' (line 6) is not the root but its position channels change by 4");
}

TEST(BvhMalformed, ReadBvhNamesThePath) {
    const std::filesystem::path dir = test::scratchDir();
    const std::filesystem::path path = dir / "cut.bvh";
    std::ofstream(path) << firstLines(kValid, 9);
    try {
        motion::readBvh(path);
        FAIL() << "a truncated file must not read";
    } catch (const Error& e) {
        EXPECT_EQ(std::string(e.what()).rfind(path.string() + ":9: ", 0), 0u) << e.what();
    }
    try {
        motion::readBvh(dir / "missing.bvh");
        FAIL() << "a missing file must not read";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find((dir / "missing.bvh").string() + ": cannot open"), std::string::npos) << e.what();
    }
}
