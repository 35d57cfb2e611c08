#include "core/json.h"

namespace tierlint {

JsonSyntaxError SyntaxErrorAt(const std::string& text, size_t byte, const std::string& what) {
  JsonSyntaxError error;
  for (size_t i = 0; i < byte && i < text.size(); ++i) {
    if (text[i] == '\n') {
      ++error.line;
      error.column = 1;
    } else {
      ++error.column;
    }
  }
  const size_t message = what.find("parse error");
  error.message = message == std::string::npos ? what : what.substr(message);
  const size_t description = what.find("syntax error");
  if (description != std::string::npos) error.description = what.substr(description);
  return error;
}

JsonSyntaxError NumberOverflowError(const std::string& what) {
  JsonSyntaxError error;
  error.located = false;
  const size_t message = what.find("number overflow");
  error.message = message == std::string::npos ? what : what.substr(message);
  error.description = error.message;
  return error;
}

}  // namespace tierlint
