#pragma once
// Packing plain values into a byte string and back, for messages between the processes of an MPI
// job. Doubles travel as their bytes, so a value arrives bit for bit as it was computed.
#include "navtune/core/error.hpp"

#include <cstdint>
#include <cstring>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

namespace navtune::parallel {

class ByteWriter {
 public:
  template <class T>
  requires std::is_arithmetic_v<T> ByteWriter& put(T value) {
    bytes_.append(reinterpret_cast<const char*>(&value), sizeof value);
    return *this;
  }
  ByteWriter& put(std::string_view text) {
    put(static_cast<std::uint64_t>(text.size()));
    bytes_.append(text);
    return *this;
  }
  ByteWriter& put(const std::vector<double>& values) {
    put(static_cast<std::uint64_t>(values.size()));
    for (double v : values) put(v);
    return *this;
  }
  const std::string& bytes() const { return bytes_; }
  std::string take() { return std::move(bytes_); }

 private:
  std::string bytes_;
};

/// Reads what a ByteWriter wrote, in the same order; reading past the end is an error. It views
/// the bytes: they must outlive the reader.
class ByteReader {
 public:
  explicit ByteReader(std::string_view bytes) : bytes_(bytes) {}
  template <class T>
  requires std::is_arithmetic_v<T> T get() {
    T value{};
    std::memcpy(&value, take(sizeof value).data(), sizeof value);
    return value;
  }
  std::string text() {
    const auto n = get<std::uint64_t>();
    return std::string(take(n));
  }
  std::vector<double> doubles() {
    const auto n = get<std::uint64_t>();
    if (n > bytes_.size() / sizeof(double)) throw InvalidArgument("message: a vector longer than the message");
    std::vector<double> v(n);
    for (double& x : v) x = get<double>();
    return v;
  }
  bool done() const { return bytes_.empty(); }

 private:
  std::string_view take(std::uint64_t n) {
    if (n > bytes_.size()) throw InvalidArgument("message: shorter than its contents say (a protocol mismatch)");
    const std::string_view out = bytes_.substr(0, n);
    bytes_.remove_prefix(n);
    return out;
  }
  std::string_view bytes_;
};

}  // namespace navtune::parallel
