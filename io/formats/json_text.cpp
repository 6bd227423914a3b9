// graspscope: io/formats/json_text.cpp
#include "io/formats/json_text.h"

#include "io/formats/atomic_file.h"

namespace graspscope::io {

nlohmann::json parseJson(std::string_view text, const std::string& source) {
  try {
    return nlohmann::json::parse(text.begin(), text.end());
  } catch (const nlohmann::json::exception& e) {  // parse errors and number overflows
    throw Error(source, std::string("is not valid JSON: ") + e.what());
  }
}

nlohmann::json parseJson(std::string_view text, const std::string& source,
                         const nlohmann::json::parser_callback_t& callback) {
  try {
    return nlohmann::json::parse(text.begin(), text.end(), callback);
  } catch (const nlohmann::json::exception& e) {
    throw Error(source, std::string("is not valid JSON: ") + e.what());
  }
}

nlohmann::json readJsonFile(const std::string& path) {
  const auto bytes = readFileBytes(path);
  return parseJson(std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()),
                   path);
}

}  // namespace graspscope::io
