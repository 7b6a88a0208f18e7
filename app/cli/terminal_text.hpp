// SPDX-License-Identifier: GPL-3.0-or-later
// Text the command line prints: control characters in names, ids, paths and values from a file
// must not reach a terminal raw, where an ESC or OSC sequence could rewrite the screen, the
// window title or the clipboard.
#pragma once

#include <nlohmann/json.hpp>

#include <array>
#include <ostream>
#include <streambuf>
#include <string>
#include <string_view>

namespace cablecell::cli {

// Forwards to another stream buffer, writing each C0 control character other than newline and
// tab, DEL, and each C1 control character (U+0080 to U+009F, which a UTF-8 terminal may read as
// CSI) as the six characters \u00XX. That is a valid JSON escape of the same character, so JSON
// text passes through unchanged in meaning. A byte that is not part of valid UTF-8 (a stray
// continuation byte, a truncated, overlong or surrogate sequence; a terminal in an 8-bit mode
// reads 0x9B alone as CSI) is written as the four characters \xNN.
class ControlEscapingBuffer final : public std::streambuf {
 public:
  // `copy`, when given, receives the same text as written (for a JSON error object).
  explicit ControlEscapingBuffer(std::streambuf* target, std::string* copy = nullptr)
      : target_(target), copy_(copy) {}
  ~ControlEscapingBuffer() override;
  ControlEscapingBuffer(const ControlEscapingBuffer&) = delete;
  ControlEscapingBuffer& operator=(const ControlEscapingBuffer&) = delete;
  // Bytes passed on so far.
  [[nodiscard]] std::size_t written() const { return written_; }

 protected:
  int_type overflow(int_type c) override;
  std::streamsize xsputn(const char* s, std::streamsize n) override;
  int sync() override;

 private:
  bool put(unsigned char c);
  bool start(unsigned char c);
  bool finish_sequence();
  bool escape(unsigned code);
  bool escape_pending();
  bool forward(const char* s, std::streamsize n);
  std::streambuf* target_;
  std::string* copy_;
  std::size_t written_ = 0;
  // The bytes of a UTF-8 sequence not yet complete, and how many it needs in all.
  std::array<unsigned char, 4> pending_{};
  int pending_count_ = 0;
  int sequence_length_ = 0;
};

// The columns UTF-8 text takes on a terminal: one per character (θ, Δ, ², — and the like),
// none for combining marks and zero-width characters, two for wide East Asian characters and
// emoji. Bytes that are not valid UTF-8 count one each (they are printed as one mark).
std::size_t display_width(std::string_view text);

// `text` followed by spaces up to `width` columns (nothing added when it is wider already).
std::string pad_to_width(std::string_view text, std::size_t width);

// `text` broken at spaces into lines of at most `width` columns (a single word that is wider
// stays whole), the first line starting after `first_indent` columns already used, the others
// indented by `indent` spaces. Each line ends in a newline.
std::string wrap_text(std::string_view text, std::size_t width, std::size_t indent, std::size_t first_indent);

// What `--json` prints when a command fails before it could print its own JSON: the format and
// version every JSON output carries, the command, the exit code and what it wrote to stderr.
nlohmann::json error_json(const std::string& command, int exit_code, const std::string& errors);

// The head of every JSON document a command prints: {"format": "cablecell-<kind>", "version":
// N}; json_text() writes those two keys first (docs/cli.md, "JSON output").
nlohmann::json json_document(std::string_view kind, int version);

// JSON as the commands print it: two-space indent, "format" and "version" first; invalid UTF-8 in
// a string becomes U+FFFD instead of an exception.
std::string json_text(const nlohmann::json& j);

}  // namespace cablecell::cli
