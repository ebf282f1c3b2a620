// BVH reading: a single pass over the text buffer (no iostreams per token), then conversion of the
// raw channels into a Motion, folding a carrier root into its child (see Bvh.h).
#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <memory>
#include <string_view>
#include <unordered_set>

#include "engine/motion/Bvh.h"
#include "engine/motion/Rotation.h"
#include "engine/util/Error.h"

namespace momask::motion {
namespace {

constexpr float kConstantPositionTolerance = 1e-3f;

struct Token {
    std::string_view text;   // empty at end of file
    int line = 0;
};

// What the hierarchy says about one joint.
struct RawJoint {
    std::string name;
    int parent = -1;
    int line = 0;
    glm::vec3 offset{0.0f};
    std::optional<glm::vec3> endSite;
    int firstChannel = 0;                  // index of this joint's first value in a frame row
    std::array<int, 3> positionChannel{};  // x, y, z -> index in the row, or -1
    std::array<int, 3> rotationChannel{};  // rotation channels in file order -> index in the row
    std::string rotationOrder;             // e.g. "ZXY"
    bool hasPosition() const { return positionChannel[0] >= 0; }
};

std::string quoted(std::string_view s) {
    if (s.empty()) return "end of file";
    if (s.size() > 40) return "'" + std::string(s.substr(0, 40)) + "...'";
    return "'" + std::string(s) + "'";
}

bool isSpace(char c) { return c == ' ' || c == '\t' || c == '\v' || c == '\f'; }
// A line ends at "\n", "\r\n" or a lone "\r" (classic Mac OS files).
bool isLineEnd(char c) { return c == '\n' || c == '\r'; }

// The UTF-8 byte order mark some Windows editors put first; it is no part of the text.
constexpr std::string_view kUtf8Bom = "\xEF\xBB\xBF";

class BvhParser {
public:
    BvhParser(const std::string& text, const std::string& source)
        : p_(text.data()), end_(text.data() + text.size()), source_(source) {
        if (std::string_view(text).substr(0, kUtf8Bom.size()) == kUtf8Bom) p_ += kUtf8Bom.size();
    }

    Motion parse() {
        if (peek().text.empty()) throw errorAt(source_, 0, "the file is empty (expected a BVH file starting with HIERARCHY)");
        expectWord("HIERARCHY", "at the start of the file");
        parseHierarchy();
        expectWord("MOTION", "after the hierarchy");
        parseMotionHeader();
        parseRows();
        return buildMotion();
    }

private:
    // ---- tokens ----
    void skipSpaceAndNewlines() {
        while (p_ < end_) {
            if (*p_ == '\r' && p_ + 1 < end_ && p_[1] == '\n') ++p_;   // "\r\n": one line end
            if (isLineEnd(*p_)) ++line_;
            else if (!isSpace(*p_)) break;
            ++p_;
        }
    }
    // The next token; at the end of the file an empty token on the line of the last token.
    Token next() {
        skipSpaceAndNewlines();
        if (p_ >= end_) return Token{{}, lastLine_};
        Token t{{}, line_};
        lastLine_ = line_;
        const char* start = p_;
        if (*p_ == '{' || *p_ == '}') {
            ++p_;
        } else {
            while (p_ < end_ && !isLineEnd(*p_) && !isSpace(*p_) && *p_ != '{' && *p_ != '}') ++p_;
        }
        t.text = std::string_view(start, static_cast<size_t>(p_ - start));
        return t;
    }
    Token peek() {
        const char* p = p_;
        const int line = line_, lastLine = lastLine_;
        Token t = next();
        p_ = p;
        line_ = line;
        lastLine_ = lastLine;
        return t;
    }
    Error errorAtToken(const Token& t, const std::string& expected) const {
        return errorAt(source_, t.line, "expected " + expected + ", got " + quoted(t.text));
    }
    // The next token, which must be on the same line as `previous`.
    Token nextOnLine(const Token& previous, const std::string& expected) {
        const Token t = peek();
        if (t.text.empty() || t.line != previous.line) throw errorAt(source_, previous.line, "expected " + expected);
        return next();
    }
    Token expectWord(std::string_view word, const std::string& where) {
        const Token t = next();
        if (t.text != word) throw errorAtToken(t, "'" + std::string(word) + "' " + where);
        return t;
    }
    // Parses a whole token as a finite float; on failure throws "expected a number (WHAT)", where
    // `what` is only called then (building messages per value would dominate the parse time).
    template <class What>
    float number(const Token& t, What&& what) const {
        float v = 0.0f;
        std::string_view s = t.text;
        if (!s.empty() && s[0] == '+') s.remove_prefix(1);
        const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
        if (t.text.empty() || r.ec == std::errc::invalid_argument || r.ptr != s.data() + s.size())
            throw errorAtToken(t, "a number (" + std::string(what()) + ")");
        if (r.ec == std::errc::result_out_of_range && std::abs(std::strtod(std::string(s).c_str(), nullptr)) < 1.0)
            return 0.0f;   // underflow (e.g. 1e-50): as good as zero
        if (r.ec == std::errc::result_out_of_range || !std::isfinite(v))
            throw errorAtToken(t, "a finite number (" + std::string(what()) + ")");
        return v;
    }
    float number(const Token& t, const char* what) const {
        return number(t, [what] { return what; });
    }
    glm::vec3 vec3(const std::string& what) {
        glm::vec3 v;
        for (int k = 0; k < 3; ++k) v[k] = number(next(), [&] { return what; });
        return v;
    }

    // ---- hierarchy ----
    void parseHierarchy() {
        const Token root = next();
        if (root.text != "ROOT") throw errorAtToken(root, "'ROOT' after HIERARCHY");
        parseJointBody(-1, root);
        // Only one root: the next token must start the motion section.
    }

    // Parses "NAME { OFFSET .. CHANNELS .. (JOINT ..| End Site ..)* }" iteratively (no recursion,
    // so a deeply nested file cannot overflow the stack).
    void parseJointBody(int parent, const Token& keyword) {
        std::vector<int> open;   // joints whose '}' is pending
        openJoint(parent, keyword, open);
        while (!open.empty()) {
            const Token t = next();
            if (t.text == "}") {
                open.pop_back();
            } else if (t.text == "JOINT") {
                openJoint(open.back(), t, open);
            } else if (t.text == "End") {
                parseEndSite(open.back(), t);
            } else {
                throw errorAtToken(t, "'JOINT', 'End Site' or '}' closing joint '" + joints_[open.back()].name + "'");
            }
        }
    }

    void openJoint(int parent, const Token& keyword, std::vector<int>& open) {
        const Token name = next();
        if (name.text.empty() || name.text == "{" || name.text == "}")
            throw errorAtToken(name, "a joint name after " + std::string(keyword.text));
        RawJoint j;
        j.name = std::string(name.text);
        j.parent = parent;
        j.line = name.line;
        if (!names_.insert(j.name).second) throw errorAt(source_, name.line, "joint name '" + j.name + "' appears twice");
        expectWord("{", "after joint '" + j.name + "'");
        expectWord("OFFSET", "in joint '" + j.name + "'");
        j.offset = vec3("OFFSET of joint '" + j.name + "'");
        parseChannels(j);
        joints_.push_back(std::move(j));
        open.push_back(static_cast<int>(joints_.size()) - 1);
    }

    void parseChannels(RawJoint& j) {
        const Token keyword = expectWord("CHANNELS", "after the OFFSET of joint '" + j.name + "'");
        const Token countToken = next();
        const std::string_view c = countToken.text;
        if (c != "3" && c != "6") throw errorAtToken(countToken, "3 or 6 channels for joint '" + j.name + "'");
        const int count = c[0] - '0';
        j.firstChannel = channelCount_;
        j.positionChannel = {-1, -1, -1};
        std::array<bool, 3> seenRotation{false, false, false};
        int rotations = 0;
        for (int k = 0; k < count; ++k) {
            const Token ch = next();
            const std::string_view s = ch.text;
            const bool valid = s.size() == 9 && (s[0] == 'X' || s[0] == 'Y' || s[0] == 'Z') &&
                               (s.substr(1) == "position" || s.substr(1) == "rotation");
            if (!valid)
                throw errorAtToken(ch, "a channel name (Xposition, Yposition, Zposition, Xrotation, Yrotation or "
                                       "Zrotation) for joint '" + j.name + "'");
            const int axis = s[0] - 'X';
            const int index = channelCount_ + k;
            channelNames_.push_back(j.name + " " + std::string(s));
            if (s[1] == 'p') {
                if (j.positionChannel[axis] >= 0) throw errorAtToken(ch, "each channel once in joint '" + j.name + "'");
                j.positionChannel[axis] = index;
            } else {
                if (seenRotation[axis]) throw errorAtToken(ch, "each channel once in joint '" + j.name + "'");
                seenRotation[axis] = true;
                j.rotationChannel[rotations++] = index;
                j.rotationOrder += s[0];
            }
        }
        if (rotations != 3)
            throw errorAt(source_, keyword.line, "expected " + std::string(count == 3 ? "3 rotation channels" :
                                                  "3 position and 3 rotation channels") + " in joint '" + j.name + "'");
        channelCount_ += count;
    }

    void parseEndSite(int parent, const Token& endToken) {
        const Token site = next();
        if (site.text != "Site") throw errorAtToken(site, "'Site' after 'End'");
        RawJoint& j = joints_[parent];
        if (j.endSite) throw errorAt(source_, endToken.line, "joint '" + j.name + "' has a second End Site");
        expectWord("{", "after 'End Site' of joint '" + j.name + "'");
        expectWord("OFFSET", "in the End Site of joint '" + j.name + "'");
        j.endSite = vec3("End Site OFFSET of joint '" + j.name + "'");
        expectWord("}", "closing the End Site of joint '" + j.name + "'");
    }

    // ---- motion ----
    void parseMotionHeader() {
        framesToken_ = expectWord("Frames:", "after MOTION");
        const Token count = nextOnLine(framesToken_, "the number of frames after 'Frames:'");
        std::int64_t frames = -1;
        const auto r = std::from_chars(count.text.data(), count.text.data() + count.text.size(), frames);
        if (count.text.empty() || r.ptr != count.text.data() + count.text.size() || r.ec != std::errc() || frames < 0)
            throw errorAtToken(count, "a whole number of frames after 'Frames:'");
        expectWord("Frame", "after the frame count");
        const Token timeKeyword = expectWord("Time:", "after 'Frame'");
        const Token timeToken = nextOnLine(timeKeyword, "the Frame Time in seconds after 'Frame Time:'");
        frameTime_ = number(timeToken, "Frame Time in seconds");
        if (!(frameTime_ > 0.0f)) throw errorAtToken(timeToken, "a positive Frame Time in seconds");
        // Below a millisecond (above 1000 fps) is no capture rate, and 1e-39 would make the rate infinite.
        if (frameTime_ < 0.001f) throw errorAtToken(timeToken, "a Frame Time of at least 0.001 s (1000 fps)");
        // The rest of the text must hold `frames` rows of channelCount_ values, each at least
        // 2 * channelCount_ - 1 characters ("0 0 ... 0"): reject impossible counts before allocating.
        const std::int64_t available = static_cast<std::int64_t>(end_ - p_);
        const std::int64_t minRow = 2 * static_cast<std::int64_t>(channelCount_);
        if (frames > std::numeric_limits<int>::max() || frames * minRow > available + minRow)
            throw errorAt(source_, framesToken_.line,
                          "'Frames: " + std::string(count.text) + "' declares more frames than the rest of the file can hold (" +
                          std::to_string(available / minRow + 1) + " at most)");
        declaredFrames_ = static_cast<int>(frames);
        // Nothing else may follow Frame Time on its line.
        while (p_ < end_ && isSpace(*p_)) ++p_;
        if (p_ < end_ && !isLineEnd(*p_)) throw errorAtToken(next(), "the end of the 'Frame Time:' line");
    }

    void parseRows() {
        values_.reserve(static_cast<size_t>(declaredFrames_) * channelCount_);
        rowLines_.reserve(static_cast<size_t>(declaredFrames_));
        int rows = 0;
        while (true) {
            skipSpaceAndNewlines();
            if (p_ >= end_) break;
            if (rows == declaredFrames_)
                throw errorAt(source_, line_, "more frame rows than the " + std::to_string(declaredFrames_) +
                                                  " declared by 'Frames:' on line " + std::to_string(framesToken_.line));
            rowLines_.push_back(line_);
            int count = 0;
            while (p_ < end_ && !isLineEnd(*p_)) {
                const char* start = p_;
                while (p_ < end_ && !isLineEnd(*p_) && !isSpace(*p_)) ++p_;
                const Token t{std::string_view(start, static_cast<size_t>(p_ - start)), line_};
                if (count == channelCount_)
                    throw errorAt(source_, line_, "frame " + std::to_string(rows) + " has more than the " +
                                                      std::to_string(channelCount_) + " values the CHANNELS declare");
                values_.push_back(number(t, [&] {
                    return "value " + std::to_string(count + 1) + " of frame " + std::to_string(rows) + " (" +
                           channelName(count) + ")";
                }));
                ++count;
                while (p_ < end_ && isSpace(*p_)) ++p_;
            }
            if (count < channelCount_)
                throw errorAt(source_, line_, "frame " + std::to_string(rows) + " has " + std::to_string(count) +
                                                  " values, expected " + std::to_string(channelCount_) +
                                                  " (the sum of CHANNELS)");
            ++rows;
        }
        if (rows < declaredFrames_)
            throw errorAt(source_, framesToken_.line, "'Frames:' declares " + std::to_string(declaredFrames_) +
                                                          " frames but the file ends after " + std::to_string(rows) + " rows");
    }

    const std::string& channelName(int index) const { return channelNames_[index]; }

    // ---- conversion ----
    float value(int frame, int channel) const { return values_[static_cast<size_t>(frame) * channelCount_ + channel]; }

    glm::vec3 position(int frame, const RawJoint& j) const {
        if (!j.hasPosition()) return j.offset;
        return {value(frame, j.positionChannel[0]), value(frame, j.positionChannel[1]), value(frame, j.positionChannel[2])};
    }
    glm::quat rotation(int frame, const RawJoint& j) const {
        const glm::vec3 angles(value(frame, j.rotationChannel[0]), value(frame, j.rotationChannel[1]),
                               value(frame, j.rotationChannel[2]));
        return quatFromEulerDegrees(j.rotationOrder, angles);
    }

    // Non-root position channels must be constant; they replace the OFFSET.
    glm::vec3 constantPosition(const RawJoint& j) const {
        if (!j.hasPosition() || declaredFrames_ == 0) return j.offset;
        const glm::vec3 first = position(0, j);
        for (int t = 1; t < declaredFrames_; ++t) {
            const glm::vec3 d = glm::abs(position(t, j) - first);
            const float change = std::max(d.x, std::max(d.y, d.z));
            if (change > kConstantPositionTolerance)
                throw errorAt(source_, rowLines_[t], "joint '" + j.name + "' (line " + std::to_string(j.line) +
                                                         ") is not the root but its position channels change by " +
                                                         std::to_string(change) + " at frame " + std::to_string(t) +
                                                         " (expected constant non-root positions)");
        }
        return first;
    }

    Motion buildMotion() const {
        const bool fold = joints_.size() >= 2 && joints_[1].hasPosition() &&
                          std::count_if(joints_.begin(), joints_.end(), [](const RawJoint& j) { return j.parent == 0; }) == 1;
        const int first = fold ? 1 : 0;
        std::vector<Joint> skeletonJoints;
        skeletonJoints.reserve(joints_.size() - first);
        for (size_t i = first; i < joints_.size(); ++i) {
            const RawJoint& r = joints_[i];
            Joint j;
            j.name = r.name;
            j.parent = r.parent - first;
            j.endSite = r.endSite;
            j.rotationOrder = r.rotationOrder;
            if (j.parent >= 0) j.offset = constantPosition(r);
            else j.offset = fold ? joints_[0].offset + r.offset : r.offset;
            skeletonJoints.push_back(std::move(j));
        }
        Motion m(Skeleton(std::move(skeletonJoints)), declaredFrames_, framesPerSecond());
        const RawJoint& root = joints_[first];
        for (int t = 0; t < declaredFrames_; ++t) {
            if (fold) {
                const glm::quat carrier = rotation(t, joints_[0]);
                m.rootPosition(t) = position(t, joints_[0]) + carrier * position(t, root);
                m.localRotation(t, 0) = glm::normalize(carrier * rotation(t, root));
            } else {
                m.rootPosition(t) = position(t, root);
                m.localRotation(t, 0) = rotation(t, root);
            }
            for (size_t i = first + 1; i < joints_.size(); ++i) m.localRotation(t, static_cast<int>(i) - first) = rotation(t, joints_[i]);
        }
        return m;
    }

    float framesPerSecond() const {
        const float fps = 1.0f / frameTime_;
        const float whole = std::round(fps);
        return whole > 0.0f && std::abs(fps - whole) <= 1e-4f * whole ? whole : fps;
    }

    const char* p_;
    const char* end_;
    int line_ = 1;
    int lastLine_ = 1;   // line of the last token read
    const std::string& source_;
    std::vector<RawJoint> joints_;
    std::unordered_set<std::string> names_;
    int channelCount_ = 0;
    Token framesToken_;
    int declaredFrames_ = 0;
    float frameTime_ = 0.0f;
    std::vector<float> values_;   // [frames * channelCount_]
    std::vector<int> rowLines_;   // [frames] line of each row, for error messages
    std::vector<std::string> channelNames_;   // [channelCount_] "JOINT Xrotation", for error messages
};

}  // namespace

Motion parseBvh(const std::string& text, const std::string& sourceName) { return BvhParser(text, sourceName).parse(); }

Motion readBvh(const std::filesystem::path& path) {
    const std::string name = path.string();
    std::unique_ptr<std::FILE, int (*)(std::FILE*)> file(std::fopen(name.c_str(), "rb"), &std::fclose);
    if (!file) throw errorAt(name, 0, "cannot open the file for reading");
    std::error_code ec;
    const auto size = std::filesystem::file_size(path, ec);
    std::string text(ec ? 0 : static_cast<size_t>(size), '\0');
    const size_t got = std::fread(text.data(), 1, text.size(), file.get());
    if (std::ferror(file.get()) || got != text.size()) throw errorAt(name, 0, "read error");
    return parseBvh(text, name);
}

}  // namespace momask::motion
