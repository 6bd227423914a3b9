// graspscope: io/formats/json_text.h — the one way graspscope reads a JSON document: every
// failure of nlohmann's (syntax, a number that overflows, a value of the wrong type deep inside)
// becomes a graspscope::Error naming the file, never an internal error (tests/fuzz found each).
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <string_view>

#include "engine/core/error.h"

namespace graspscope::io {

/// Parses `text`; throws Error(source, "is not valid JSON: ...").
nlohmann::json parseJson(std::string_view text, const std::string& source);

/// The same, with nlohmann's parser callback (which may drop values as they are parsed, so a
/// large document never exists whole as a DOM).
nlohmann::json parseJson(std::string_view text, const std::string& source,
                         const nlohmann::json::parser_callback_t& callback);

/// Reads and parses the file at `path` (errors name it).
nlohmann::json readJsonFile(const std::string& path);

/// read(document) for a document of `source`, with nlohmann's type and range errors from inside
/// it reported as Error(source, "is not a valid <what>: ..."); graspscope::Errors pass through.
template <class Read>
auto readJsonDocument(const std::string& source, const char* what, Read&& read) {
  try {
    return read();
  } catch (const nlohmann::json::exception& e) {
    throw Error(source, std::string("is not a valid ") + what + ": " + e.what());
  }
}

}  // namespace graspscope::io
