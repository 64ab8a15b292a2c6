#include "seakeep/core/error.hpp"

namespace seakeep::core {

namespace {
std::string compose(const std::string& where, const std::string& field, const std::string& message) {
  std::string text = where;
  if (!field.empty()) text += (text.empty() ? "" : ": ") + std::string("field '") + field + "'";
  if (!text.empty()) text += ": ";
  return text + message;
}
}  // namespace

InputError::InputError(std::string where, std::string field, const std::string& message)
    : std::runtime_error(compose(where, field, message)), where_(std::move(where)), field_(std::move(field)) {}

std::string file_line(const std::string& file, long line) {
  return line > 0 ? file + ":" + std::to_string(line) : file;
}

}  // namespace seakeep::core
