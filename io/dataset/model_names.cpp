// graspscope: io/dataset/model_names.cpp
#include "io/dataset/model_names.h"

#include <cstdio>
#include <fstream>

#include "io/dataset/graspnet_layout.h"

namespace graspscope::io {
namespace {

// io/dataset/synthetic_dataset writes "# written by graspscope" then "# NAME (graspscope synthetic
// model)"; only that marked line is trusted as a name, never a comment of someone's mesh.
std::string syntheticName(const std::string& objPath) {
  std::ifstream in(objPath);
  const std::string marker = " (graspscope synthetic model)";
  std::string line;
  for (int i = 0; i < 4 && std::getline(in, line); ++i) {
    if (line.size() > marker.size() + 2 && line.rfind("# ", 0) == 0 &&
        line.compare(line.size() - marker.size(), marker.size(), marker) == 0)
      return line.substr(2, line.size() - 2 - marker.size());
  }
  return {};
}

}  // namespace

std::string labelName(const std::string& datasetRoot, int label) {
  if (label == 0) return "background";
  if (label < 0) return std::to_string(label);
  const int model = label - 1;
  if (!datasetRoot.empty()) {
    const std::string name = syntheticName(GraspNetLayout(datasetRoot).modelObjPath(model));
    if (!name.empty()) return name;
  }
  char folder[32];
  std::snprintf(folder, sizeof folder, "model %03d", model);
  return folder;
}

}  // namespace graspscope::io
