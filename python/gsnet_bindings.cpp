// graspscope: python/gsnet_bindings.cpp — detect(): `graspscope detect` in-process. The GSNet
// plugin (LibTorch) is dlopened on the first call only, so `import graspscope` stays cheap.
#include "app/session/detect_request.h"
#include "app/session/gsnet_plugin.h"
#include "engine/core/error.h"
#include "python/bindings.h"

namespace graspscope::python {
namespace {

py::dict detect(const py::handle& input, const std::string& model, std::size_t points,
                std::uint32_t seed, bool collision, bool asSampled, bool uniformSeeds, int scene,
                int frame, const std::string& camera) {
  app::DetectRequest r;
  r.model = model;
  r.points = points;
  r.seed = seed;
  r.collision = collision;
  r.asSampled = asSampled;
  r.uniformSeeds = uniformSeeds;
  app::checkDetectRequest(r);
  app::resolveModelPath(r.model);  // a missing model is reported before the input is read
  app::InputFlags flags;
  flags.scene = scene;
  flags.frame = frame;
  flags.camera = camera;
  const std::shared_ptr<Frame> f = frameFrom(input, flags);
  app::DetectResult out;
  std::vector<io::BundleArray> arrays;
  {
    py::gil_scoped_release release;
    out = app::detectGrasps(r, app::networkInput(*f->input, f->flags));
    arrays = io::bundleArrays(out.bundle, /*forwardPass=*/true);
  }
  py::dict d;
  for (io::BundleArray& a : arrays) {
    const std::vector<py::ssize_t> shape(a.shape.begin(), a.shape.end());
    if (a.f64.empty())
      d[py::str(a.key)] = ownedArray(std::move(a.f32), shape);
    else
      d[py::str(a.key)] = ownedArray(std::move(a.f64), shape);
  }
  const gsnet::ForwardStats& raw = out.stats;
  d["info"] =
      py::dict(py::arg("model") = out.modelPath, py::arg("width") = out.info.width,
               py::arg("seed_dim") = out.info.seedDim, py::arg("format") = out.info.format,
               py::arg("graspable") = raw.graspableCount, py::arg("collided") = out.collided,
               py::arg("ms") = py::dict(
                   py::arg("sample") = raw.msSample, py::arg("backbone") = raw.msBackbone,
                   py::arg("fps") = raw.msFps, py::arg("view") = raw.msView,
                   py::arg("grouping") = raw.msGroup, py::arg("operation") = raw.msOperation,
                   py::arg("decode") = raw.msDecode));
  return d;
}

}  // namespace

void bindGsnet(py::module_& m) {
  m.def("detect", &detect, py::arg("input"), py::arg("model") = "default",
        py::arg("points") = 15000, py::arg("seed") = 0, py::arg("collision") = false,
        py::arg("as_sampled") = false, py::arg("uniform_seeds") = false, py::arg("scene") = 0,
        py::arg("frame") = 0, py::arg("camera") = "kinect",
        R"(GSNet on an input (`graspscope detect`, LibTorch on the CPU): input is an INPUT path
(a dataset frame gives the network GraspNet's masked cloud, as in training), a Frame or an
(N, 3) array. model: weights from graspscope train, a graspness_implementation checkpoint
(.tar) or 'default' (assets/models/gsnet_small.pt). Returns GSNet's end_points as numpy
arrays under their names (point_clouds (1,N,3), objectness_score (1,2,N), graspness_score
(1,N), xyz_graspable, view_score, grasp_top_view_inds, grasp_score_pred, grasp_width_pred),
'grasps' (K, 17) float64 (pred_decode; collided ones dropped with collision=True) and 'info'.
These are the arrays of the bundle `detect -o B.npz` writes. np.savez(path, **d) without
'info' gives a bundle render(bundle=path) reads.)");
}

}  // namespace graspscope::python
