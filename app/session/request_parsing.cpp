// graspscope: app/session/request_parsing.cpp
#include "app/session/request_parsing.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <limits>

#include "engine/core/error.h"
#include "engine/core/shard.h"
#include "io/dataset/graspnet_layout.h"

namespace graspscope::app {
namespace {

bool parseFloat(const std::string& s, float& out) {
  if (s.empty()) return false;
  char* end = nullptr;
  out = std::strtof(s.c_str(), &end);
  return end == s.c_str() + s.size();
}

bool parseCount(const std::string& s, std::size_t& out) {
  if (s.empty() ||
      !std::all_of(s.begin(), s.end(), [](unsigned char c) { return std::isdigit(c); }))
    return false;
  errno = 0;
  const unsigned long long v = std::strtoull(s.c_str(), nullptr, 10);
  if (errno == ERANGE || v > std::numeric_limits<std::size_t>::max() / 2) return false;
  out = static_cast<std::size_t>(v);
  return true;
}

bool parseDouble(const std::string& s, double& out) {
  if (s.empty()) return false;
  char* end = nullptr;
  out = std::strtod(s.c_str(), &end);
  return end == s.c_str() + s.size() && std::isfinite(out);
}

// One value of a display setting's field type from text.
void fromText(std::string& out, const std::string& text, const std::string&) {
  out = text;
}
void fromText(bool&, const std::string&, const std::string& name) {
  throw Error(name + " is a switch and takes no value");
}
void fromText(float& out, const std::string& text, const std::string& name) {
  if (!parseFloat(text, out) || !std::isfinite(out))
    throw Error(name + " must be a number, not '" + text + "'");
}
void fromText(std::size_t& out, const std::string& text, const std::string& name) {
  if (!parseCount(text, out))
    throw Error(name + " must be a whole number >= 0, not '" + text + "'");
}
void fromText(std::optional<std::size_t>& out, const std::string& text, const std::string& name) {
  fromText(out.emplace(), text, name);
}
void fromText(std::optional<double>& out, const std::string& text, const std::string& name) {
  if (!parseDouble(text, out.emplace()))
    throw Error(name + " must be a finite number, not '" + text + "'");
}
void fromText(std::optional<ValueRange>& out, const std::string& text, const std::string& name) {
  if (text == "auto")
    out.reset();
  else
    out = parseRange(text, name);
}
void fromText(std::optional<Eigen::Vector3f>& out, const std::string& text,
              const std::string& name) {
  out = parseColor(text, name);
}

void checkSetting(const DisplaySetting& row, const PictureSettings& values,
                  const std::string& name) {
  if (!row.problem) return;
  if (const std::string problem = row.problem(values); !problem.empty())
    throw Error(name + " " + problem);
}

}  // namespace

void setDisplayText(DisplayState& out, const DisplaySetting& row, const std::string& text,
                    const std::string& name) {
  PictureSettings values;
  std::visit([&](auto member) { fromText(values.*member, text, name); }, row.field);
  checkSetting(row, values, name);
  out.setFrom(row, values);
}

void setDisplayFlag(DisplayState& out, const DisplaySetting& row, bool value,
                    const std::string& name) {
  const auto* member = std::get_if<bool PictureSettings::*>(&row.field);
  if (!member) throw Error(name + " takes a value, not a switch");
  if (const auto before = out.get(*member); before && *before != value) {
    const std::string on = name.rfind("--no-", 0) == 0 ? "--" + name.substr(5) : name;
    throw Error(on + " and --no-" + on.substr(2) + " contradict each other");
  }
  out.set(*member, value);
}

std::string spelt(Spelling spelling, const std::string& key) {
  if (spelling == Spelling::Python) return key + "=";
  std::string flag = "--" + key;
  std::replace(flag.begin(), flag.end(), '_', '-');
  return flag;
}

void requireCamera(const std::string& camera) {
  if (camera != "kinect" && camera != "realsense")
    throw Error("--camera must be kinect or realsense (GraspNet-1Billion's cameras), not '" +
                camera + "'");
}

void checkOutputPath(const std::string& output, const std::vector<std::string>& inputs,
                     const std::string& extension) {
  namespace fs = std::filesystem;
  std::string ext = fs::path(output).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (ext != extension)
    throw Error(output, "the output must be a " + extension + " file (" +
                            (ext.empty() ? std::string("no extension") : "not " + ext) +
                            "): graspscope writes " + extension.substr(1) + " bytes");
  for (const std::string& in : inputs)
    if (!in.empty() && sameFile(output, in))
      throw Error(output, "is also an input (" + in + "): refusing to overwrite it");
}

bool sameFile(const std::string& a, const std::string& b) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (fs::exists(a, ec) && fs::exists(b, ec)) return fs::equivalent(a, b, ec);
  const auto normal = [](const std::string& p) {
    std::error_code e;
    fs::path n = fs::weakly_canonical(p, e);
    if (e || n.empty()) n = fs::absolute(p, e).lexically_normal();
    return n;
  };
  return normal(a) == normal(b);
}

ValueRange parseRange(const std::string& text, const std::string& option) {
  const auto colon = text.find(':');
  ValueRange r;
  if (colon == std::string::npos || !parseFloat(text.substr(0, colon), r.min) ||
      !parseFloat(text.substr(colon + 1), r.max) || !(r.min < r.max)) {
    throw Error(option + " expects MIN:MAX with MIN < MAX, got '" + text + "'");
  }
  return r;
}

Eigen::Vector3f parseColor(const std::string& text, const std::string& option) {
  if (text == "white") return {1, 1, 1};
  if (text == "black") return {0, 0, 0};
  if (text.size() == 7 && text[0] == '#') {
    const unsigned long v = std::strtoul(text.c_str() + 1, nullptr, 16);
    return Eigen::Vector3f(float((v >> 16) & 255), float((v >> 8) & 255), float(v & 255)) / 255.f;
  }
  Eigen::Vector3f c;
  std::size_t start = 0;
  for (int i = 0; i < 3; ++i) {
    const auto comma = text.find(',', start);
    const std::string part =
        text.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    float v = 0;
    if (!parseFloat(part, v) || v < 0 || v > 255 || (i < 2 && comma == std::string::npos))
      throw Error(option + " expects R,G,B (0-255), white, black or #rrggbb; got '" + text + "'");
    c[i] = v / 255.f;
    start = comma + 1;
  }
  return c;
}

ColormapId parseColormap(const std::string& name) {
  if (auto id = colormapFromName(name)) return *id;
  std::string names;
  for (auto n : colormapNames())
    names += (names.empty() ? "" : ", ") + std::string(n);
  throw Error("unknown colormap '" + name + "' (choices: " + names + ")");
}

io::InputOptions InputFlags::options() const {
  io::InputOptions o;
  o.labelPath = label;
  o.useWorkspaceMask = !noMask;
  o.dropNonFinite = dropNan;
  o.scene = scene;
  o.frame = frame;
  o.camera = camera;

  for (const auto& f : fields) {
    const auto eq = f.find('=');
    if (eq == std::string::npos || eq == 0 || eq + 1 == f.size())
      throw Error("--field expects NAME=FILE.npy, got '" + f + "'");
    o.fields.emplace_back(f.substr(0, eq), f.substr(eq + 1));
  }
  return o;
}

// "A:B" (half-open, like Python), "A" (one), or empty (all of `available`).
std::vector<int> parseSelection(const std::string& text, const std::vector<int>& available,
                                const char* option) {
  if (text.empty()) return available;
  const auto colon = text.find(':');
  int a = 0, b = 0;
  try {
    a = std::stoi(text.substr(0, colon));
    b = colon == std::string::npos ? a + 1 : std::stoi(text.substr(colon + 1));
  } catch (const std::exception&) {
    throw Error(std::string(option) + " expects A:B (B excluded) or A, got '" + text + "'");
  }
  if (a < 0 || b < 0)
    throw Error(std::string(option) + " " + text + ": ids start at 0 (no negative ids)");
  if (b <= a)
    throw Error(std::string(option) + " " + text + ": B must be greater than A (A:B is A..B-1, " +
                "like a Python range)");
  std::vector<int> out;
  for (int v : available)
    if (v >= a && v < b) out.push_back(v);
  if (out.empty()) throw Error(std::string(option) + " " + text + " selects nothing that exists");
  return out;
}

std::vector<std::pair<int, int>> datasetFrames(const std::string& root, const std::string& camera,
                                               const std::string& scenes, const std::string& frames,
                                               const std::string& shard) {
  if (!io::GraspNetLayout::looksLikeDataset(root))
    throw Error(root, "is not a dataset root (no scenes/ folder)");
  const io::GraspNetLayout layout(root);
  std::vector<std::pair<int, int>> items;
  for (int s : parseSelection(scenes, layout.scenes(), "--scenes")) {
    std::vector<int> all(static_cast<std::size_t>(layout.frameCount(s, camera)));
    for (std::size_t i = 0; i < all.size(); ++i)
      all[i] = static_cast<int>(i);
    if (all.empty()) throw Error(layout.cameraDir(s, camera), "has no frames");
    for (int f : parseSelection(frames, all, "--frames"))
      items.emplace_back(s, f);
  }
  return shard.empty() ? items : parseShard(shard).pick(items);
}

}  // namespace graspscope::app
