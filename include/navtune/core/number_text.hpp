#pragma once
// The shortest decimal text that reads back as the identical double (std::to_chars), used
// wherever navtune writes numbers so that files round-trip bit-exactly and are locale-free.
#include <charconv>
#include <string>

namespace navtune {

inline void append_shortest(std::string& out, double value) {
  char buffer[32];  // the longest shortest-form double is 24 characters
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  out.append(buffer, result.ptr);
}

inline std::string shortest(double value) {
  std::string text;
  append_shortest(text, value);
  return text;
}

/// A double-quoted string with '"' and '\\' escaped, valid in both JSON and YAML.
inline std::string double_quoted(const std::string& text) {
  std::string q = "\"";
  for (char c : text) {
    if (c == '"' || c == '\\') q += '\\';
    q += c;
  }
  return q + "\"";
}

}  // namespace navtune
