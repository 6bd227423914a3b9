// graspscope: tests/fuzz/obj_fuzz.cpp — Wavefront OBJ meshes (models/NNN/textured.obj).
#include "io/formats/mesh_files.h"
#include "tests/fuzz/fuzz_support.h"

GRASPSCOPE_FUZZ_FILE(".obj")

void fuzzFile(const std::string& path) {
  (void)graspscope::io::readObj(path);
}
