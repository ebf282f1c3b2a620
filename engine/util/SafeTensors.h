#pragma once
// The safetensors format (https://huggingface.co/docs/safetensors), torch-free:
// 8-byte little-endian header length N, N bytes of JSON {name: {dtype, shape, data_offsets}},
// optional "__metadata__" (string -> string), then the raw little-endian tensor bytes.
// data_offsets are [begin, end) byte offsets into the data section (which starts at 8 + N);
// together the tensors cover the data section exactly, without gaps or overlaps.
// Readable from Python's `safetensors` package; our writer sorts names, lays the tensors out in
// name order and pads the header with spaces so that N is a multiple of 8.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace momask {

enum class DType { F32, F16, BF16, F64, I64, I32, U8, BOOL };

// The format's dtype string ("F32", "F16", "BF16", "F64", "I64", "I32", "U8", "BOOL").
const char* dtypeName(DType dtype);
// nullopt for a string that is not one of the names above.
std::optional<DType> dtypeFromName(const std::string& name);
// Bytes per element.
size_t dtypeSize(DType dtype);

struct RawTensor {
    DType dtype = DType::F32;
    std::vector<int64_t> shape;        // [] is a scalar (one element)
    std::vector<uint8_t> bytes;        // little-endian element data, product(shape) * size(dtype)
    int64_t elementCount() const;      // product(shape)
    // Convenience for float data (F32/F16/BF16/F64 converted to float); throws momask::Error for
    // any other dtype or when bytes.size() does not match the shape.
    std::vector<float> toFloats() const;
    // F32 tensor; throws momask::Error if values.size() != product(shape).
    static RawTensor fromFloats(const std::vector<float>& values, std::vector<int64_t> shape);
};

struct SafeTensorsFile {
    std::map<std::string, RawTensor> tensors;
    std::map<std::string, std::string> metadata;
};

// Errors (truncated file, header length past the end, bad JSON, a missing or mistyped field,
// unknown dtype, offsets out of range, overlapping or leaving gaps, byte count not matching the
// shape) are momask::Error messages that name the file, the tensor and the field.
SafeTensorsFile readSafeTensors(const std::filesystem::path& path);
// Atomic (PATH.tmp + rename). Throws momask::Error naming the tensor if its byte count does not
// match its shape, and naming the file if it cannot be written.
void writeSafeTensors(const SafeTensorsFile& file, const std::filesystem::path& path);

}  // namespace momask
