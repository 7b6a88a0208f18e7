#include "cli/terminal_text.hpp"

#include <array>
#include <cstdio>

namespace cablecell::cli {

ControlEscapingBuffer::~ControlEscapingBuffer() {
  const char lead = static_cast<char>(0xc2);
  if (lead_c2_) forward(&lead, 1);
}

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

bool ControlEscapingBuffer::put(unsigned char c) {
  if (lead_c2_) {
    lead_c2_ = false;
    if (c >= 0x80 && c <= 0x9f) return escape(c);
    const char lead = static_cast<char>(0xc2);
    if (!forward(&lead, 1)) return false;
  }
  if (c == 0xc2) {
    lead_c2_ = true;
    return true;
  }
  if ((c < 0x20 && c != '\n' && c != '\t') || c == 0x7f) return escape(c);
  const char byte = static_cast<char>(c);
  return forward(&byte, 1);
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
  // A lone 0xC2 at a flush is held back: its second byte decides what it is.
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
