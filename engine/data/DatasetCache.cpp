#include "engine/data/DatasetCache.h"

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <exception>
#include <limits>
#include <memory>
#include <thread>
#include <unordered_map>

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include "engine/util/AtomicFile.h"
#include "engine/util/CheckedSize.h"
#include "engine/data/StableHash.h"
#include "engine/util/Error.h"

static_assert(__BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__, "the dataset cache is written in host byte order");

namespace momask::data {

namespace fs = std::filesystem;

namespace {

constexpr char kMagic[8] = {'M', 'M', 'D', 'S', 'C', 'A', 'C', 'H'};
constexpr size_t kHeaderBytes = 40;
// The fewest payload bytes of one element (every string empty), for checking counts read from the file.
constexpr uint64_t kSkeletonBytes = 4;                                // u32 joints
constexpr uint64_t kJointBytes = 4 + 4 + 12 + 1 + 12 + 4;             // name, parent, offset, end site flag, end site, rotation order
constexpr uint64_t kClipBytes = 8 + 4 * 4 + 3 + 4 + 4 + 4 + 4 + 4 + 4;   // its offset, 4 strings, 3 flags, frame range, captions, skeleton, frames, fps
constexpr uint64_t kCaptionBytes = 1 + 4;                             // flag, text
constexpr uint64_t kSkippedBytes = 4 + 4;                             // path, reason

class Writer {
public:
    template <typename T>
    void pod(const T& value) {
        bytes_.append(reinterpret_cast<const char*>(&value), sizeof(T));
    }
    void floats(const float* values, size_t count) {
        bytes_.append(reinterpret_cast<const char*>(values), count * sizeof(float));
    }
    void str(const std::string& text) {
        pod(static_cast<uint32_t>(text.size()));
        bytes_.append(text);
    }
    void count(size_t n) { pod(static_cast<uint32_t>(n)); }
    size_t size() const { return bytes_.size(); }
    template <typename T>
    void patch(size_t at, const T& value) {
        std::memcpy(bytes_.data() + at, &value, sizeof(T));
    }
    std::string& bytes() { return bytes_; }
    void reserve(size_t bytes) { bytes_.reserve(bytes); }

private:
    std::string bytes_;
};

class Reader {
public:
    // `base`: where `data` lies in the payload, for error messages.
    Reader(const char* data, size_t size, const fs::path& file, size_t base = 0)
        : data_(data), size_(size), base_(base), file_(file) {}

    template <typename T>
    T pod(const char* what) {
        T value;
        std::memcpy(&value, take(sizeof(T), what), sizeof(T));
        return value;
    }
    const char* take(uint64_t bytes, const char* what) {
        if (bytes > size_ - position_)
            throw errorAt(file_.string(), 0,
                          "corrupt cache: " + std::string(what) + " needs " + std::to_string(bytes) + " bytes at payload byte " +
                              std::to_string(base_ + position_) + " but only " + std::to_string(size_ - position_) + " remain");
        const char* at = data_ + position_;
        position_ += bytes;
        return at;
    }
    std::string str(const char* what) {
        const uint32_t length = pod<uint32_t>(what);
        return std::string(take(length, what), length);
    }
    // A count of elements that take at least `bytesEach` bytes each, checked against the bytes left
    // before anything is sized from it: 858 bytes must not claim 50 million captions.
    uint32_t count(const char* what, uint64_t bytesEach) {
        const uint32_t n = pod<uint32_t>(what);
        if (!fitsIn(n, bytesEach, size_ - position_))
            throw error(std::string(what) + " " + std::to_string(n) + " needs at least " + std::to_string(n * bytesEach) + " bytes, only " +
                        std::to_string(size_ - position_) + " remain");
        return n;
    }
    bool atEnd() const { return position_ == size_; }
    size_t offset() const { return base_ + position_; }   // in the payload
    Error error(const std::string& message) const {
        return errorAt(file_.string(), 0, "corrupt cache at payload byte " + std::to_string(base_ + position_) + ": " + message);
    }

private:
    const char* data_;
    size_t size_;
    size_t base_;
    size_t position_ = 0;
    const fs::path& file_;
};

std::string skeletonBytes(const motion::Skeleton& skeleton) {
    Writer out;
    out.count(skeleton.jointCount());
    for (const motion::Joint& joint : skeleton.joints()) {
        out.str(joint.name);
        out.pod(static_cast<int32_t>(joint.parent));
        out.floats(&joint.offset.x, 3);
        out.pod(static_cast<uint8_t>(joint.endSite.has_value()));
        const glm::vec3 end = joint.endSite.value_or(glm::vec3(0.0f));
        out.floats(&end.x, 3);
        out.str(joint.rotationOrder);
    }
    return std::move(out.bytes());
}

motion::Skeleton readSkeleton(Reader& in) {
    const uint32_t joints = in.count("skeleton joint count", kJointBytes);
    std::vector<motion::Joint> list(joints);
    for (motion::Joint& joint : list) {
        joint.name = in.str("joint name");
        joint.parent = in.pod<int32_t>("joint parent");
        std::memcpy(&joint.offset.x, in.take(12, "joint offset"), 12);
        const bool hasEnd = in.pod<uint8_t>("end site flag") != 0;
        glm::vec3 end;
        std::memcpy(&end.x, in.take(12, "end site"), 12);
        if (hasEnd) joint.endSite = end;
        joint.rotationOrder = in.str("rotation order");
    }
    try {
        return motion::Skeleton(std::move(list));
    } catch (const Error& e) {
        throw in.error(std::string("invalid skeleton: ") + e.what());
    }
}

// The first `limit` bytes of `file` (fewer when the file is shorter).
std::string readPrefix(const fs::path& file, size_t limit) {
    std::unique_ptr<FILE, int (*)(FILE*)> in(std::fopen(file.c_str(), "rb"), &std::fclose);
    if (!in) throw errorAt(file.string(), 0, "cannot open dataset cache");
    std::string bytes(limit, '\0');
    bytes.resize(std::fread(bytes.data(), 1, limit, in.get()));
    return bytes;
}

// The whole file, memory-mapped read-only (no copy; the pages come from the page cache).
class MappedFile {
public:
    explicit MappedFile(const fs::path& file) {
        const int fd = ::open(file.c_str(), O_RDONLY | O_CLOEXEC);
        if (fd < 0) throw errorAt(file.string(), 0, std::string("cannot open dataset cache: ") + std::strerror(errno));
        struct stat info {};
        if (::fstat(fd, &info) != 0) {
            ::close(fd);
            throw errorAt(file.string(), 0, std::string("cannot read dataset cache: ") + std::strerror(errno));
        }
        size_ = static_cast<size_t>(info.st_size);
        if (size_ > 0) {
            void* data = ::mmap(nullptr, size_, PROT_READ, MAP_PRIVATE | MAP_POPULATE, fd, 0);
            if (data == MAP_FAILED) {
                ::close(fd);
                throw errorAt(file.string(), 0, std::string("cannot map dataset cache: ") + std::strerror(errno));
            }
            data_ = static_cast<const char*>(data);
        }
        ::close(fd);
    }
    ~MappedFile() {
        if (data_) ::munmap(const_cast<char*>(data_), size_);
    }
    MappedFile(const MappedFile&) = delete;
    MappedFile& operator=(const MappedFile&) = delete;

    const char* data() const { return data_; }
    size_t size() const { return size_; }

private:
    const char* data_ = nullptr;
    size_t size_ = 0;
};

DatasetCacheHeader parseHeader(const char* bytes, size_t size, const fs::path& file) {
    if (size < kHeaderBytes)
        throw errorAt(file.string(), 0, "not a dataset cache: " + std::to_string(size) + " bytes, the header alone has " +
                                            std::to_string(kHeaderBytes));
    if (std::memcmp(bytes, kMagic, sizeof(kMagic)) != 0) throw errorAt(file.string(), 0, "not a dataset cache (bad magic)");
    Reader in(bytes + sizeof(kMagic), kHeaderBytes - sizeof(kMagic), file);
    DatasetCacheHeader header;
    header.version = in.pod<uint32_t>("version");
    in.pod<uint32_t>("reserved");
    header.fingerprint = in.pod<uint64_t>("fingerprint");
    header.payloadBytes = in.pod<uint64_t>("payload size");
    header.checksum = in.pod<uint64_t>("checksum");
    return header;
}

void writeClip(Writer& out, const Clip& clip, uint32_t skeleton) {
    out.str(clip.id);
    out.str(clip.source);
    out.str(clip.dataset);
    out.str(clip.scenario);
    out.pod(static_cast<uint8_t>(clip.mirrored));
    out.pod(static_cast<uint8_t>(clip.split));
    out.pod(static_cast<uint8_t>(clip.labels.has_value()));
    if (clip.labels) {
        out.str(clip.labels->content);
        out.str(clip.labels->style);
    }
    out.pod(static_cast<int32_t>(clip.firstFrame));
    out.pod(static_cast<int32_t>(clip.endFrame));
    out.count(clip.captions.size());
    for (const Caption& caption : clip.captions) {
        out.pod(static_cast<uint8_t>(caption.human));
        out.str(caption.text);
    }
    const motion::Motion& m = clip.motion;
    out.pod(skeleton);
    out.count(static_cast<size_t>(m.frameCount()));
    out.pod(m.fps());
    for (int t = 0; t < m.frameCount(); ++t) out.floats(&m.rootPosition(t).x, 3);
    for (int t = 0; t < m.frameCount(); ++t)
        for (int j = 0; j < m.jointCount(); ++j) {
            const glm::quat& q = m.localRotation(t, j);
            const float wxyz[4] = {q.w, q.x, q.y, q.z};
            out.floats(wxyz, 4);
        }
}

Clip readClip(Reader& in, const std::vector<motion::Skeleton>& skeletons) {
    Clip clip;
    clip.id = in.str("clip id");
    clip.source = in.str("clip source");
    clip.dataset = in.str("clip dataset");
    clip.scenario = in.str("clip scenario");
    clip.mirrored = in.pod<uint8_t>("mirrored flag") != 0;
    const uint8_t split = in.pod<uint8_t>("split");
    if (split >= kSplitCount) throw in.error("split " + std::to_string(split) + " of clip " + clip.id);
    clip.split = static_cast<Split>(split);
    if (in.pod<uint8_t>("labels flag") != 0) {
        ClipLabels labels;
        labels.content = in.str("content label");
        labels.style = in.str("style label");
        clip.labels = std::move(labels);
    }
    clip.firstFrame = in.pod<int32_t>("first frame");
    clip.endFrame = in.pod<int32_t>("end frame");
    clip.captions.resize(in.count("caption count", kCaptionBytes));
    for (Caption& caption : clip.captions) {
        caption.human = in.pod<uint8_t>("caption flag") != 0;
        caption.text = in.str("caption");
    }
    const uint32_t skeleton = in.pod<uint32_t>("skeleton index");
    if (skeleton >= skeletons.size()) throw in.error("skeleton index " + std::to_string(skeleton) + " of clip " + clip.id);
    const uint32_t frames = in.pod<uint32_t>("frame count");
    const float fps = in.pod<float>("fps");
    if (!(fps > 0.0f)) throw in.error("frame rate of clip " + clip.id);
    const int joints = skeletons[skeleton].jointCount();
    const char* root = in.take(uint64_t{frames} * 3 * sizeof(float), "root positions");
    const char* rotations = in.take(uint64_t{frames} * joints * 4 * sizeof(float), "rotations");
    clip.motion = motion::Motion(skeletons[skeleton], static_cast<int>(frames), fps);
    for (uint32_t t = 0; t < frames; ++t) std::memcpy(&clip.motion.rootPosition(t).x, root + t * 12, 12);
    for (uint32_t t = 0; t < frames; ++t)
        for (int j = 0; j < joints; ++j) {
            float wxyz[4];
            std::memcpy(wxyz, rotations + (static_cast<size_t>(t) * joints + j) * 16, 16);
            clip.motion.localRotation(t, j) = glm::quat(wxyz[0], wxyz[1], wxyz[2], wxyz[3]);
        }
    return clip;
}

}  // namespace

void writeDatasetCache(const Dataset& dataset, uint64_t fingerprint, const fs::path& file) {
    Writer payload;
    size_t estimate = 1024;
    for (const Clip& clip : dataset.clips)
        estimate += 1024 + static_cast<size_t>(clip.motion.frameCount()) * (3 + 4 * clip.motion.jointCount()) * sizeof(float);
    payload.reserve(estimate);
    payload.count(static_cast<size_t>(dataset.takes));

    std::unordered_map<std::string, uint32_t> skeletonIndex;
    std::vector<const std::string*> skeletons;
    std::vector<uint32_t> clipSkeleton;
    clipSkeleton.reserve(dataset.clips.size());
    for (const Clip& clip : dataset.clips) {
        auto [it, added] = skeletonIndex.emplace(skeletonBytes(clip.motion.skeleton()), static_cast<uint32_t>(skeletons.size()));
        if (added) skeletons.push_back(&it->first);
        clipSkeleton.push_back(it->second);
    }
    payload.count(skeletons.size());
    for (const std::string* bytes : skeletons) payload.bytes() += *bytes;

    payload.count(dataset.clips.size());
    const size_t table = payload.size();   // clip offsets, patched below
    for (size_t c = 0; c <= dataset.clips.size(); ++c) payload.pod(uint64_t{0});
    for (size_t c = 0; c < dataset.clips.size(); ++c) {
        payload.patch(table + 8 * c, static_cast<uint64_t>(payload.size()));
        writeClip(payload, dataset.clips[c], clipSkeleton[c]);
    }
    payload.patch(table + 8 * dataset.clips.size(), static_cast<uint64_t>(payload.size()));
    payload.count(dataset.skipped.size());
    for (const SkippedFile& skipped : dataset.skipped) {
        payload.str(skipped.path);
        payload.str(skipped.reason);
    }

    const std::string& body = payload.bytes();
    Writer header;
    header.bytes().append(kMagic, sizeof(kMagic));
    header.pod(kDatasetCacheVersion);
    header.pod(uint32_t{0});
    header.pod(fingerprint);
    header.pod(static_cast<uint64_t>(body.size()));
    header.pod(checksum64(body.data(), body.size()));
    writeFileAtomically(file, {header.bytes(), body});
}

DatasetCacheHeader readDatasetCacheHeader(const fs::path& file) {
    const std::string bytes = readPrefix(file, kHeaderBytes);
    return parseHeader(bytes.data(), bytes.size(), file);
}

Dataset readDatasetCache(const fs::path& file, DatasetCacheHeader* headerOut) {
    const MappedFile bytes(file);
    const DatasetCacheHeader header = parseHeader(bytes.data(), bytes.size(), file);
    if (headerOut) *headerOut = header;
    if (header.version != kDatasetCacheVersion)
        throw errorAt(file.string(), 0, "dataset cache version " + std::to_string(header.version) + ", this build reads version " +
                                            std::to_string(kDatasetCacheVersion));
    if (bytes.size() - kHeaderBytes != header.payloadBytes)
        throw errorAt(file.string(), 0, "truncated dataset cache: the header announces " + std::to_string(header.payloadBytes) +
                                            " payload bytes, the file holds " + std::to_string(bytes.size() - kHeaderBytes));
    const char* body = bytes.data() + kHeaderBytes;
    if (checksum64(body, header.payloadBytes) != header.checksum)
        throw errorAt(file.string(), 0, "corrupt dataset cache: payload checksum mismatch");

    Reader in(body, header.payloadBytes, file);
    Dataset dataset;
    const uint32_t takes = in.pod<uint32_t>("take count");
    if (takes > static_cast<uint32_t>(std::numeric_limits<int>::max())) throw in.error("take count " + std::to_string(takes));
    dataset.takes = static_cast<int>(takes);
    std::vector<motion::Skeleton> skeletons(in.count("skeleton count", kSkeletonBytes));
    for (motion::Skeleton& skeleton : skeletons) skeleton = readSkeleton(in);

    // Clip records, parsed on two threads: each takes a contiguous half (by bytes) of the table.
    const size_t clips = in.count("clip count", kClipBytes);
    const char* table = in.take(8 * (clips + 1), "clip offsets");
    std::vector<uint64_t> offsets(clips + 1);
    std::memcpy(offsets.data(), table, 8 * offsets.size());
    dataset.clips.resize(clips);
    for (size_t c = 0; c < clips; ++c)
        if (offsets[c] > offsets[c + 1] || offsets[c + 1] > header.payloadBytes)
            throw in.error("clip offset table is not increasing at entry " + std::to_string(c));
    if (offsets[0] != in.offset()) throw in.error("first clip offset " + std::to_string(offsets[0]));
    const auto parseRange = [&](size_t first, size_t end) {
        for (size_t c = first; c < end; ++c) {
            Reader record(body + offsets[c], offsets[c + 1] - offsets[c], file, offsets[c]);
            dataset.clips[c] = readClip(record, skeletons);
            if (!record.atEnd()) throw record.error("clip " + dataset.clips[c].id + " is longer than its record");
        }
    };
    const size_t middle = static_cast<size_t>(
        std::lower_bound(offsets.begin(), offsets.end() - 1, (offsets.front() + offsets.back()) / 2) - offsets.begin());
    std::exception_ptr failure;
    std::thread helper([&] {
        try {
            parseRange(middle, clips);
        } catch (...) {
            failure = std::current_exception();
        }
    });
    try {
        parseRange(0, middle);
    } catch (...) {
        helper.join();
        throw;
    }
    helper.join();
    if (failure) std::rethrow_exception(failure);
    in.take(offsets.back() - in.offset(), "clip records");

    dataset.skipped.resize(in.count("skipped count", kSkippedBytes));
    for (SkippedFile& skipped : dataset.skipped) {
        skipped.path = in.str("skipped path");
        skipped.reason = in.str("skip reason");
    }
    if (!in.atEnd()) throw in.error("unexpected bytes after the last record");
    return dataset;
}

}  // namespace momask::data
