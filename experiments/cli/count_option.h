// A validator for count options (--max-cells, --frames, --threads): a positive
// integer up to `most`, refused in one short line. CLI11's own range checks print the
// whole range of a double (a 309-digit number) for a value out of range.
#pragma once

#include <CLI/CLI.hpp>
#include <charconv>
#include <string>

#include "kernel/io/text_scanner.h"

namespace ism::cli {

inline CLI::Validator positive_count(unsigned long long most) {
  return CLI::Validator(
      [most](std::string& text) -> std::string {
        unsigned long long value = 0;
        const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
        if (error != std::errc() || end != text.data() + text.size() || value == 0 || value > most)
          return "expected an integer from 1 to " + std::to_string(most) + ", found " + io::quoted_token(text);
        return {};
      },
      "1.." + std::to_string(most));
}

}  // namespace ism::cli
