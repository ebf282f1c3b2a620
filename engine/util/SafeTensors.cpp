#include "engine/util/SafeTensors.h"

#include <algorithm>
#include <array>
#include <cstring>
#include <fstream>
#include <iterator>
#include <limits>

#include <nlohmann/json.hpp>

#include "engine/util/Error.h"

static_assert(__BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__, "safetensors I/O copies little-endian bytes as they are");

namespace momask {
namespace {

constexpr std::array<DType, 8> kAllDTypes{DType::F32, DType::F16, DType::BF16, DType::F64,
                                          DType::I64, DType::I32, DType::U8,   DType::BOOL};
// The reference implementation refuses headers above 100 MB; so do we (a corrupt length would
// otherwise ask for gigabytes).
constexpr uint64_t kMaxHeaderBytes = 100'000'000;

float halfToFloat(uint16_t h) {
    const uint32_t sign = static_cast<uint32_t>(h & 0x8000u) << 16;
    const int exponent = (h >> 10) & 0x1f;
    uint32_t mantissa = h & 0x3ffu;
    uint32_t bits;
    if (exponent == 0x1f) {
        bits = sign | 0x7f800000u | (mantissa << 13);   // inf / nan
    } else if (exponent != 0) {
        bits = sign | (static_cast<uint32_t>(exponent + 112) << 23) | (mantissa << 13);
    } else if (mantissa == 0) {
        bits = sign;   // signed zero
    } else {   // subnormal half: renormalise
        int e = 113;
        while (!(mantissa & 0x400u)) {
            mantissa <<= 1;
            --e;
        }
        bits = sign | (static_cast<uint32_t>(e) << 23) | ((mantissa & 0x3ffu) << 13);
    }
    float f;
    std::memcpy(&f, &bits, sizeof f);
    return f;
}

// product(shape), or nullopt on a negative dimension or overflow.
std::optional<int64_t> checkedProduct(const std::vector<int64_t>& shape) {
    int64_t n = 1;
    for (int64_t d : shape) {
        if (d < 0) return std::nullopt;
        if (d != 0 && n > std::numeric_limits<int64_t>::max() / d) return std::nullopt;
        n *= d;
    }
    return n;
}

std::string shapeText(const std::vector<int64_t>& shape) {
    std::string s = "[";
    for (size_t i = 0; i < shape.size(); ++i) s += (i ? ", " : "") + std::to_string(shape[i]);
    return s + "]";
}

struct Entry {
    std::string name;
    RawTensor tensor;
    uint64_t begin = 0, end = 0;
};

Entry parseEntry(const std::string& file, const std::string& name, const nlohmann::json& value) {
    const std::string where = "tensor '" + name + "'";
    if (!value.is_object()) throw errorAt(file, 0, where + ": expected a JSON object");
    Entry e{name, {}, 0, 0};

    const auto dtype = value.find("dtype");
    if (dtype == value.end()) throw errorAt(file, 0, where + ": missing field 'dtype'");
    if (!dtype->is_string()) throw errorAt(file, 0, where + ": field 'dtype' must be a string");
    const auto parsed = dtypeFromName(dtype->get<std::string>());
    if (!parsed) throw errorAt(file, 0, where + ": field 'dtype' has unknown value '" + dtype->get<std::string>() + "'");
    e.tensor.dtype = *parsed;

    const auto shape = value.find("shape");
    if (shape == value.end()) throw errorAt(file, 0, where + ": missing field 'shape'");
    if (!shape->is_array()) throw errorAt(file, 0, where + ": field 'shape' must be an array");
    for (const auto& d : *shape) {
        if (!d.is_number_unsigned() || d.get<uint64_t>() > static_cast<uint64_t>(std::numeric_limits<int64_t>::max()))
            throw errorAt(file, 0, where + ": field 'shape' must hold non-negative integers");
        e.tensor.shape.push_back(d.get<int64_t>());
    }

    const auto offsets = value.find("data_offsets");
    if (offsets == value.end()) throw errorAt(file, 0, where + ": missing field 'data_offsets'");
    if (!offsets->is_array() || offsets->size() != 2 || !(*offsets)[0].is_number_unsigned() ||
        !(*offsets)[1].is_number_unsigned())
        throw errorAt(file, 0, where + ": field 'data_offsets' must be [begin, end] with non-negative integers");
    e.begin = (*offsets)[0].get<uint64_t>();
    e.end = (*offsets)[1].get<uint64_t>();
    if (e.begin > e.end) throw errorAt(file, 0, where + ": field 'data_offsets' has begin > end");

    const auto count = checkedProduct(e.tensor.shape);
    const uint64_t size = dtypeSize(e.tensor.dtype);
    if (!count || static_cast<uint64_t>(*count) > std::numeric_limits<uint64_t>::max() / size)
        throw errorAt(file, 0, where + ": field 'shape' " + shapeText(e.tensor.shape) + " is too large");
    const uint64_t expected = static_cast<uint64_t>(*count) * size;
    if (e.end - e.begin != expected)
        throw errorAt(file, 0, where + ": field 'data_offsets' spans " + std::to_string(e.end - e.begin) +
                                   " bytes, but shape " + shapeText(e.tensor.shape) + " of " +
                                   dtypeName(e.tensor.dtype) + " needs " + std::to_string(expected));
    return e;
}

std::map<std::string, std::string> parseMetadata(const std::string& file, const nlohmann::json& value) {
    if (!value.is_object()) throw errorAt(file, 0, "field '__metadata__' must be an object of strings");
    std::map<std::string, std::string> out;
    for (const auto& [key, v] : value.items()) {
        if (!v.is_string()) throw errorAt(file, 0, "field '__metadata__." + key + "' must be a string");
        out[key] = v.get<std::string>();
    }
    return out;
}

SafeTensorsFile parseSafeTensors(const std::string& file, const std::vector<uint8_t>& bytes) {
    if (bytes.size() < 8)
        throw errorAt(file, 0, "truncated: " + std::to_string(bytes.size()) + " bytes, too short for the 8-byte header length");
    uint64_t headerBytes = 0;
    std::memcpy(&headerBytes, bytes.data(), 8);
    if (headerBytes > bytes.size() - 8)
        throw errorAt(file, 0, "header length " + std::to_string(headerBytes) + " exceeds the " +
                                   std::to_string(bytes.size() - 8) + " bytes after it (truncated file?)");
    if (headerBytes > kMaxHeaderBytes)
        throw errorAt(file, 0, "header length " + std::to_string(headerBytes) + " exceeds the 100 MB limit");

    const auto headerBegin = bytes.begin() + 8;
    nlohmann::json header;
    try {
        header = nlohmann::json::parse(headerBegin, headerBegin + static_cast<std::ptrdiff_t>(headerBytes));
    } catch (const nlohmann::json::exception& ex) {
        throw errorAt(file, 0, std::string("header is not valid JSON: ") + ex.what());
    }
    if (!header.is_object()) throw errorAt(file, 0, "header must be a JSON object");

    SafeTensorsFile out;
    std::vector<Entry> entries;
    for (const auto& [key, value] : header.items()) {
        if (key == "__metadata__")
            out.metadata = parseMetadata(file, value);
        else
            entries.push_back(parseEntry(file, key, value));
    }

    const uint64_t dataBytes = bytes.size() - 8 - headerBytes;
    std::sort(entries.begin(), entries.end(), [](const Entry& a, const Entry& b) {
        return a.begin != b.begin ? a.begin < b.begin : a.end < b.end;
    });
    uint64_t covered = 0;
    std::string previous;
    for (const Entry& e : entries) {
        const std::string where = "tensor '" + e.name + "': field 'data_offsets' [" + std::to_string(e.begin) + ", " +
                                  std::to_string(e.end) + ")";
        if (e.end > dataBytes)
            throw errorAt(file, 0, where + " runs past the " + std::to_string(dataBytes) + "-byte data section");
        if (e.begin < covered) throw errorAt(file, 0, where + " overlaps tensor '" + previous + "'");
        if (e.begin > covered)
            throw errorAt(file, 0, where + " leaves bytes [" + std::to_string(covered) + ", " + std::to_string(e.begin) +
                                       ") of the data section unused");
        covered = e.end;
        previous = e.name;
    }
    if (covered != dataBytes)
        throw errorAt(file, 0, "data section has " + std::to_string(dataBytes) + " bytes but the tensors' data_offsets cover only " +
                                   std::to_string(covered));

    const auto dataBegin = headerBegin + static_cast<std::ptrdiff_t>(headerBytes);
    for (Entry& e : entries) {
        e.tensor.bytes.assign(dataBegin + static_cast<std::ptrdiff_t>(e.begin), dataBegin + static_cast<std::ptrdiff_t>(e.end));
        out.tensors.emplace(e.name, std::move(e.tensor));
    }
    return out;
}

}  // namespace

const char* dtypeName(DType dtype) {
    switch (dtype) {
        case DType::F32: return "F32";
        case DType::F16: return "F16";
        case DType::BF16: return "BF16";
        case DType::F64: return "F64";
        case DType::I64: return "I64";
        case DType::I32: return "I32";
        case DType::U8: return "U8";
        case DType::BOOL: return "BOOL";
    }
    return "?";
}

std::optional<DType> dtypeFromName(const std::string& name) {
    for (DType d : kAllDTypes)
        if (name == dtypeName(d)) return d;
    return std::nullopt;
}

size_t dtypeSize(DType dtype) {
    switch (dtype) {
        case DType::F64: case DType::I64: return 8;
        case DType::F32: case DType::I32: return 4;
        case DType::F16: case DType::BF16: return 2;
        case DType::U8: case DType::BOOL: return 1;
    }
    return 1;
}

int64_t RawTensor::elementCount() const {
    const auto n = checkedProduct(shape);
    if (!n) throw Error("tensor shape " + shapeText(shape) + " is negative or too large");
    return *n;
}

std::vector<float> RawTensor::toFloats() const {
    const auto n = static_cast<size_t>(elementCount());
    if (bytes.size() != n * dtypeSize(dtype))
        throw Error("tensor of shape " + shapeText(shape) + " and dtype " + dtypeName(dtype) + " has " +
                    std::to_string(bytes.size()) + " bytes, expected " + std::to_string(n * dtypeSize(dtype)));
    std::vector<float> out(n);
    switch (dtype) {
        case DType::F32:
            if (n) std::memcpy(out.data(), bytes.data(), n * 4);
            break;
        case DType::F64:
            for (size_t i = 0; i < n; ++i) {
                double d;
                std::memcpy(&d, bytes.data() + 8 * i, 8);
                out[i] = static_cast<float>(d);
            }
            break;
        case DType::F16:
            for (size_t i = 0; i < n; ++i) {
                uint16_t h;
                std::memcpy(&h, bytes.data() + 2 * i, 2);
                out[i] = halfToFloat(h);
            }
            break;
        case DType::BF16:
            for (size_t i = 0; i < n; ++i) {
                uint16_t h;
                std::memcpy(&h, bytes.data() + 2 * i, 2);
                const uint32_t bits = static_cast<uint32_t>(h) << 16;
                std::memcpy(&out[i], &bits, 4);
            }
            break;
        default:
            throw Error(std::string("tensor dtype ") + dtypeName(dtype) + " is not a floating-point type (F32, F16, BF16 or F64)");
    }
    return out;
}

RawTensor RawTensor::fromFloats(const std::vector<float>& values, std::vector<int64_t> shape) {
    RawTensor t;
    t.dtype = DType::F32;
    t.shape = std::move(shape);
    if (static_cast<size_t>(t.elementCount()) != values.size())
        throw Error("fromFloats: shape " + shapeText(t.shape) + " does not hold " + std::to_string(values.size()) + " values");
    t.bytes.resize(values.size() * 4);
    if (!values.empty()) std::memcpy(t.bytes.data(), values.data(), t.bytes.size());
    return t;
}

SafeTensorsFile readSafeTensors(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw errorAt(path.string(), 0, "cannot open for reading");
    std::vector<uint8_t> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (in.bad()) throw errorAt(path.string(), 0, "read failed");
    return parseSafeTensors(path.string(), bytes);
}

void writeSafeTensors(const SafeTensorsFile& file, const std::filesystem::path& path) {
    nlohmann::json header = nlohmann::json::object();
    if (!file.metadata.empty()) header["__metadata__"] = file.metadata;
    uint64_t offset = 0;
    for (const auto& [name, t] : file.tensors) {
        if (name == "__metadata__") throw errorAt(path.string(), 0, "a tensor may not be named '__metadata__'");
        const auto count = checkedProduct(t.shape);
        if (!count || t.bytes.size() != static_cast<uint64_t>(*count) * dtypeSize(t.dtype))
            throw errorAt(path.string(), 0, "tensor '" + name + "': " + std::to_string(t.bytes.size()) +
                                                " bytes do not match shape " + shapeText(t.shape) + " of " + dtypeName(t.dtype));
        header[name] = {{"dtype", dtypeName(t.dtype)}, {"shape", t.shape}, {"data_offsets", {offset, offset + t.bytes.size()}}};
        offset += t.bytes.size();
    }
    std::string text = header.dump();
    text.append((8 - text.size() % 8) % 8, ' ');

    const std::filesystem::path tmp = path.string() + ".tmp";
    {
        std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
        if (!out) throw errorAt(tmp.string(), 0, "cannot open for writing");
        const uint64_t n = text.size();
        char length[8];
        std::memcpy(length, &n, 8);
        out.write(length, 8);
        out.write(text.data(), static_cast<std::streamsize>(text.size()));
        for (const auto& entry : file.tensors)
            out.write(reinterpret_cast<const char*>(entry.second.bytes.data()), static_cast<std::streamsize>(entry.second.bytes.size()));
        out.flush();
        if (!out) throw errorAt(tmp.string(), 0, "write failed (disk full?)");
    }
    std::error_code ec;
    std::filesystem::rename(tmp, path, ec);
    if (ec) {
        const std::string why = ec.message();
        std::filesystem::remove(tmp, ec);
        throw errorAt(path.string(), 0, "cannot replace the file: " + why);
    }
}

}  // namespace momask
