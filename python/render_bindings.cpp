// graspscope: python/render_bindings.cpp — render(): `graspscope render` in-process. The
// Python side turns keyword arguments into the verb's flags; they are parsed by the verb's own
// CLI11 options (addRenderOptions) and drawn by renderRequest, so every flag means what it
// means on the command line and fails with the same message.
#include <algorithm>

#include "app/cli/render_flags.h"
#include "engine/core/error.h"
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

py::tuple render(std::vector<std::string> args, const py::object& frame, const py::object& grasps,
                 const py::object& bundle, const py::object& viewJson) {
  app::RenderRequest o;
  CLI::App verb{"graspscope render", "render"};
  verb.add_option("-o,--output", o.output, "Output PNG");
  app::addRenderOptions(verb, o);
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
    std::reverse(args.begin(), args.end());  // CLI11 takes its arguments last first
    verb.parse(args);
    result = app::renderRequest(o, app::givenFlags(verb), memory);
  }
  const ViewSpec view = result.view;
  return py::make_tuple(imageArray(std::move(result.image)),
                        py::make_tuple(view.width, view.height));
}

}  // namespace

void bindRender(py::module_& m) {
  m.def("_render", &render, py::arg("args"), py::arg("frame") = py::none(),
        py::arg("grasps") = py::none(), py::arg("bundle") = py::none(),
        py::arg("view_json") = py::none(),
        "render() with the flags of `graspscope render` already spelt out (see render).");
  m.def(
      "_render_keywords",
      [] {
        app::RenderRequest o;
        CLI::App verb{"render", "render"};
        app::addRenderOptions(verb, o);
        std::vector<std::string> names;
        for (const CLI::Option* opt : verb.get_options())
          for (std::string n : opt->get_lnames()) {
            std::replace(n.begin(), n.end(), '-', '_');
            names.push_back(n);
          }
        return names;
      },
      "render()'s keywords: the long flags of `graspscope render`, - as _.");
  m.def(
      "_render_help",
      [] {
        app::RenderRequest o;
        CLI::App verb{"graspscope render: the flags render()'s keyword arguments become", "render"};
        verb.add_option("-o,--output", o.output, "Output PNG");
        app::addRenderOptions(verb, o);
        return verb.help();
      },
      "The flags of `graspscope render` (render()'s keywords are these, - as _).");
}

}  // namespace graspscope::python
