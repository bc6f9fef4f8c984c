#pragma once
// A bounds-checked reader of classic CDR (XCDR1), the encoding of ROS 2 messages: a 4-byte
// encapsulation header (0x00 0x00 big endian, 0x00 0x01 little endian, then two option bytes),
// then the fields, each primitive aligned to its size (at most 8) relative to the first byte
// after the header; strings as a uint32 length that counts the terminating NUL, then the bytes;
// sequences as a uint32 element count, then the elements; fixed arrays as the elements alone.
#include <array>
#include <bit>
#include <cstdint>
#include <cstring>
#include <string>

#include "backend.hpp"

namespace navtune::recording {

class CdrReader {
 public:
  explicit CdrReader(Bytes data) {
    if (data.size < 4) {
      throw DecodeFailure("CDR payload of " + std::to_string(data.size) + " bytes has no 4-byte encapsulation header");
    }
    if (data.data[0] != 0 || data.data[1] > 1) {
      throw DecodeFailure("unsupported CDR encapsulation kind 0x" + hex(data.data[0]) + hex(data.data[1]) +
                          " (expected 0x0000 CDR_BE or 0x0001 CDR_LE)");
    }
    const bool little = data.data[1] == 1;
    swap_ = little != (std::endian::native == std::endian::little);
    base_ = data.data + 4;
    size_ = data.size - 4;
  }

  /// Names the field being read, for the error message of a payload that ends too early.
  void field(const char* name) { field_ = name; }
  std::size_t offset() const { return pos_; }
  std::size_t size() const { return size_; }

  std::uint8_t u8() { return prim<std::uint8_t>(); }
  std::int8_t i8() { return prim<std::int8_t>(); }
  std::uint16_t u16() { return prim<std::uint16_t>(); }
  std::int32_t i32() { return prim<std::int32_t>(); }
  std::uint32_t u32() { return prim<std::uint32_t>(); }
  double f64() { return prim<double>(); }

  template <std::size_t N>
  void f64_array(std::array<double, N>& out) {
    align(8);
    need(8 * N);
    std::memcpy(out.data(), base_ + pos_, 8 * N);
    if (swap_) {
      for (double& v : out) v = byteswap(v);
    }
    pos_ += 8 * N;
  }

  std::string string() {
    const std::uint32_t length = u32();
    need(length);
    const char* begin = reinterpret_cast<const char*>(base_ + pos_);
    pos_ += length;
    // The length counts the terminating NUL; tolerate writers that leave it out.
    std::size_t n = length;
    if (n > 0 && begin[n - 1] == '\0') --n;
    return std::string(begin, n);
  }

  /// A sequence's element count, checked against the bytes left (each element needs at least
  /// min_element_bytes), so that a corrupt count cannot ask for a huge allocation.
  std::uint32_t sequence_length(std::size_t min_element_bytes) {
    const std::uint32_t n = u32();
    if (min_element_bytes > 0 && n > (size_ - pos_) / min_element_bytes) {
      throw DecodeFailure("CDR sequence '" + std::string(field_) + "' at offset " + std::to_string(pos_ - 4) +
                          " claims " + std::to_string(n) + " elements of at least " +
                          std::to_string(min_element_bytes) + " bytes, but only " + std::to_string(size_ - pos_) +
                          " bytes are left");
    }
    return n;
  }

 private:
  template <typename T>
  T prim() {
    align(sizeof(T));
    need(sizeof(T));
    T v;
    std::memcpy(&v, base_ + pos_, sizeof(T));
    pos_ += sizeof(T);
    return swap_ ? byteswap(v) : v;
  }

  void align(std::size_t n) {
    const std::size_t padded = (pos_ + n - 1) / n * n;
    if (padded > size_) fail(padded - pos_);
    pos_ = padded;
  }

  void need(std::size_t n) {
    if (n > size_ - pos_) fail(n);
  }

  [[noreturn]] void fail(std::size_t n) const {
    throw DecodeFailure("CDR payload of " + std::to_string(size_) + " bytes (after its header) ends inside field '" +
                        field_ + "': expected " + std::to_string(n) + " more bytes at offset " + std::to_string(pos_));
  }

  template <typename T>
  static T byteswap(T v) {
    std::array<unsigned char, sizeof(T)> b;
    std::memcpy(b.data(), &v, sizeof(T));
    for (std::size_t i = 0; i < sizeof(T) / 2; ++i) std::swap(b[i], b[sizeof(T) - 1 - i]);
    std::memcpy(&v, b.data(), sizeof(T));
    return v;
  }

  static std::string hex(std::uint8_t b) {
    const char* digits = "0123456789abcdef";
    return {digits[b >> 4], digits[b & 15]};
  }

  const std::uint8_t* base_ = nullptr;
  std::size_t size_ = 0;
  std::size_t pos_ = 0;
  bool swap_ = false;
  const char* field_ = "";
};

}  // namespace navtune::recording
