#include "kernel/io/text_scanner.h"

#include <charconv>
#include <cmath>

#include "kernel/error.h"

namespace ism::io {
namespace {

bool is_space(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v'; }

}  // namespace

std::string quoted_token(std::string_view token) {
  constexpr std::size_t max_shown = 32;
  std::string shown(token.substr(0, max_shown));
  if (token.size() > max_shown) shown += "... (" + std::to_string(token.size()) + " characters)";
  return "'" + shown + "'";
}

bool LineScanner::next(std::string_view& line) {
  if (position_ >= text_.size()) return false;
  std::size_t end = text_.find('\n', position_);
  if (end == std::string_view::npos) end = text_.size();
  line = text_.substr(position_, end - position_);
  position_ = end + 1;
  ++line_number_;
  if (const std::size_t hash = line.find(comment_); hash != std::string_view::npos) {
    line = line.substr(0, hash);
  }
  while (!line.empty() && is_space(line.back())) line.remove_suffix(1);
  return true;
}

bool LineScanner::next_nonblank(std::string_view& line) {
  while (next(line)) {
    if (has_token(line)) return true;
  }
  return false;
}

std::string_view next_token(std::string_view& rest) {
  std::size_t begin = 0;
  while (begin < rest.size() && is_space(rest[begin])) ++begin;
  std::size_t end = begin;
  while (end < rest.size() && !is_space(rest[end])) ++end;
  const std::string_view token = rest.substr(begin, end - begin);
  rest.remove_prefix(end);
  return token;
}

bool has_token(std::string_view rest) {
  for (char c : rest) {
    if (!is_space(c)) return true;
  }
  return false;
}

std::vector<std::string> line_words(std::string_view line) {
  line = line.substr(0, line.find('#'));
  std::vector<std::string> words;
  for (std::string_view word = next_token(line); !word.empty(); word = next_token(line)) words.emplace_back(word);
  return words;
}

double parse_finite_double(std::string_view token, const std::string& file,
                           const std::string& where) {
  if (token.empty()) throw InputError(file, "expected a number, found the end of the line", where);
  std::string_view digits = token;
  if (digits.size() > 1 && digits.front() == '+') digits.remove_prefix(1);  // from_chars rejects '+'
  double value = 0.0;
  const auto [end, error] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
  if (error == std::errc::result_out_of_range) {
    throw InputError(file, "number " + quoted_token(token) + " is out of the range of a double", where);
  }
  if (error != std::errc() || end != digits.data() + digits.size()) {
    throw InputError(file, "expected a number, found " + quoted_token(token), where);
  }
  if (!std::isfinite(value)) {
    throw InputError(file, "coordinate " + quoted_token(token) + " is not finite", where);
  }
  return value;
}

long long parse_integer(std::string_view token, const std::string& file,
                        const std::string& where) {
  if (token.empty()) throw InputError(file, "expected an integer, found the end of the line", where);
  std::string_view digits = token;
  if (digits.size() > 1 && digits.front() == '+') digits.remove_prefix(1);
  long long value = 0;
  const auto [end, error] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
  if (error == std::errc::result_out_of_range) {
    throw InputError(file, "integer " + quoted_token(token) + " is out of range", where);
  }
  if (error != std::errc() || end != digits.data() + digits.size()) {
    throw InputError(file, "expected an integer, found " + quoted_token(token), where);
  }
  return value;
}

void reject_binary_bytes(std::string_view text, const std::string& file) {
  std::size_t line = 1;
  for (char c : text) {
    const auto byte = static_cast<unsigned char>(c);
    if (byte == '\n') {
      ++line;
    } else if (byte < 0x20 && byte != '\t' && byte != '\r' && byte != '\f' && byte != '\v') {
      throw InputError(file, "binary data in a text file", at_line(line));
    }
  }
}

}  // namespace ism::io
