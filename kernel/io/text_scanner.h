// Internal helpers shared by the text readers: line iteration with line numbers,
// whitespace tokens, and strict number parsing with located errors.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "kernel/error.h"

namespace ism::io {

// Iterates over the lines of a text, stripping '\r' and everything after `comment`.
class LineScanner {
 public:
  LineScanner(std::string_view text, char comment) : text_(text), comment_(comment) {}

  // Next line (possibly empty after stripping); false at the end of the text.
  bool next(std::string_view& line);
  // Next line that holds at least one token; false at the end of the text.
  bool next_nonblank(std::string_view& line);

  std::size_t line_number() const { return line_number_; }
  std::string where() const { return at_line(line_number_); }
  // Bytes not yet consumed: bounds what a header's element counts can claim.
  std::size_t bytes_left() const { return text_.size() - position_; }

 private:
  std::string_view text_;
  char comment_;
  std::size_t position_ = 0;
  std::size_t line_number_ = 0;
};

// Removes and returns the next whitespace-separated token of `rest` ("" when none).
std::string_view next_token(std::string_view& rest);

// A token as a message shows it: quoted, cut after 32 characters (with its length).
std::string quoted_token(std::string_view token);

// The whitespace-separated words of one line of a list file, up to a `#` comment.
std::vector<std::string> line_words(std::string_view line);

// Whether `rest` has another token.
bool has_token(std::string_view rest);

// Strict conversions: the whole token must be a number. Throws InputError(file, ..., where).
double parse_finite_double(std::string_view token, const std::string& file,
                           const std::string& where);
long long parse_integer(std::string_view token, const std::string& file,
                        const std::string& where);

// Throws when the text holds a NUL byte or another control character that no text
// mesh format contains (binary garbage, a truncated binary file under a text name).
void reject_binary_bytes(std::string_view text, const std::string& file);

}  // namespace ism::io
