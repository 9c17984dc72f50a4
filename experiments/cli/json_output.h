// Small helpers for the subcommands' --json output.
#pragma once

#include <nlohmann/json.hpp>
#include <optional>

namespace ism::cli {

// The value, or JSON null when there is none.
template <class T>
nlohmann::ordered_json value_or_null(const std::optional<T>& value) {
  return value ? nlohmann::ordered_json(*value) : nlohmann::ordered_json(nullptr);
}

}  // namespace ism::cli
