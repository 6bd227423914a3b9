// graspscope: engine/scene/picture_settings.cpp
#include "engine/scene/picture_settings.h"

#include <stdexcept>

namespace graspscope {

bool isSignedDifference(const std::string& color) {
  return color == "error";
}

std::string defaultColormapFor(const std::string& color) {
  return isSignedDifference(color) ? "coolwarm" : "viridis";
}

const DisplaySetting* displaySetting(const std::string& key) {
  for (const DisplaySetting& row : displaySettings())
    if (key == row.key) return &row;
  return nullptr;
}

const DisplaySetting* displaySettingOf(const DisplayField& field) {
  for (const DisplaySetting& row : displaySettings())
    if (row.field == field) return &row;
  return nullptr;
}

std::string DisplayState::keyOf(const DisplayField& field) {
  const DisplaySetting* row = displaySettingOf(field);
  // A programming error (a field without a row), never an input's: fail loudly in tests.
  if (!row) throw std::logic_error("DisplayState: a PictureSettings field without a table row");
  return row->key;
}

void DisplayState::setFrom(const DisplaySetting& row, const PictureSettings& from) {
  std::visit([&](auto member) { values_.*member = from.*member; }, row.field);
  keys_.insert(row.key);
}

DisplayState DisplayState::savedFrom(const PictureSettings& s) {
  DisplayState d;
  for (const DisplaySetting& row : displaySettings()) {
    const bool kept = row.kept ? row.kept(s)
                               : std::visit(
                                     [&](auto member) {
                                       using T = std::decay_t<decltype(s.*member)>;
                                       if constexpr (detail::isOptional<T>)
                                         return (s.*member).has_value();
                                       else
                                         return true;
                                     },
                                     row.field);
    if (kept) d.setFrom(row, s);
  }
  return d;
}

void DisplayState::applyTo(PictureSettings& s) const {
  for (const DisplaySetting& row : displaySettings())
    if (has(row.key)) std::visit([&](auto member) { s.*member = values_.*member; }, row.field);
}

bool operator==(const DisplayState& a, const DisplayState& b) {
  if (a.keys_ != b.keys_) return false;
  for (const DisplaySetting& row : displaySettings())
    if (a.has(row.key) &&
        !std::visit([&](auto member) { return a.values_.*member == b.values_.*member; }, row.field))
      return false;
  return true;
}

}  // namespace graspscope
