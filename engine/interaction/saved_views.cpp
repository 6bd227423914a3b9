// graspscope: engine/interaction/saved_views.cpp
#include "engine/interaction/saved_views.h"

#include <algorithm>

namespace graspscope {

bool SavedViews::add(std::string name, const ViewSpec& view) {
  const auto it = std::find_if(views.begin(), views.end(),
                               [&](const auto& entry) { return entry.first == name; });
  if (it != views.end()) {
    it->second = view;
    return false;
  }
  views.emplace_back(std::move(name), view);
  return true;
}

bool SavedViews::remove(std::string_view name) {
  const auto it = std::find_if(views.begin(), views.end(),
                               [&](const auto& entry) { return entry.first == name; });
  if (it == views.end()) return false;
  views.erase(it);
  return true;
}

const ViewSpec* SavedViews::find(std::string_view name) const {
  const auto it = std::find_if(views.begin(), views.end(),
                               [&](const auto& entry) { return entry.first == name; });
  return it == views.end() ? nullptr : &it->second;
}

std::string SavedViews::unusedName() const {
  for (std::size_t i = 1;; ++i) {
    std::string name = "view " + std::to_string(i);
    if (!find(name)) return name;
  }
}

}  // namespace graspscope
