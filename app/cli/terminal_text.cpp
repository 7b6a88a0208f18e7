// SPDX-License-Identifier: GPL-3.0-or-later
#include "cli/terminal_text.hpp"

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

nlohmann::json error_json(const std::string& command, int exit_code, const std::string& errors) {
  nlohmann::json j;
  j["format"] = "cablecell-error";
  j["version"] = 1;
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

std::string json_text(const nlohmann::json& j) {
  return j.dump(2, ' ', false, nlohmann::json::error_handler_t::replace);
}

}  // namespace cablecell::cli
