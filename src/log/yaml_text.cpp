#include "navtune/log/yaml_text.hpp"

#include "navtune/core/number_text.hpp"

#include <algorithm>
#include <array>
#include <cctype>

namespace navtune::log {
namespace {

bool is_plain_safe_char(char c) {
  return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '.' || c == '-' || c == '/';
}

bool equals_ignoring_case(std::string_view a, std::string_view b) {
  return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin(), [](char x, char y) {
           return std::tolower(static_cast<unsigned char>(x)) == std::tolower(static_cast<unsigned char>(y));
         });
}

// Words some YAML readers (YAML 1.1: PyYAML, ROS tools) turn into bools or null.
bool is_yaml_keyword(std::string_view text) {
  static constexpr std::array<std::string_view, 11> keywords = {"true", "false", "yes", "no",  "on", "off",
                                                                "null", "y",     "n",   "nan", "inf"};
  return std::any_of(keywords.begin(), keywords.end(),
                     [&](std::string_view word) { return equals_ignoring_case(text, word); });
}

// "0.1.0", "1.2.3.4": digits and at least two dots read as a string in every YAML dialect.
bool is_dotted_version(std::string_view text) {
  int dots = 0;
  bool digit_before = false;
  for (char c : text) {
    if (c == '.') {
      if (!digit_before) return false;
      ++dots;
      digit_before = false;
    } else if (std::isdigit(static_cast<unsigned char>(c))) {
      digit_before = true;
    } else {
      return false;
    }
  }
  return dots >= 2 && digit_before;
}

void append_double_quoted(std::string& out, std::string_view text) {
  static constexpr char hex[] = "0123456789ABCDEF";
  out += '"';
  for (char c : text) {
    const auto byte = static_cast<unsigned char>(c);
    switch (c) {
      case '"':
        out += "\\\"";
        break;
      case '\\':
        out += "\\\\";
        break;
      case '\n':
        out += "\\n";
        break;
      case '\t':
        out += "\\t";
        break;
      case '\r':
        out += "\\r";
        break;
      default:
        if (byte < 0x20 || byte == 0x7F) {
          out += "\\x";
          out += hex[byte >> 4];
          out += hex[byte & 0xF];
        } else {
          out += c;  // UTF-8 passes through unchanged
        }
    }
  }
  out += '"';
}

}  // namespace

std::string yaml_scalar(std::string_view text) {
  const bool starts_safely = !text.empty() && (std::isalpha(static_cast<unsigned char>(text.front())) ||
                                               text.front() == '_' || text.front() == '/');
  const bool plain_chars = std::all_of(text.begin(), text.end(), is_plain_safe_char);
  std::string out;
  if (plain_chars && ((starts_safely && !is_yaml_keyword(text)) || is_dotted_version(text))) {
    out = text;
  } else {
    append_double_quoted(out, text);
  }
  return out;
}

std::string yaml_quoted(std::string_view text) {
  std::string out;
  append_double_quoted(out, text);
  return out;
}

std::string yaml_number(double value) { return shortest(value); }

std::string yaml_number_list(const std::vector<double>& values) {
  std::string out = "[";
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (i > 0) out += ", ";
    append_shortest(out, values[i]);
  }
  return out + "]";
}

}  // namespace navtune::log
