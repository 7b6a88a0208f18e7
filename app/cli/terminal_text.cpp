// SPDX-License-Identifier: GPL-3.0-or-later
#include "cli/terminal_text.hpp"

#include "cablecell/model/json_document.hpp"

#include <array>
#include <cstdio>

namespace cablecell::cli {

ControlEscapingBuffer::~ControlEscapingBuffer() { escape_pending(); }

bool ControlEscapingBuffer::forward(const char* s, std::streamsize n) {
  if (copy_ != nullptr) copy_->append(s, static_cast<std::size_t>(n));
  written_ += static_cast<std::size_t>(n);
  return target_->sputn(s, n) == n;
}

bool ControlEscapingBuffer::escape(unsigned code) {
  std::array<char, 8> text{};
  std::snprintf(text.data(), text.size(), "\\u%04x", code);
  return forward(text.data(), 6);
}

// The bytes of an invalid or unfinished sequence, each as \xNN.
bool ControlEscapingBuffer::escape_pending() {
  bool ok = true;
  for (int i = 0; i < pending_count_; ++i) {
    std::array<char, 8> text{};
    std::snprintf(text.data(), text.size(), "\\x%02x",
                  static_cast<unsigned>(pending_[static_cast<std::size_t>(i)]));
    ok = forward(text.data(), 4) && ok;
  }
  pending_count_ = sequence_length_ = 0;
  return ok;
}

bool ControlEscapingBuffer::finish_sequence() {
  unsigned code = pending_[0] & (0x7fU >> sequence_length_);
  for (int i = 1; i < sequence_length_; ++i)
    code = (code << 6) | (pending_[static_cast<std::size_t>(i)] & 0x3fU);
  static constexpr std::array<unsigned, 5> least{0, 0, 0x80, 0x800, 0x10000};
  const bool valid = code >= least[static_cast<std::size_t>(sequence_length_)] && code <= 0x10ffff &&
                     !(code >= 0xd800 && code <= 0xdfff);
  if (!valid) return escape_pending();
  pending_count_ = sequence_length_ = 0;
  if (code <= 0x9f) return escape(code);  // C1 control
  const auto* bytes = reinterpret_cast<const char*>(pending_.data());
  return forward(bytes, static_cast<std::streamsize>(code < 0x800 ? 2 : code < 0x10000 ? 3 : 4));
}

bool ControlEscapingBuffer::start(unsigned char c) {
  if (c < 0x80) {
    if ((c < 0x20 && c != '\n' && c != '\t') || c == 0x7f) return escape(c);
    const char byte = static_cast<char>(c);
    return forward(&byte, 1);
  }
  pending_[0] = c;
  pending_count_ = 1;
  sequence_length_ = c >= 0xc2 && c <= 0xdf ? 2 : c >= 0xe0 && c <= 0xef ? 3 : c >= 0xf0 && c <= 0xf4 ? 4 : 0;
  if (sequence_length_ == 0) return escape_pending();  // a continuation byte or 0xC0, 0xC1, 0xF5..0xFF
  return true;
}

bool ControlEscapingBuffer::put(unsigned char c) {
  if (pending_count_ == 0) return start(c);
  if ((c & 0xc0) != 0x80) {
    // The sequence ended early: its bytes are invalid, this one starts afresh.
    const bool ok = escape_pending();
    return start(c) && ok;
  }
  pending_[static_cast<std::size_t>(pending_count_++)] = c;
  return pending_count_ == sequence_length_ ? finish_sequence() : true;
}

ControlEscapingBuffer::int_type ControlEscapingBuffer::overflow(int_type c) {
  if (traits_type::eq_int_type(c, traits_type::eof())) return traits_type::not_eof(c);
  return put(static_cast<unsigned char>(traits_type::to_char_type(c))) ? c : traits_type::eof();
}

std::streamsize ControlEscapingBuffer::xsputn(const char* s, std::streamsize n) {
  for (std::streamsize i = 0; i < n; ++i) {
    if (!put(static_cast<unsigned char>(s[i]))) return i;
  }
  return n;
}

int ControlEscapingBuffer::sync() {
  // An unfinished sequence at a flush is held back: its next bytes decide what it is.
  return target_->pubsync();
}

namespace {

// Zero-width: combining marks (the ranges of general category Mn that text here may hold) and
// format characters.
bool zero_width(unsigned c) {
  return (c >= 0x0300 && c <= 0x036f) || (c >= 0x1ab0 && c <= 0x1aff) || (c >= 0x1dc0 && c <= 0x1dff) ||
         (c >= 0x20d0 && c <= 0x20ff) || (c >= 0xfe20 && c <= 0xfe2f) || c == 0x200b || c == 0x200c ||
         c == 0x200d || c == 0x2060 || c == 0xfeff || (c >= 0xfe00 && c <= 0xfe0f);
}

// Wide (East Asian Wide and Fullwidth, and emoji), as terminals draw them.
bool wide(unsigned c) {
  return (c >= 0x1100 && c <= 0x115f) || (c >= 0x2e80 && c <= 0x303e) || (c >= 0x3041 && c <= 0x33ff) ||
         (c >= 0x3400 && c <= 0x4dbf) || (c >= 0x4e00 && c <= 0x9fff) || (c >= 0xa000 && c <= 0xa4cf) ||
         (c >= 0xac00 && c <= 0xd7a3) || (c >= 0xf900 && c <= 0xfaff) || (c >= 0xfe30 && c <= 0xfe4f) ||
         (c >= 0xff00 && c <= 0xff60) || (c >= 0xffe0 && c <= 0xffe6) || (c >= 0x1f300 && c <= 0x1f64f) ||
         (c >= 0x1f900 && c <= 0x1f9ff) || (c >= 0x20000 && c <= 0x3fffd);
}

}  // namespace

std::size_t display_width(std::string_view text) {
  std::size_t columns = 0;
  for (std::size_t i = 0; i < text.size();) {
    const auto b = static_cast<unsigned char>(text[i]);
    const int length = b < 0x80                 ? 1
                       : b >= 0xc2 && b <= 0xdf ? 2
                       : b >= 0xe0 && b <= 0xef ? 3
                       : b >= 0xf0 && b <= 0xf4 ? 4
                                                : 0;
    bool valid = length > 0 && i + static_cast<std::size_t>(length) <= text.size();
    unsigned code = length == 1 ? b : b & (0x7fU >> length);
    for (int k = 1; valid && k < length; ++k) {
      const auto c = static_cast<unsigned char>(text[i + static_cast<std::size_t>(k)]);
      valid = (c & 0xc0) == 0x80;
      code = (code << 6) | (c & 0x3fU);
    }
    if (!valid) {
      ++columns;
      ++i;
      continue;
    }
    i += static_cast<std::size_t>(length);
    if (zero_width(code)) continue;
    columns += wide(code) ? 2U : 1U;
  }
  return columns;
}

std::string pad_to_width(std::string_view text, std::size_t width) {
  std::string s(text);
  const std::size_t w = display_width(text);
  if (w < width) s.append(width - w, ' ');
  return s;
}

std::string wrap_text(std::string_view text, std::size_t width, std::size_t indent,
                      std::size_t first_indent) {
  std::string out;
  std::size_t column = first_indent;
  bool line_has_word = false;
  std::size_t start = 0;
  while (start < text.size()) {
    while (start < text.size() && text[start] == ' ') ++start;
    if (start >= text.size()) break;
    std::size_t end = text.find(' ', start);
    if (end == std::string_view::npos) end = text.size();
    const std::string_view word = text.substr(start, end - start);
    const std::size_t w = display_width(word);
    if (line_has_word && column + 1 + w > width) {
      out += '\n';
      out.append(indent, ' ');
      column = indent;
      line_has_word = false;
    }
    if (line_has_word) {
      out += ' ';
      ++column;
    }
    out += word;
    column += w;
    line_has_word = true;
    start = end;
  }
  out += '\n';
  return out;
}

nlohmann::json json_document(std::string_view kind, int version) {
  return {{"format", "cablecell-" + std::string(kind)}, {"version", version}};
}

nlohmann::json error_json(const std::string& command, int exit_code, const std::string& errors) {
  nlohmann::json j = json_document("error", 1);
  j["command"] = command;
  j["status"] = exit_code == 1 ? "infeasible" : "bad-input";
  j["exit_code"] = exit_code;
  auto lines = nlohmann::json::array();
  std::size_t start = 0;
  while (start < errors.size()) {
    std::size_t end = errors.find('\n', start);
    if (end == std::string::npos) end = errors.size();
    if (end > start) lines.push_back(errors.substr(start, end - start));
    start = end + 1;
  }
  j["errors"] = lines;
  return j;
}

std::string json_text(const nlohmann::json& j) { return model::json_document_text(j, 2); }

}  // namespace cablecell::cli
