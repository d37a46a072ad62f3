#pragma once
// Line and token scanning shared by the text mesh formats (OBJ, MTL, ASCII PLY and STL).

#include <charconv>
#include <cmath>
#include <string>
#include <string_view>
#include <vector>

#include "vc/core/error.hpp"

namespace vc::io::detail {

// Splits text into logical lines: "\n" or "\r\n" ends a line, a final line needs no newline.
// With `continuations`, a line ending in '\' is joined with the next (OBJ). `number` is the
// 1-based physical line where the logical line starts.
class LineReader {
 public:
  LineReader(std::string_view text, bool continuations)
      : text_(text), continuations_(continuations) {}
  bool next(std::string_view& line) {
    if (pos_ >= text_.size()) return false;
    number_ = next_number_;
    joined_.clear();
    bool use_joined = false;
    for (;;) {
      std::size_t end = text_.find('\n', pos_);
      const bool last = end == std::string_view::npos;
      if (last) end = text_.size();
      std::string_view piece = text_.substr(pos_, end - pos_);
      pos_ = last ? text_.size() : end + 1;
      ++next_number_;
      if (!piece.empty() && piece.back() == '\r') piece.remove_suffix(1);
      if (continuations_ && !piece.empty() && piece.back() == '\\' && !last) {
        piece.remove_suffix(1);
        joined_.append(piece);
        joined_.push_back(' ');
        use_joined = true;
        continue;
      }
      if (use_joined) {
        joined_.append(piece);
        line = joined_;
      } else {
        line = piece;
      }
      return true;
    }
  }
  std::size_t number() const { return number_; }

 private:
  std::string_view text_;
  bool continuations_;
  std::size_t pos_ = 0, number_ = 0, next_number_ = 1;
  std::string joined_;
};

inline bool is_space(char c) {
  return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f';
}

inline std::string_view trim(std::string_view s) {
  while (!s.empty() && is_space(s.front())) s.remove_prefix(1);
  while (!s.empty() && is_space(s.back())) s.remove_suffix(1);
  return s;
}

// The next whitespace-separated token of s (removed from s), or "" at the end.
inline std::string_view next_token(std::string_view& s) {
  std::size_t i = 0;
  while (i < s.size() && is_space(s[i])) ++i;
  std::size_t j = i;
  while (j < s.size() && !is_space(s[j])) ++j;
  const std::string_view tok = s.substr(i, j - i);
  s.remove_prefix(j);
  return tok;
}

// A finite float ("+" allowed, as C's strtof); false for anything else, NaN and infinity included.
inline bool parse_float(std::string_view tok, float& out) {
  if (!tok.empty() && tok.front() == '+') tok.remove_prefix(1);
  if (tok.empty()) return false;
  const auto [p, ec] = std::from_chars(tok.data(), tok.data() + tok.size(), out);
  return ec == std::errc() && p == tok.data() + tok.size() && std::isfinite(out);
}

template <class I>
bool parse_int(std::string_view tok, I& out) {
  if (!tok.empty() && tok.front() == '+') tok.remove_prefix(1);
  if (tok.empty()) return false;
  const auto [p, ec] = std::from_chars(tok.data(), tok.data() + tok.size(), out);
  return ec == std::errc() && p == tok.data() + tok.size();
}

// "op: name:line: reason" as a BadFormat error.
[[noreturn]] inline void bad_line(std::string_view op, std::string_view name, std::size_t line,
                                  std::string_view reason) {
  throw Error(ErrorCode::BadFormat, op, std::string(name) + ":" + std::to_string(line), reason);
}

// Appends the shortest text that reads back as the same float (std::to_chars' guarantee).
inline void put_float(std::string& s, float f) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, f);
  s.append(buf, r.ptr);
}

// Appends "op: name:line: reason" to warnings (when not null): input accepted as the common
// readers accept it, but not as written.
inline void warn_line(std::vector<std::string>* warnings, std::string_view op,
                      std::string_view name, std::size_t line, std::string_view reason) {
  if (!warnings) return;
  warnings->push_back(std::string(op) + ": " + std::string(name) + ":" + std::to_string(line) +
                      ": " + std::string(reason));
}

}  // namespace vc::io::detail
