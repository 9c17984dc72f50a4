// Small helpers for the subcommands' --json output.
#pragma once

#include <iostream>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

namespace ism::cli {

// The value, or JSON null when there is none.
template <class T>
nlohmann::ordered_json value_or_null(const std::optional<T>& value) {
  return value ? nlohmann::ordered_json(*value) : nlohmann::ordered_json(nullptr);
}

// The end of a command that wrote one file: with --json the object `j`, the file added
// as "output"; otherwise one line naming the file.
inline void report_written(bool json, nlohmann::ordered_json j, const std::string& out) {
  if (json) {
    j["output"] = out;
    std::cout << j.dump(2) << "\n";
  } else {
    std::cout << "wrote " << out << "\n";
  }
}

}  // namespace ism::cli
