#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <fstream>
#include <initializer_list>
#include <iterator>

#include <nlohmann/json.hpp>

#include "TestData.h"
#include "engine/util/Error.h"
#include "engine/util/SafeTensors.h"

using namespace momask;

namespace {

std::vector<uint8_t> u64le(uint64_t n) {
    std::vector<uint8_t> out(8);
    for (int i = 0; i < 8; ++i) out[i] = static_cast<uint8_t>(n >> (8 * i));
    return out;
}

// 8-byte length + header text + data, assembled by hand as the format describes.
std::vector<uint8_t> assemble(const std::string& header, const std::vector<uint8_t>& data) {
    std::vector<uint8_t> out = u64le(header.size());
    out.insert(out.end(), header.begin(), header.end());
    out.insert(out.end(), data.begin(), data.end());
    return out;
}

std::vector<uint8_t> floatBytes(std::initializer_list<float> values) {
    std::vector<uint8_t> out(values.size() * 4);
    std::memcpy(out.data(), values.begin(), out.size());
    return out;
}

void writeBytes(const std::filesystem::path& path, const std::vector<uint8_t>& bytes) {
    std::ofstream out(path, std::ios::binary);
    out.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
}

std::vector<uint8_t> readBytes(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// Reading `bytes` must throw momask::Error whose message names the file and contains `needle`.
void expectReadError(const std::vector<uint8_t>& bytes, const std::string& needle) {
    const auto path = test::scratchDir() / "bad.safetensors";
    writeBytes(path, bytes);
    try {
        readSafeTensors(path);
        ADD_FAILURE() << "no error for a file that should mention '" << needle << "'";
    } catch (const Error& e) {
        const std::string msg = e.what();
        EXPECT_NE(msg.find(path.string()), std::string::npos) << msg;
        EXPECT_NE(msg.find(needle), std::string::npos) << msg;
    }
}

const std::string kGoodTensor = R"("a":{"dtype":"F32","shape":[2],"data_offsets":[0,8]})";

}  // namespace

TEST(SafeTensors, ReadsAHandAssembledFile) {
    const std::string header = R"({"__metadata__":{"format":"pt","joints":"21"},)"
                               R"("w":{"dtype":"F32","shape":[2,2],"data_offsets":[0,16]},)"
                               R"("b":{"dtype":"I64","shape":[],"data_offsets":[16,24]}})";
    std::vector<uint8_t> data = floatBytes({1.0f, -2.0f, 0.5f, 3.25f});
    const auto seven = u64le(7);
    data.insert(data.end(), seven.begin(), seven.end());
    const auto path = test::scratchDir() / "hand.safetensors";
    writeBytes(path, assemble(header, data));

    const SafeTensorsFile f = readSafeTensors(path);
    ASSERT_EQ(f.tensors.size(), 2u);
    EXPECT_EQ(f.metadata.at("format"), "pt");
    EXPECT_EQ(f.metadata.at("joints"), "21");
    const RawTensor& w = f.tensors.at("w");
    EXPECT_EQ(w.dtype, DType::F32);
    EXPECT_EQ(w.shape, (std::vector<int64_t>{2, 2}));
    EXPECT_EQ(w.toFloats(), (std::vector<float>{1.0f, -2.0f, 0.5f, 3.25f}));
    const RawTensor& b = f.tensors.at("b");
    EXPECT_EQ(b.dtype, DType::I64);
    EXPECT_TRUE(b.shape.empty());
    EXPECT_EQ(b.elementCount(), 1);
    EXPECT_EQ(b.bytes, seven);
}

TEST(SafeTensors, WriterFollowsTheByteLayout) {
    SafeTensorsFile f;
    f.tensors["z"] = RawTensor::fromFloats({1.5f, 2.5f, 3.5f}, {3});
    f.tensors["a"] = RawTensor::fromFloats({-1.0f}, {1, 1});
    f.metadata["layout"] = "1";
    const auto path = test::scratchDir() / "out.safetensors";
    writeSafeTensors(f, path);
    EXPECT_FALSE(std::filesystem::exists(path.string() + ".tmp"));

    const std::vector<uint8_t> bytes = readBytes(path);
    ASSERT_GE(bytes.size(), 8u);
    uint64_t n = 0;
    for (int i = 0; i < 8; ++i) n |= static_cast<uint64_t>(bytes[i]) << (8 * i);
    EXPECT_EQ(n % 8, 0u) << "header padded to a multiple of 8";
    ASSERT_EQ(bytes.size(), 8 + n + 16);
    const std::string text(bytes.begin() + 8, bytes.begin() + 8 + static_cast<std::ptrdiff_t>(n));
    EXPECT_EQ(text.find_first_not_of(' ', text.rfind('}') + 1), std::string::npos) << "padding is spaces";
    const auto header = nlohmann::json::parse(text);
    EXPECT_EQ(header["__metadata__"]["layout"], "1");
    // Names sorted: "a" first in the data section, then "z".
    EXPECT_EQ(header["a"]["dtype"], "F32");
    EXPECT_EQ(header["a"]["shape"], nlohmann::json({1, 1}));
    EXPECT_EQ(header["a"]["data_offsets"], nlohmann::json({0, 4}));
    EXPECT_EQ(header["z"]["shape"], nlohmann::json({3}));
    EXPECT_EQ(header["z"]["data_offsets"], nlohmann::json({4, 16}));
    const std::vector<uint8_t> data(bytes.begin() + 8 + static_cast<std::ptrdiff_t>(n), bytes.end());
    EXPECT_EQ(data, floatBytes({-1.0f, 1.5f, 2.5f, 3.5f}));

    const SafeTensorsFile back = readSafeTensors(path);
    EXPECT_EQ(back.metadata, f.metadata);
    EXPECT_EQ(back.tensors.at("z").toFloats(), (std::vector<float>{1.5f, 2.5f, 3.5f}));
    EXPECT_EQ(back.tensors.at("a").shape, (std::vector<int64_t>{1, 1}));
}

TEST(SafeTensors, RoundTripsEveryDtypeAndEmptyTensors) {
    SafeTensorsFile f;
    const DType all[] = {DType::F32, DType::F16, DType::BF16, DType::F64, DType::I64, DType::I32, DType::U8, DType::BOOL};
    for (DType d : all) {
        RawTensor t;
        t.dtype = d;
        t.shape = {3};
        for (size_t i = 0; i < 3 * dtypeSize(d); ++i) t.bytes.push_back(static_cast<uint8_t>(i + 1));
        f.tensors[dtypeName(d)] = t;
        EXPECT_EQ(dtypeFromName(dtypeName(d)), d);
    }
    f.tensors["empty"] = RawTensor::fromFloats({}, {0, 4});
    const auto path = test::scratchDir() / "all.safetensors";
    writeSafeTensors(f, path);
    const SafeTensorsFile back = readSafeTensors(path);
    ASSERT_EQ(back.tensors.size(), f.tensors.size());
    for (const auto& [name, t] : f.tensors) {
        EXPECT_EQ(back.tensors.at(name).dtype, t.dtype) << name;
        EXPECT_EQ(back.tensors.at(name).shape, t.shape) << name;
        EXPECT_EQ(back.tensors.at(name).bytes, t.bytes) << name;
    }
}

TEST(SafeTensors, ConvertsHalfAndBFloat16AndDoubleToFloat) {
    RawTensor h;
    h.dtype = DType::F16;
    h.shape = {6};
    // 1.0, -2.0, 0.5, 65504 (max), 2^-24 (smallest subnormal), +inf
    for (uint16_t v : {0x3c00, 0xc000, 0x3800, 0x7bff, 0x0001, 0x7c00}) {
        h.bytes.push_back(static_cast<uint8_t>(v & 0xff));
        h.bytes.push_back(static_cast<uint8_t>(v >> 8));
    }
    const std::vector<float> hf = h.toFloats();
    EXPECT_EQ(hf[0], 1.0f);
    EXPECT_EQ(hf[1], -2.0f);
    EXPECT_EQ(hf[2], 0.5f);
    EXPECT_EQ(hf[3], 65504.0f);
    EXPECT_EQ(hf[4], std::ldexp(1.0f, -24));
    EXPECT_TRUE(std::isinf(hf[5]));

    RawTensor b;
    b.dtype = DType::BF16;
    b.shape = {2};
    b.bytes = {0x80, 0x3f, 0x49, 0xc0};   // 1.0 (0x3f80), -3.140625 (0xc049)
    EXPECT_EQ(b.toFloats(), (std::vector<float>{1.0f, -3.140625f}));

    RawTensor d;
    d.dtype = DType::F64;
    d.shape = {1};
    const double pi = 3.14159265358979;
    d.bytes.resize(8);
    std::memcpy(d.bytes.data(), &pi, 8);
    EXPECT_FLOAT_EQ(d.toFloats()[0], static_cast<float>(pi));

    RawTensor i;
    i.dtype = DType::I32;
    i.shape = {1};
    i.bytes = {1, 0, 0, 0};
    EXPECT_THROW(i.toFloats(), Error);
    EXPECT_THROW(RawTensor::fromFloats({1.0f, 2.0f}, {3}), Error);
}

TEST(SafeTensors, WriterRejectsInconsistentTensorsAndUnwritablePaths) {
    SafeTensorsFile f;
    RawTensor t = RawTensor::fromFloats({1.0f, 2.0f}, {2});
    t.bytes.pop_back();
    f.tensors["short"] = t;
    const auto dir = test::scratchDir();
    EXPECT_THROW(writeSafeTensors(f, dir / "x.safetensors"), Error);
    SafeTensorsFile ok;
    ok.tensors["a"] = RawTensor::fromFloats({1.0f}, {1});
    EXPECT_THROW(writeSafeTensors(ok, dir / "no-such-dir" / "x.safetensors"), Error);
}

TEST(SafeTensors, MalformedFilesNameTheFileAndTheField) {
    const std::vector<uint8_t> eight = floatBytes({1.0f, 2.0f});
    expectReadError({1, 2, 3}, "truncated");
    expectReadError(u64le(1000), "header length 1000 exceeds");
    {
        std::vector<uint8_t> cut = assemble("{" + kGoodTensor + "}", eight);
        cut.resize(cut.size() - 3);   // tensor data cut short
        expectReadError(cut, "tensor 'a': field 'data_offsets' [0, 8) runs past");
    }
    expectReadError(assemble("{\"a\": [1,", {}), "not valid JSON");
    expectReadError(assemble("[1, 2]", {}), "must be a JSON object");
    expectReadError(assemble(R"({"a":{"shape":[2],"data_offsets":[0,8]}})", eight), "tensor 'a': missing field 'dtype'");
    expectReadError(assemble(R"({"a":{"dtype":"F32","data_offsets":[0,8]}})", eight), "tensor 'a': missing field 'shape'");
    expectReadError(assemble(R"({"a":{"dtype":"F32","shape":[2]}})", eight), "tensor 'a': missing field 'data_offsets'");
    expectReadError(assemble(R"({"a":{"dtype":"F8_E4M3","shape":[2],"data_offsets":[0,8]}})", eight),
                    "field 'dtype' has unknown value 'F8_E4M3'");
    expectReadError(assemble(R"({"a":{"dtype":7,"shape":[2],"data_offsets":[0,8]}})", eight), "field 'dtype' must be a string");
    expectReadError(assemble(R"({"a":{"dtype":"F32","shape":[-2],"data_offsets":[0,8]}})", eight), "field 'shape' must hold");
    expectReadError(assemble(R"({"a":{"dtype":"F32","shape":[2],"data_offsets":[0]}})", eight), "field 'data_offsets' must be");
    expectReadError(assemble(R"({"a":{"dtype":"F32","shape":[2],"data_offsets":[8,0]}})", eight), "begin > end");
    expectReadError(assemble(R"({"a":{"dtype":"F32","shape":[3],"data_offsets":[0,8]}})", eight),
                    "tensor 'a': field 'data_offsets' spans 8 bytes, but shape [3] of F32 needs 12");
    expectReadError(assemble(R"({"a":{"dtype":"F32","shape":[2],"data_offsets":[0,8]},)"
                             R"("b":{"dtype":"F32","shape":[1],"data_offsets":[4,8]}})",
                             eight),
                    "overlaps tensor 'a'");
    expectReadError(assemble(R"({"a":{"dtype":"F32","shape":[1],"data_offsets":[4,8]}})", eight), "leaves bytes [0, 4)");
    expectReadError(assemble(R"({"a":{"dtype":"F32","shape":[1],"data_offsets":[0,4]}})", eight), "cover only 4");
    expectReadError(assemble(R"({"__metadata__":{"k":1},)" + kGoodTensor + "}", eight), "field '__metadata__.k' must be a string");
    expectReadError(assemble(R"({"__metadata__":[1],)" + kGoodTensor + "}", eight), "field '__metadata__' must be an object");
    expectReadError(assemble(R"({"a":5})", {}), "tensor 'a': expected a JSON object");
}

TEST(SafeTensors, MissingFileIsAnError) {
    const auto path = test::scratchDir() / "absent.safetensors";
    try {
        readSafeTensors(path);
        FAIL() << "expected an error";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find(path.string()), std::string::npos);
    }
}
