#pragma once
/// The one trimming of what users type and files hold (menu answers, prompts, CSV fields).
#include <string_view>

namespace hexaglide::io {

/// True for the blanks around a value: space, tab, and the carriage return of a CRLF line.
constexpr bool is_blank(char c) { return c == ' ' || c == '\t' || c == '\r'; }

/// `s` without the blanks at its ends ("  q \r" -> "q"; only blanks -> "").
constexpr std::string_view trim_blanks(std::string_view s) {
  while (!s.empty() && is_blank(s.front())) s.remove_prefix(1);
  while (!s.empty() && is_blank(s.back())) s.remove_suffix(1);
  return s;
}

}  // namespace hexaglide::io
