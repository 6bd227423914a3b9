// graspscope: python/render_bindings.cpp — render(): `graspscope render` in-process. Keywords
// fill an app::RenderRequest directly (no argv, no CLI11, no temporary file) and renderRequest
// draws it, so a keyword means what its flag means on the command line; errors name keywords.
#include <cstdlib>
#include <limits>
#include <map>
#include <tuple>

#include "app/session/render_request.h"
#include "engine/core/error.h"
#include "engine/scene/picture_settings.h"
#include "io/formats/npz.h"
#include "io/formats/view_spec_json.h"
#include "python/bindings.h"

namespace graspscope::python {
namespace {

/// An (H, W, 3) uint8 view of the RGBA picture: no copy, the picture lives as long as the array.
py::array imageArray(ImageRgba8&& image) {
  auto* owner = new ImageRgba8(std::move(image));
  py::capsule free(owner, [](void* p) { delete static_cast<ImageRgba8*>(p); });
  const py::ssize_t w = owner->width, h = owner->height;
  return py::array_t<std::uint8_t>({h, w, py::ssize_t{3}}, {4 * w, py::ssize_t{4}, py::ssize_t{1}},
                                   owner->pixels.data(), free);
}

/// A C-contiguous, native-order numpy array as an NpyArray (the __init__.py side normalises).
io::NpyArray npyFrom(const py::array& a, const std::string& source) {
  io::NpyArray out;
  const char kind = a.dtype().kind();
  const auto size = a.dtype().itemsize();
  using io::DType;
  if (kind == 'f' && size == 4)
    out.dtype = DType::Float32;
  else if (kind == 'f' && size == 8)
    out.dtype = DType::Float64;
  else if (kind == 'i' && size == 4)
    out.dtype = DType::Int32;
  else if (kind == 'i' && size == 8)
    out.dtype = DType::Int64;
  else if (kind == 'b')
    out.dtype = DType::Bool;
  else if (kind == 'u' && size == 1)
    out.dtype = DType::UInt8;
  else
    throw Error(source, "is " + py::str(a.dtype()).cast<std::string>() +
                            "; expected float32/64, int32/64, bool or uint8");
  for (py::ssize_t i = 0; i < a.ndim(); ++i)
    out.shape.push_back(static_cast<std::size_t>(a.shape(i)));
  const auto* p = static_cast<const std::uint8_t*>(a.data());
  out.bytes.assign(p, p + a.nbytes());
  return out;
}

// Python values for request fields, with errors that name the keyword.
int wholeNumber(const py::handle& v, const std::string& name) {
  if (py::isinstance<py::str>(v)) {  // "64", as argparse hands it over
    const std::string t = v.cast<std::string>();
    char* end = nullptr;
    const long long n = std::strtoll(t.c_str(), &end, 10);
    if (t.empty() || *end || n < std::numeric_limits<int>::min() ||
        n > std::numeric_limits<int>::max())
      throw Error(name + " must be a whole number, not '" + t + "'");
    return static_cast<int>(n);
  }
  if (py::isinstance<py::bool_>(v) || !py::isinstance<py::int_>(v))
    throw Error(name + " must be a whole number, not " + py::repr(v).cast<std::string>());
  const long long n = v.cast<long long>();
  if (n < std::numeric_limits<int>::min() || n > std::numeric_limits<int>::max())
    throw Error(name + " is out of range: " + std::to_string(n));
  return static_cast<int>(n);
}
double number(const py::handle& v, const std::string& name) {
  if (py::isinstance<py::str>(v)) {
    const std::string t = v.cast<std::string>();
    char* end = nullptr;
    const double d = std::strtod(t.c_str(), &end);
    if (t.empty() || *end) throw Error(name + " must be a number, not '" + t + "'");
    return d;
  }
  if (py::isinstance<py::bool_>(v) ||
      !(py::isinstance<py::int_>(v) || py::isinstance<py::float_>(v)))
    throw Error(name + " must be a number, not " + py::repr(v).cast<std::string>());
  return v.cast<double>();
}
bool flag(const py::handle& v, const std::string& name) {
  if (!py::isinstance<py::bool_>(v))
    throw Error(name + " takes True or False, not " + py::repr(v).cast<std::string>());
  return v.cast<bool>();
}
std::string text(const py::handle& v, const std::string& name) {
  if (!py::isinstance<py::str>(v))
    throw Error(name + " takes a string, not " + py::repr(v).cast<std::string>());
  return v.cast<std::string>();
}

// A display setting's value as the text its parser reads: strings as they are, numbers as
// Python writes them (the shortest text that reads back the same double).
std::string settingText(const py::handle& v, const std::string& name) {
  if (py::isinstance<py::str>(v)) return v.cast<std::string>();
  if (!py::isinstance<py::bool_>(v) &&
      (py::isinstance<py::int_>(v) || py::isinstance<py::float_>(v)))
    return py::repr(v).cast<std::string>();
  throw Error(name + " takes a number or a string, not " + py::repr(v).cast<std::string>());
}

using Setter = void (*)(app::RenderRequest&, const py::handle&, const std::string&);

/// render()'s keywords beside the display settings: each sets one RenderRequest field.
const std::map<std::string, std::pair<Setter, const char*>>& requestKeywords() {
  using R = app::RenderRequest;
  using H = const py::handle&;
  using N = const std::string&;
  static const std::map<std::string, std::pair<Setter, const char*>> table = {
      {"output", {[](R& o, H v, N n) { o.output = text(v, n); }, "Also write this PNG"}},
      {"view",
       {[](R& o, H v, N n) { o.view = text(v, n); },
        "sensor, orbit, fit or a view JSON path (a dict: the view itself)"}},
      {"save_view",
       {[](R& o, H v, N n) { o.saveView = text(v, n); },
        "Write the view used as JSON (replay it with view=)"}},
      {"gl_platform",
       {[](R& o, H v, N n) { o.glPlatform = text(v, n); }, "auto, device or surfaceless (EGL)"}},
      {"width",
       {[](R& o, H v, N n) { o.width = wholeNumber(v, n); },
        "Image width in pixels (default: the frame's, or 1280)"}},
      {"height",
       {[](R& o, H v, N n) { o.height = wholeNumber(v, n); },
        "Image height in pixels (default: the frame's, or 720)"}},
      {"azimuth",
       {[](R& o, H v, N n) { o.azimuth = number(v, n); },
        "Orbit view: degrees around the up axis from the front"}},
      {"elevation",
       {[](R& o, H v, N n) { o.elevation = number(v, n); },
        "Orbit view: degrees above the horizon"}},
      {"zoom",
       {[](R& o, H v, N n) { o.zoom = number(v, n); },
        "Orbit view: distance scale (1 frames the scene)"}},
      {"scene",
       {[](R& o, H v, N n) { o.input.scene = wholeNumber(v, n); }, "Dataset root input: scene id"}},
      {"frame",
       {[](R& o, H v, N n) { o.input.frame = wholeNumber(v, n); },
        "Dataset root input: frame (annotation) id"}},
      {"camera",
       {[](R& o, H v, N n) { o.input.camera = text(v, n); },
        "Dataset root input: kinect or realsense"}},
      {"label",
       {[](R& o, H v, N n) { o.input.label = text(v, n); },
        "Label image (PNG) of a frame folder input"}},
      {"no_mask",
       {[](R& o, H v, N n) { o.input.noMask = flag(v, n); },
        "Ignore the frame folder's workspace_mask.png"}},
      {"drop_nan",
       {[](R& o, H v, N n) { o.input.dropNan = flag(v, n); },
        "Drop points with a non-finite coordinate"}},
      {"bundle",
       {[](R& o, H v, N n) { o.picture.bundle = text(v, n); },
        "GSNet prediction bundle .npz (a dict: the end_points themselves)"}},
      {"batch",
       {[](R& o, H v, N n) { o.picture.batch = wholeNumber(v, n); },
        "Sample of a bundle with a batch dimension"}},
      {"model",
       {[](R& o, H v, N n) { o.picture.model = text(v, n); },
        "Predict with GSNet weights ('default': the shipped model)"}},
      {"annotations",
       {[](R& o, H v, N n) { o.picture.annotations = text(v, n); }, "Annotation sidecar JSON"}},
      {"grasps",
       {[](R& o, H v, N n) { o.picture.grasps.path = text(v, n); },
        "GraspGroup .npy path (an array: the grasps themselves)"}},
      {"verdicts",
       {[](R& o, H v, N n) { o.picture.grasps.verdicts = text(v, n); },
        "Verdicts .npy written by graspscope eval: colours grasps by verdict"}},
      {"compare",
       {[](R& o, H v, N n) { o.picture.grasps.compare = text(v, n); },
        "A second run's dump compared with grasps= grasp by grasp (grasp_color='transition')"}},
      {"compare_verdicts",
       {[](R& o, H v, N n) { o.picture.grasps.compareVerdicts = text(v, n); },
        "Verdicts of compare= written by graspscope eval (else evaluated)"}},
      {"gripper",
       {[](R& o, H v, N n) { o.picture.grasps.gripperPath = text(v, n); },
        "Gripper dimensions JSON"}},
      {"allow_far_grasps",
       {[](R& o, H v, N n) { o.picture.grasps.allowFar = flag(v, n); },
        "Draw grasps whose centres lie away from the cloud"}},
      {"voxel",
       {[](R& o, H v, N n) { o.picture.grasps.collide.voxel = number(v, n); },
        "Collision check: voxel size of the down-sampled scene (m)"}},
      {"approach",
       {[](R& o, H v, N n) { o.picture.grasps.collide.approach = number(v, n); },
        "Collision check: approach corridor behind the palm (m)"}},
      {"threshold",
       {[](R& o, H v, N n) { o.picture.grasps.collide.threshold = number(v, n); },
        "Collision check: collide when scene voxels / gripper volume exceeds this"}},
      {"empty_threshold",
       {[](R& o, H v, N n) { o.picture.grasps.collide.emptyThreshold = number(v, n); },
        "Collision check: empty when voxels between the fingers / their volume is below this"}},
      {"landscape",
       {[](R& o, H v, N n) { o.landscape.at = settingText(v, n); },
        "300-view landscape of a dataset point: POINT_INDEX or x,y,z (m)"}},
      {"landscape_json",
       {[](R& o, H v, N n) { o.landscape.json = text(v, n); }, "Also write the landscape as JSON"}},
      {"landscape_closeup",
       {[](R& o, H v, N n) { o.landscape.closeup = text(v, n); },
        "Close-up PNG of the sphere alone"}},
      {"landscape_radius",
       {[](R& o, H v, N n) { o.landscape.radius = number(v, n); }, "Sphere radius (m)"}},
  };
  return table;
}

/// `graspscope render` as a typed request built from keywords: the display settings through
/// their table (engine/scene/picture_settings.h), every other keyword through requestKeywords.
py::tuple render(const py::object& input, const py::object& frame, const py::object& grasps,
                 const py::object& bundle, const py::object& viewJson,
                 const std::vector<std::string>& fields, const py::dict& keywords) {
  app::RenderRequest o;
  o.spelling = app::Spelling::Python;
  if (!input.is_none()) o.input.input = input.cast<std::string>();
  o.input.fields = fields;
  for (const auto& [key, value] : keywords) {
    const std::string k = py::str(key), name = k + "=";
    // no_legend=True, no_nms=True: the CLI's --no-legend and --no-nms, spelt as keywords.
    if (const DisplaySetting* row = k.rfind("no_", 0) == 0 ? displaySetting(k.substr(3)) : nullptr;
        row && row->option && std::holds_alternative<bool PictureSettings::*>(row->field)) {
      app::setDisplayFlag(o.picture.display, *row, !flag(value, name), name);
    } else if (const DisplaySetting* row = displaySetting(k); row && row->option) {
      if (std::holds_alternative<bool PictureSettings::*>(row->field))
        app::setDisplayFlag(o.picture.display, *row, flag(value, name), name);
      else
        app::setDisplayText(o.picture.display, *row, settingText(value, name), name);
    } else if (auto it = requestKeywords().find(k); it != requestKeywords().end()) {
      it->second.first(o, value, name);
    } else {
      throw Error("render: no keyword '" + k + "'");
    }
    o.given.insert(k);
  }
  app::RenderMemory memory;
  if (!frame.is_none()) memory.input = frame.cast<std::shared_ptr<Frame>>()->input;
  if (!grasps.is_none()) memory.grasps = graspsFromArray(grasps, "grasps");
  if (!viewJson.is_none())
    memory.view = io::viewStateFromJson(viewJson.cast<std::string>(), "view");
  if (!bundle.is_none()) {
    // GSNet's end_points as arrays: read with the checks a bundle file gets, no file written.
    std::map<std::string, io::NpyArray> arrays;
    for (const auto& [key, value] : bundle.cast<py::dict>()) {
      const std::string name = py::str(key);
      arrays[name] =
          npyFrom(py::array::ensure(value, py::array::c_style), "bundle['" + name + "']");
    }
    memory.bundle = std::make_shared<const io::PredictionBundle>(
        io::readPredictionBundle(io::MemoryArrays("bundle", std::move(arrays))));
  }
  app::RenderResult result;
  {
    py::gil_scoped_release release;
    result = app::renderRequest(o, memory);
  }
  const ViewSpec view = result.view;
  return py::make_tuple(imageArray(std::move(result.image)),
                        py::make_tuple(view.width, view.height));
}

/// (keyword, kind, help) of every render() keyword: kind is "switch", "value" or "path".
std::vector<std::tuple<std::string, std::string, std::string>> renderKeywords() {
  std::vector<std::tuple<std::string, std::string, std::string>> out;
  const PictureSettings defaults;
  for (const DisplaySetting& row : displaySettings()) {
    if (!row.option) continue;
    const auto* flag = std::get_if<bool PictureSettings::*>(&row.field);
    out.emplace_back(row.key, flag ? "switch" : "value", row.help);
    if (flag && (defaults.**flag || row.negatable))
      out.emplace_back(std::string("no_") + row.key, "switch",
                       std::string("The same as ") + row.key + "=False");
  }
  for (const auto& [key, entry] : requestKeywords())
    out.emplace_back(key, "value", entry.second);
  return out;
}

}  // namespace

void bindRender(py::module_& m) {
  m.def("_render", &render, py::arg("input"), py::arg("frame"), py::arg("grasps"),
        py::arg("bundle"), py::arg("view_json"), py::arg("fields"), py::arg("keywords"),
        "render() with its keywords sorted out (see render).");
  m.def("_render_keywords", &renderKeywords,
        "(keyword, kind, help) of every render() keyword beside input, grasps, view, bundle "
        "and fields.");
}

}  // namespace graspscope::python
