#include "experiments/runner/results.h"

#include <fstream>

#include "kernel/error.h"

namespace ism::experiments {
namespace {

std::string csv_cell(const std::string& cell) {
  if (cell.find_first_of(",\"\n\r") == std::string::npos) return cell;
  std::string quoted = "\"";
  for (const char c : cell) {
    if (c == '"') quoted += '"';
    quoted += c;
  }
  return quoted + "\"";
}

std::string markdown_cell(const std::string& cell) {
  std::string escaped;
  for (const char c : cell) {
    if (c == '|') escaped += '\\';
    escaped += c == '\n' || c == '\r' ? ' ' : c;
  }
  return escaped;
}

template <typename Cell>
std::string join(const std::vector<std::string>& cells, const std::string& first, const std::string& separator,
                 const std::string& last, Cell cell) {
  std::string line = first;
  for (std::size_t i = 0; i < cells.size(); ++i) line += (i ? separator : "") + cell(cells[i]);
  return line + last + "\n";
}

}  // namespace

std::string to_csv(const Table& table) {
  std::string text = join(table.header, "", ",", "", csv_cell);
  for (const auto& row : table.rows) text += join(row, "", ",", "", csv_cell);
  return text;
}

std::string to_markdown(const Table& table) {
  std::string text = join(table.header, "| ", " | ", " |", markdown_cell);
  text += join(std::vector<std::string>(table.header.size(), "---"), "| ", " | ", " |", markdown_cell);
  for (const auto& row : table.rows) text += join(row, "| ", " | ", " |", markdown_cell);
  return text;
}

void write_text(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
  out.close();
  if (!out) throw InputError(path, "cannot be written");
}

}  // namespace ism::experiments
