// graspscope: python/grasp_bindings.cpp — nms(), collide(), labels_to_grasps().
#include "app/session/grasp_requests.h"
#include "engine/core/error.h"
#include "io/formats/grasp_files.h"
#include "python/bindings.h"

namespace graspscope::python {
namespace {

py::array_t<double> nms(const py::handle& grasps, double translation, double rotationDeg) {
  const GraspGroup g = graspsFromArray(grasps, "grasps");
  GraspGroup kept;
  {
    py::gil_scoped_release release;
    kept = app::nmsGrasps(g, translation, rotationDeg);
  }
  return graspArray(kept);
}

py::dict collide(const py::handle& input, const py::handle& grasps, double voxel, double approach,
                 double threshold, double emptyThreshold, const std::string& gripperPath, int scene,
                 int frame, const std::string& camera) {
  app::InputFlags flags;
  flags.scene = scene;
  flags.frame = frame;
  flags.camera = camera;
  const std::shared_ptr<Frame> f = frameFrom(input, flags);
  const GraspGroup g = graspsFromArray(grasps, "grasps");
  app::CollisionFlags c;
  c.voxel = voxel;
  c.approach = approach;
  c.threshold = threshold;
  c.emptyThreshold = emptyThreshold;
  std::vector<GraspCollision> r;
  {
    py::gil_scoped_release release;
    const GripperSpec spec =
        gripperPath.empty() ? io::defaultGripperSpec() : io::readGripperSpec(gripperPath);
    // The CLI's order of checks: the voxel is refused after the input and grasps are read.
    std::vector<Eigen::Vector3d> points;
    points.reserve(f->input->cloud.size());
    for (const auto& p : f->input->cloud.positions)
      points.push_back(p.cast<double>());
    r = app::collideGrasps(points, g, c, spec);
  }
  const std::size_t n = r.size();
  std::vector<bool> collides(n), empty(n);
  std::vector<double> iou(n);
  std::vector<std::int64_t> inner(n);
  std::vector<std::vector<std::int64_t>> parts(kGripperPartCount, std::vector<std::int64_t>(n));
  py::list worst;
  for (std::size_t i = 0; i < n; ++i) {
    collides[i] = r[i].collides;
    empty[i] = r[i].empty;
    iou[i] = r[i].iou;
    inner[i] = r[i].innerPoints;
    for (int p = 0; p < kGripperPartCount; ++p)
      parts[p][i] = r[i].partPoints[p];
    worst.append(r[i].collides ? gripperPartName(r[i].worstPart()) : "");
  }
  const auto boolArray = [](const std::vector<bool>& v) {
    py::array_t<bool> a(static_cast<py::ssize_t>(v.size()));
    for (std::size_t i = 0; i < v.size(); ++i)
      a.mutable_data()[i] = v[i];
    return a;
  };
  py::dict partDict;
  for (int p = 0; p < kGripperPartCount; ++p)
    partDict[gripperPartName(static_cast<GripperPart>(p))] =
        ownedArray(std::move(parts[p]), {static_cast<py::ssize_t>(n)});
  py::dict out;
  out["collides"] = boolArray(collides);
  out["empty"] = boolArray(empty);
  out["iou"] = ownedArray(std::move(iou), {static_cast<py::ssize_t>(n)});
  out["inner_points"] = ownedArray(std::move(inner), {static_cast<py::ssize_t>(n)});
  out["part_points"] = partDict;
  out["worst_part"] = worst;
  out["parameters"] =
      py::dict(py::arg("voxel") = voxel, py::arg("approach") = approach,
               py::arg("threshold") = threshold, py::arg("empty_threshold") = emptyThreshold);
  return out;
}

py::array_t<double> labelsToGrasps(const std::string& root, int scene, int frame,
                                   const std::string& camera, double friction) {
  GraspGroup g;
  {
    py::gil_scoped_release release;
    g = app::labelsToGrasps(root, scene, frame, camera, friction);
  }
  return graspArray(g);
}

}  // namespace

void bindGrasps(py::module_& m) {
  m.def("nms", &nms, py::arg("grasps"), py::arg("translation") = 0.03,
        py::arg("rotation_deg") = 30.0,
        R"(Grasp NMS with graspnetAPI's semantics (`graspscope nms`): grasps (N, 17) float32/
float64 (gg.grasp_group_array); a grasp is dropped when a better one is closer than
`translation` metres AND `rotation_deg` degrees. Returns the kept rows, (M, 17) float64,
score descending: the rows `graspscope nms` writes.)");
  m.def("collide", &collide, py::arg("input"), py::arg("grasps"), py::arg("voxel") = 0.01,
        py::arg("approach") = 0.05, py::arg("threshold") = 0.01, py::arg("empty_threshold") = 0.01,
        py::arg("gripper") = "", py::arg("scene") = 0, py::arg("frame") = 0,
        py::arg("camera") = "kinect",
        R"(The model-free collision check of graspnet-baseline (`graspscope collide`): input is
a Frame, an (N, 3) points array or an INPUT path (scene/frame/camera for a dataset root);
grasps (N, 17). Returns {'collides': bool (N,), 'empty': bool (N,), 'iou': (N,),
'inner_points': (N,), 'part_points': {part: (N,)}, 'worst_part': [str], 'parameters'}:
the mask and the per-part report of `collide -o MASK.npy --report R.json`.)");
  m.def("labels_to_grasps", &labelsToGrasps, py::arg("dataset"), py::arg("scene") = 0,
        py::arg("frame") = 0, py::arg("camera") = "kinect", py::arg("friction") = 0.4,
        R"(Ground-truth grasps of a dataset frame as graspnetAPI's loadGrasp gives them
(`graspscope labels-to-grasps`): 0 < mu <= friction, no scene collision, score 1.1 - mu.
Returns (N, 17) float64.)");
}

}  // namespace graspscope::python
