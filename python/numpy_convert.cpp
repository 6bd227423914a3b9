// graspscope: python/numpy_convert.cpp — numpy ↔ engine types, with the CLI's checks.
#include "engine/core/error.h"
#include "python/bindings.h"

namespace graspscope::python {
namespace {

std::string describe(const py::array& a) {
  std::string s = "(";
  for (py::ssize_t i = 0; i < a.ndim(); ++i)
    s += (i ? ", " : "") + std::to_string(a.shape(i));
  if (a.ndim() == 1) s += ",";
  return s + ") " + py::str(a.dtype()).cast<std::string>();
}

py::array asArray(const py::handle& obj, const std::string& source, const char* what) {
  py::array a = py::array::ensure(obj);  // null (error cleared) when it cannot be one
  if (!a) throw Error(source, std::string(what) + " must be a numpy array");
  return a;
}

}  // namespace

py::array readOnly(py::array a) {
  py::detail::array_proxy(a.ptr())->flags &= ~py::detail::npy_api::NPY_ARRAY_WRITEABLE_;
  return a;
}

GraspGroup graspsFromArray(const py::handle& obj, const std::string& source) {
  py::array a = asArray(obj, source, "grasps");
  const bool empty1d = a.ndim() == 1 && a.shape(0) == 0;
  if ((a.ndim() != 2 || a.shape(1) != kGraspRowLength) && !empty1d)
    throw Error(source, "grasp array is " + describe(a) +
                            "; a GraspGroup is (N, 17): score, width, height, depth, "
                            "rotation (9), translation (3), object_id");
  if (a.dtype().kind() != 'f')
    throw Error(source, "grasp array is " + describe(a) + "; expected float32 or float64");
  const std::size_t n = a.ndim() == 2 ? static_cast<std::size_t>(a.shape(0)) : 0;
  // A float64 C-contiguous array is read in place; others are converted once, like toDouble().
  const auto rows64 = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(a);
  return graspsFromRows(std::vector<double>(rows64.data(), rows64.data() + n * kGraspRowLength), n,
                        source);
}

py::array_t<double> graspArray(const GraspGroup& grasps) {
  return ownedArray(graspRows(grasps), {static_cast<py::ssize_t>(grasps.size()), kGraspRowLength});
}

std::vector<Eigen::Vector3f> pointsFromArray(const py::handle& obj, const std::string& source) {
  py::array a = asArray(obj, source, "points");
  if (a.dtype().kind() != 'f' || a.ndim() != 2 || a.shape(1) != 3)
    throw Error(source, "point array is " + describe(a) + "; expected (N, 3) float32 or float64");
  if (a.shape(0) == 0) throw Error(source, "point array is empty");
  const auto f = py::array_t<float, py::array::c_style | py::array::forcecast>::ensure(a);
  const float* v = f.data();
  std::vector<Eigen::Vector3f> p(static_cast<std::size_t>(a.shape(0)));
  for (std::size_t i = 0; i < p.size(); ++i)
    p[i] = Eigen::Vector3f(v[3 * i], v[3 * i + 1], v[3 * i + 2]);
  return p;
}

}  // namespace graspscope::python
