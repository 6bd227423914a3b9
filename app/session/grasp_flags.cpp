// graspscope: app/session/grasp_flags.cpp
#include "app/session/grasp_flags.h"

#include <memory>

#include "io/formats/grasp_files.h"

namespace graspscope::app {

GripperSpec GraspFlags::gripper() const {
  return gripperPath.empty() ? io::defaultGripperSpec() : io::readGripperSpec(gripperPath);
}

}  // namespace graspscope::app
