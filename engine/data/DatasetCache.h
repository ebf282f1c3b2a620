#pragma once
// The binary dataset cache, `dataset.bin`: a whole Dataset (clips with motions, captions, labels,
// splits, plus the skipped files), so that loading takes a fraction of a second instead of
// re-parsing every BVH.
//
// Layout (little-endian; floats are IEEE-754 binary32):
//   header, 40 bytes:
//     char[8]  magic "MMDSCACH"
//     u32      format version (kDatasetCacheVersion)      u32 reserved (0)
//     u64      fingerprint of the sources and build options (set by DatasetBuilder)
//     u64      payload size in bytes                        u64 checksum64 of the payload
//   payload:
//     u32 takes
//     u32 skeleton count, each: u32 joints, then per joint: str name, i32 parent, f32[3] offset,
//         u8 has end site, f32[3] end site, str rotation order
//     u32 clip count C, u64[C + 1] payload offsets of the clip records (the last: their end),
//     C clip records, each: str id, str source, str dataset, str scenario, u8 mirrored, u8 split,
//         u8 has labels [, str content, str style], i32 first frame, i32 end frame,
//         u32 captions, each: u8 human, str text,
//         u32 skeleton index, u32 frames T, f32 fps, f32[T][3] root positions,
//         f32[T][J][4] local rotations as quaternions (w, x, y, z)
//     u32 skipped count, each: str path, str reason
//   str = u32 byte length + UTF-8 bytes.
// Writes are atomic (PATH.tmp, then rename). A truncated or corrupt file, a wrong magic or a
// version this build does not read gives momask::Error naming the file and what is wrong.
// Reading maps the file and parses the clip records on two threads (the offset table makes each
// record independent); the result does not depend on the threads.
#include <cstdint>
#include <filesystem>

#include "engine/data/Dataset.h"

namespace momask::data {

constexpr uint32_t kDatasetCacheVersion = 2;

struct DatasetCacheHeader {
    uint32_t version = 0;
    uint64_t fingerprint = 0;
    uint64_t payloadBytes = 0;
    uint64_t checksum = 0;
};

void writeDatasetCache(const Dataset& dataset, uint64_t fingerprint, const std::filesystem::path& file);
// Reads only the header (any version); momask::Error if the file is missing, too short or not a cache.
DatasetCacheHeader readDatasetCacheHeader(const std::filesystem::path& file);
// Reads and verifies the whole file (version, size, checksum, structure).
Dataset readDatasetCache(const std::filesystem::path& file, DatasetCacheHeader* header = nullptr);

}  // namespace momask::data
