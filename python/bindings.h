// graspscope: python/bindings.h — what the binding files share: the Frame the module hands
// out, numpy conversions, and one bind function per topic (frames, render, grasps, eval, gsnet).
#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <memory>
#include <string>
#include <vector>

#include "app/session/request_parsing.h"
#include "engine/grasp/grasp.h"
#include "io/dataset/input.h"

namespace graspscope::python {
namespace py = pybind11;

/// A loaded input as Python sees it: numpy views into the C++ cloud (kept alive by the views).
struct Frame {
  std::shared_ptr<const io::LoadedInput> input;
  /// How it was loaded (INPUT and its flags): the verbs that take an INPUT load it again from
  /// these, so a dataset frame keeps its ground truth. Empty input.input: built from arrays.
  app::InputFlags flags;
  bool reloadable = false;  ///< false when arrays were attached, so only `input` holds it all
  std::vector<std::string> arrayFields;  ///< fields given as arrays (pickled with the frame)
  bool fromArrays = false;               ///< built by cloud(), not loaded from a path
  bool graspness = false;                ///< load_frame(graspness=True)
};

/// An array that owns `values` (freed with the array, through a capsule): no copy is made.
template <class T>
py::array_t<T> ownedArray(std::vector<T>&& values, const std::vector<py::ssize_t>& shape) {
  auto* owner = new std::vector<T>(std::move(values));
  py::capsule free(owner, [](void* p) { delete static_cast<std::vector<T>*>(p); });
  return py::array_t<T>(shape, owner->data(), free);
}

/// Marks a view into C++ data read-only: writing through it would change a Frame in place.
py::array readOnly(py::array a);

/// A GraspGroup from an (N, 17) float32/float64 array (graspnetAPI's grasp_group_array),
/// checked like a .npy file (shape, dtype, finite values, rotations); `source` names it.
GraspGroup graspsFromArray(const py::handle& array, const std::string& source);
/// (N, 17) float64, the rows the CLI writes.
py::array_t<double> graspArray(const GraspGroup& grasps);
/// (N, 3) float32/float64 points as the CLI reads a .npy cloud (float32 positions).
std::vector<Eigen::Vector3f> pointsFromArray(const py::handle& array, const std::string& source);
/// Frame, an (N, 3) array or a path (loaded with `flags`) as the input of a verb.
std::shared_ptr<Frame> frameFrom(const py::handle& input, const app::InputFlags& flags);

void bindFrames(py::module_& m);
void bindRender(py::module_& m);
void bindGrasps(py::module_& m);
void bindEval(py::module_& m);
void bindGsnet(py::module_& m);

}  // namespace graspscope::python
