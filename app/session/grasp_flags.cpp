// graspscope: app/session/grasp_flags.cpp
#include "app/session/grasp_flags.h"

#include <memory>

#include "app/session/request_parsing.h"
#include "engine/core/log.h"
#include "io/formats/grasp_files.h"

namespace graspscope::app {

GripperSpec GraspFlags::gripper() const {
  return gripperPath.empty() ? io::defaultGripperSpec() : io::readGripperSpec(gripperPath);
}

GraspStyle GraspFlags::style() const {
  GraspStyle s;
  s.colormap = parseColormap(colormap);
  if (range.empty() || range == "auto") {
    s.autoRange = true;  // the scores present, stated in the legend's title
  } else {
    s.range = parseRange(range, "--grasp-range");
  }
  return s;
}

}  // namespace graspscope::app
