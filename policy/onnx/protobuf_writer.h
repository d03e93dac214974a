// The protocol-buffers wire format, write side only: what an ONNX file needs (varints, 32-bit
// floats, length-delimited strings and nested messages). Written out instead of linking
// libprotobuf, which would also need onnx.proto compiled at build time for ~60 lines of encoding.
// https://protobuf.dev/programming-guides/encoding/
#pragma once

#include <cstdint>
#include <cstring>
#include <string>

namespace hmloco::onnx {

class ProtoWriter {
 public:
  // Field `number` as a varint (int32 / int64 / enum / bool).
  ProtoWriter& Int(int number, int64_t value) {
    Tag(number, 0);
    Varint(static_cast<uint64_t>(value));
    return *this;
  }
  // Field `number` as a 32-bit float.
  ProtoWriter& Float(int number, float value) {
    Tag(number, 5);
    char bytes[4];
    std::memcpy(bytes, &value, 4);  // little-endian on every platform hmloco builds for
    out_.append(bytes, 4);
    return *this;
  }
  // Field `number` as bytes: a string, raw tensor data, or a nested message's encoding.
  ProtoWriter& Bytes(int number, const std::string& bytes) {
    Tag(number, 2);
    Varint(bytes.size());
    out_ += bytes;
    return *this;
  }
  ProtoWriter& Message(int number, const ProtoWriter& message) {
    return Bytes(number, message.str());
  }
  const std::string& str() const { return out_; }

 private:
  void Tag(int number, int wire_type) {
    Varint((static_cast<uint64_t>(number) << 3) | static_cast<uint64_t>(wire_type));
  }
  void Varint(uint64_t v) {
    while (v >= 0x80) {
      out_.push_back(static_cast<char>((v & 0x7F) | 0x80));
      v >>= 7;
    }
    out_.push_back(static_cast<char>(v));
  }
  std::string out_;
};

}  // namespace hmloco::onnx
