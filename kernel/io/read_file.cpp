#include "kernel/io/read_file.h"

#include <filesystem>
#include <fstream>
#include <sstream>

#include "kernel/error.h"

namespace ism::io {

std::string read_file(const std::string& path, const std::string& what) {
  std::error_code error;
  const auto status = std::filesystem::status(path, error);
  if (error || !std::filesystem::exists(status)) throw InputError(path, "no such file");
  if (std::filesystem::is_directory(status)) throw InputError(path, "is a directory, not a " + what);
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "cannot be opened for reading");
  if (std::filesystem::is_regular_file(status)) {
    // One read into a buffer of the file's size: a stream copy grows and copies it
    // several times, which dominated reading large map files.
    const std::uintmax_t size = std::filesystem::file_size(path, error);
    if (!error) {
      std::string content(size, '\0');
      in.read(content.data(), static_cast<std::streamsize>(size));
      if (in.bad() || in.gcount() != static_cast<std::streamsize>(size)) throw InputError(path, "read error");
      if (in.peek() == std::char_traits<char>::eof()) return content;
      // The file grew while being read: fall through and read it as a stream.
      in.clear();
      in.seekg(0);
    }
  }
  std::ostringstream content;
  content << in.rdbuf();
  if (in.bad()) throw InputError(path, "read error");
  return content.str();
}

}  // namespace ism::io
