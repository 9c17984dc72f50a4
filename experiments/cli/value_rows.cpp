#include "experiments/cli/value_rows.h"

#include "kernel/error.h"
#include "kernel/io/read_file.h"
#include "kernel/io/text_scanner.h"

namespace ism::cli {

std::vector<double> read_value_rows(const std::string& path, std::size_t rows, std::size_t& stride,
                                    const std::string& what) {
  const std::string content = io::read_file(path, "values file");
  io::reject_binary_bytes(content, path);
  io::LineScanner lines(content, '#');
  std::vector<double> values;
  std::string_view line;
  std::size_t count = 0;
  while (lines.next_nonblank(line)) {
    std::size_t here = 0;
    for (std::string_view token = io::next_token(line); !token.empty(); token = io::next_token(line), ++here)
      values.push_back(io::parse_finite_double(token, path, lines.where()));
    if (stride == 0) stride = here;
    if (here != stride)
      throw InputError(path, "row has " + std::to_string(here) + " numbers, expected " + std::to_string(stride),
                       lines.where());
    ++count;
  }
  if (count != rows)
    throw InputError(path, "has " + std::to_string(count) + " rows, " + what + " has " + std::to_string(rows) +
                               " vertices");
  return values;
}

}  // namespace ism::cli
