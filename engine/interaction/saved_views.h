// graspscope: engine/interaction/saved_views.h — the window's named camera bookmarks.
#pragma once

#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "engine/camera/view_spec.h"

namespace graspscope {

/// Named views in the order the user saved them. Plain data: io/formats/view_spec_json writes each
/// ViewSpec, so a saved view renders the same headless.
struct SavedViews {
  std::vector<std::pair<std::string, ViewSpec>> views;

  /// Saves `view` as `name`. An existing view of that name is replaced in place (the list
  /// keeps its order); otherwise the view is appended. Returns true when the name was new.
  bool add(std::string name, const ViewSpec& view);
  /// Removes the view called `name`; returns whether there was one.
  bool remove(std::string_view name);
  /// The view called `name`, or nullptr. The pointer is valid until the list changes.
  const ViewSpec* find(std::string_view name) const;
  /// A name not in the list yet: "view 1", "view 2", … (for a quick "save view" button).
  std::string unusedName() const;

  std::size_t size() const { return views.size(); }
  bool empty() const { return views.empty(); }
};

}  // namespace graspscope
