// The results table of an experiments run, written as CSV (RFC 4180 quoting) and as a
// Markdown table. Cells are text already formatted (doubles via exact_decimal), so
// both files carry the same values, byte for byte the same across runs.
#pragma once

#include <string>
#include <vector>

namespace ism::experiments {

struct Table {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;  // each as long as the header
};

std::string to_csv(const Table& table);
std::string to_markdown(const Table& table);

// Writes `text` to `path`. \throw InputError when it cannot.
void write_text(const std::string& path, const std::string& text);

}  // namespace ism::experiments
