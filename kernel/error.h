// The project's small exception hierarchy.
//
// Tiers (see STYLE.md): a user-triggerable problem with an input file is an
// InputError (the CLI prints it as one line `error: FILE: what (where)` and exits
// with status 2); a violated documented precondition of a library function is a
// PreconditionError. Internal invariants use assertions and never guard user input.
#pragma once

#include <cstddef>
#include <stdexcept>
#include <string>

namespace ism {

// Base of every error the library throws on purpose.
class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A file that cannot be used: missing, unreadable, malformed. `file` names it,
// `problem` says what is wrong and `where` (may be empty) locates it, e.g. "line 12".
class InputError : public Error {
 public:
  InputError(std::string file, std::string problem, std::string where = {})
      : Error(format(file, problem, where)),
        file_(std::move(file)),
        problem_(std::move(problem)),
        where_(std::move(where)) {}

  const std::string& file() const { return file_; }
  const std::string& problem() const { return problem_; }
  const std::string& where() const { return where_; }

 private:
  static std::string format(const std::string& file, const std::string& problem,
                            const std::string& where) {
    std::string text = file + ": " + problem;
    if (!where.empty()) text += " (" + where + ")";
    return text;
  }

  std::string file_;
  std::string problem_;
  std::string where_;
};

// The `where` of an InputError for line n of a text file (1-based): "line n".
inline std::string at_line(std::size_t n) { return "line " + std::to_string(n); }

// A documented precondition of a library function does not hold for its arguments.
class PreconditionError : public Error {
 public:
  using Error::Error;
};

}  // namespace ism
