// graspscope: python/frame_bindings.cpp — graspscope.Frame, load_frame(), cloud(), PNG files.
#include <cstring>

#include "app/session/request_parsing.h"
#include "engine/core/error.h"
#include "engine/graspness/graspness.h"
#include "io/dataset/graspnet_layout.h"
#include "io/formats/png_io.h"
#include "python/bindings.h"

namespace graspscope::python {
namespace {

/// Attaches {name: array} fields like --field NAME=FILE.npy, with the same checks.
void attachArrayFields(PointCloud& cloud,
                       const std::vector<std::pair<std::string, py::object>>& f) {
  for (const auto& [name, obj] : f) {
    const std::string src = "fields['" + name + "']";
    const auto a = py::array_t<float, py::array::c_style | py::array::forcecast>::ensure(obj);
    if (!a || !(a.ndim() == 1 || (a.ndim() == 2 && a.shape(1) == 1)))
      throw Error(src, "field array must be (N,) or (N, 1) numbers");
    if (static_cast<std::size_t>(a.shape(0)) != cloud.size())
      throw Error(src, "field array has " + std::to_string(a.shape(0)) +
                           " values but the cloud has " + std::to_string(cloud.size()) + " points");
    cloud.setField({name, std::vector<float>(a.data(), a.data() + a.shape(0)), false});
  }
}

/// Splits a fields dict into --field NAME=FILE entries (str values) and arrays.
std::vector<std::pair<std::string, py::object>> splitFields(const py::dict& fields,
                                                            app::InputFlags& flags) {
  std::vector<std::pair<std::string, py::object>> arrays;
  for (const auto& [k, v] : fields) {
    const std::string name = py::str(k);
    if (py::isinstance<py::str>(v))
      flags.fields.push_back(name + "=" + v.cast<std::string>());
    else
      arrays.emplace_back(name, py::reinterpret_borrow<py::object>(v));
  }
  return arrays;
}

std::shared_ptr<Frame> loadFrame(const std::string& path, int scene, int frame,
                                 const std::string& camera, const std::string& label, bool noMask,
                                 bool dropNan, const py::dict& fields, bool graspness) {
  auto f = std::make_shared<Frame>();
  f->flags.input = path;
  f->flags.scene = scene;
  f->flags.frame = frame;
  f->flags.camera = camera;
  f->flags.label = label;
  f->flags.noMask = noMask;
  f->flags.dropNan = dropNan;
  const auto arrays = splitFields(fields, f->flags);
  io::InputOptions o = f->flags.options();
  o.groundTruthGraspness = graspness && io::GraspNetLayout::looksLikeDataset(path);
  f->graspness = graspness;
  io::LoadedInput in;
  {
    py::gil_scoped_release release;
    in = io::loadInput(path, o);
  }
  attachArrayFields(in.cloud, arrays);
  f->reloadable = arrays.empty();
  for (const auto& a : arrays)
    f->arrayFields.push_back(a.first);
  f->input = std::make_shared<const io::LoadedInput>(std::move(in));
  return f;
}

std::shared_ptr<Frame> cloudFrame(const py::handle& points, const py::object& colors,
                                  const py::dict& fields, bool dropNan, const std::string& name) {
  PointCloud c;
  c.positions = pointsFromArray(points, name);
  if (!colors.is_none()) {
    const auto a =
        py::array_t<std::uint8_t, py::array::c_style | py::array::forcecast>::ensure(colors);
    if (!a || a.ndim() != 2 || a.shape(1) != 3 || static_cast<std::size_t>(a.shape(0)) != c.size())
      throw Error(name, "colors must be (N, 3) uint8 with one row per point");
    c.colors.resize(c.size());
    std::memcpy(c.colors.data(), a.data(), c.size() * sizeof(Rgb8));
  }
  app::InputFlags flags;
  flags.input = name;
  flags.dropNan = dropNan;
  const auto arrays = splitFields(fields, flags);
  io::LoadedInput in = io::cloudInput(std::move(c), name, flags.options());
  attachArrayFields(in.cloud, arrays);
  auto f = std::make_shared<Frame>();
  f->flags = flags;
  f->fromArrays = true;
  for (const auto& a : arrays)
    f->arrayFields.push_back(a.first);
  f->input = std::make_shared<const io::LoadedInput>(std::move(in));
  return f;
}

template <class T>
py::array view(const py::object& owner, const T* data, std::vector<py::ssize_t> shape) {
  return readOnly(py::array_t<T>(shape, data, owner));
}

py::object intrinsics(const Frame& f) {
  if (!f.input->frame) return py::none();
  const PinholeIntrinsics& k = f.input->frame->intrinsics;
  std::vector<double> m{k.fx, 0, k.cx, 0, k.fy, k.cy, 0, 0, 1};
  return ownedArray(std::move(m), {3, 3});
}

}  // namespace

std::shared_ptr<Frame> frameFrom(const py::handle& input, const app::InputFlags& flags) {
  if (py::isinstance<Frame>(input)) return input.cast<std::shared_ptr<Frame>>();
  if (py::isinstance<py::str>(input) || py::hasattr(input, "__fspath__")) {
    const std::string path = py::str(input);
    return loadFrame(path, flags.scene, flags.frame, flags.camera, flags.label, flags.noMask,
                     flags.dropNan, py::dict(), false);
  }
  return cloudFrame(input, py::none(), py::dict(), flags.dropNan, "points");
}

void bindFrames(py::module_& m) {
  py::class_<Frame, std::shared_ptr<Frame>>(m, "Frame",
                                            "A loaded input: a cloud (numpy views, read-only) and, "
                                            "for an RGB-D frame, its camera.")
      .def_property_readonly(
          "source", [](const Frame& f) { return f.input->source; }, "What it was loaded from")
      .def_property_readonly(
          "points",
          [](const py::object& self) {
            const auto& p = self.cast<const Frame&>().input->cloud.positions;
            return view(self, p.empty() ? nullptr : p[0].data(),
                        {static_cast<py::ssize_t>(p.size()), 3});
          },
          "(N, 3) float32 positions (camera frame for RGB-D frames), a view")
      .def_property_readonly(
          "colors",
          [](const py::object& self) -> py::object {
            const auto& c = self.cast<const Frame&>().input->cloud.colors;
            if (c.empty()) return py::none();
            return view(self, &c[0].r, {static_cast<py::ssize_t>(c.size()), 3});
          },
          "(N, 3) uint8 colours or None, a view")
      .def_property_readonly(
          "fields",
          [](const py::object& self) {
            py::dict d;
            for (const ScalarField& f : self.cast<const Frame&>().input->cloud.fields())
              d[py::str(f.name)] =
                  view(self, f.values.data(), {static_cast<py::ssize_t>(f.values.size())});
            return d;
          },
          "{name: (N,) float32} per-point fields (depth, height, label, graspness, ...), views")
      .def_property_readonly(
          "pixel_index",
          [](const py::object& self) -> py::object {
            const auto& p = self.cast<const Frame&>().input->pixelIndex;
            if (p.empty()) return py::none();
            return view(self, p.data(), {static_cast<py::ssize_t>(p.size())});
          },
          "RGB-D frames: (N,) int32 row-major depth pixel of each point, a view; else None")
      .def_property_readonly("intrinsics", &intrinsics,
                             "3x3 camera matrix K (float64) of an RGB-D frame, else None")
      .def_property_readonly(
          "image_size",
          [](const Frame& f) -> py::object {
            if (!f.input->frame) return py::none();
            return py::make_tuple(f.input->frame->width, f.input->frame->height);
          },
          "(width, height) of an RGB-D frame, else None")
      .def_property_readonly(
          "files", [](const Frame& f) { return f.input->files; }, "Files it was read from")
      .def_property_readonly(
          "_load_args",
          [](const Frame& f) -> py::object {
            if (!f.reloadable) return py::none();
            const app::InputFlags& i = f.flags;
            py::dict d;
            d["input"] = i.input;
            d["scene"] = i.scene;
            d["frame"] = i.frame;
            d["camera"] = i.camera;
            if (!i.label.empty()) d["label"] = i.label;
            if (i.noMask) d["no_mask"] = true;
            if (i.dropNan) d["drop_nan"] = true;
            d["fields"] = i.fields;
            return d;
          },
          "The INPUT and render() keywords that load this frame again (None for arrays)")
      .def_property_readonly(
          "_state",
          [](const Frame& f) {
            // What pickling needs to build the frame again (see graspscope/__init__.py).
            const app::InputFlags& i = f.flags;
            py::dict files;
            for (const std::string& field : i.fields) {
              const auto eq = field.find('=');
              files[py::str(field.substr(0, eq))] = field.substr(eq + 1);
            }
            return py::dict(py::arg("path") = i.input, py::arg("from_arrays") = f.fromArrays,
                            py::arg("scene") = i.scene, py::arg("frame") = i.frame,
                            py::arg("camera") = i.camera, py::arg("label") = i.label,
                            py::arg("no_mask") = i.noMask, py::arg("drop_nan") = i.dropNan,
                            py::arg("field_files") = files, py::arg("array_fields") = f.arrayFields,
                            py::arg("graspness") = f.graspness);
          },
          "How the frame was made (for pickling)")
      .def("__len__", [](const Frame& f) { return f.input->cloud.size(); })
      .def("__repr__", [](const Frame& f) {
        return "<graspscope.Frame " + f.input->source + ": " +
               std::to_string(f.input->cloud.size()) + " points>";
      });

  m.def("load_frame", &loadFrame, py::arg("path"), py::arg("scene") = 0, py::arg("frame") = 0,
        py::arg("camera") = "kinect", py::arg("label") = "", py::arg("no_mask") = false,
        py::arg("drop_nan") = false, py::arg("fields") = py::dict(), py::arg("graspness") = false,
        R"(Loads an INPUT as `graspscope render` does: a frame folder (color.png, depth.png,
meta.mat[, workspace_mask.png]), a dataset root in the GraspNet layout (scene, frame,
camera pick the frame), a .ply/.pcd/.npy cloud or 'builtin:tabletop'.

label: a label image for a frame folder (--label); no_mask: ignore workspace_mask.png;
drop_nan: drop NaN/inf points of a cloud file; fields: {name: FILE.npy or (N,) array};
graspness: a dataset frame's GraspNet-masked cloud with its ground-truth field 'graspness'.
Raises graspscope.Error with the CLI's message.)");
  m.def("cloud", &cloudFrame, py::arg("points"), py::arg("colors") = py::none(),
        py::arg("fields") = py::dict(), py::arg("drop_nan") = false, py::arg("name") = "points",
        R"(A Frame from arrays, checked like a .npy cloud file: points (N, 3) float32/float64,
colors (N, 3) uint8, fields {name: (N,) array}. drop_nan drops NaN/inf points instead of
refusing them; the field 'height' (above the fitted table plane) is added.)");

  m.def(
      "read_png",
      [](const std::string& path) {
        io::PngImage png;
        {
          py::gil_scoped_release release;
          png = io::readPng(path);
        }
        if (png.bitDepth == 16)
          return py::array(
              ownedArray(std::move(png.data16), {png.height, png.width, png.channels}));
        return py::array(ownedArray(std::move(png.data8), {png.height, png.width, png.channels}));
      },
      py::arg("path"), "Decodes a PNG to an (H, W, C) uint8 (or uint16) array, as stored.");
  m.def(
      "write_png",
      [](const std::string& path, const py::handle& image) {
        const auto a =
            py::array_t<std::uint8_t, py::array::c_style | py::array::forcecast>::ensure(image);
        if (!a || a.ndim() != 3 || (a.shape(2) != 3 && a.shape(2) != 4))
          throw Error(path, "write_png needs an (H, W, 3) or (H, W, 4) uint8 image");
        ImageRgba8 img(static_cast<int>(a.shape(1)), static_cast<int>(a.shape(0)));
        const std::size_t c = static_cast<std::size_t>(a.shape(2));
        for (std::size_t i = 0; i < static_cast<std::size_t>(img.width) * img.height; ++i)
          for (std::size_t k = 0; k < 4; ++k)
            img.pixels[4 * i + k] = k < c ? a.data()[c * i + k] : 255;
        py::gil_scoped_release release;
        io::writePng(path, img);
      },
      py::arg("path"), py::arg("image"),
      "Writes an (H, W, 3|4) uint8 image as an RGB PNG, atomically (libpng level 1, as render).");
}

}  // namespace graspscope::python
