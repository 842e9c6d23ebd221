#include "core/base/error.h"

namespace mm {

std::string Error::what() const {
  std::string out;
  if (!file.empty()) {
    out += file;
    if (line > 0) {
      out += ':' + std::to_string(line);
      if (column > 0) out += ':' + std::to_string(column);
    }
    out += ": ";
  }
  out += message;
  return out;
}

Error makeError(std::string file, int line, int column, std::string message) {
  Error e;
  e.file = std::move(file);
  e.line = line;
  e.column = column;
  e.message = std::move(message);
  return e;
}

}  // namespace mm
