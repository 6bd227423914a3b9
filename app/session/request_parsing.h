// graspscope: app/session/request_parsing.h — what a request's text fields mean (ranges,
// colours, selections, cameras) and the input a request loads, for every caller (CLI, Python).
// No CLI11 here: the flags that fill these live in app/cli/.
#pragma once

#include <set>
#include <string>
#include <utility>
#include <vector>

#include "engine/cloud/point_cloud.h"
#include "engine/color/colormap.h"
#include "engine/scene/picture_settings.h"
#include "io/dataset/input.h"

namespace CLI {
class App;  // InputFlags::add is defined in app/cli/
}

namespace graspscope::app {

/// The fields a caller gave, by key ("zoom", "scene": a CLI flag without "--" and with '_' for
/// '-', a Python keyword): fields of a request that are not listed keep their defaults or a view
/// state's values. The CLI lists what it parsed; Python lists the keywords it was called with.
using GivenFlags = std::set<std::string>;

/// How a caller spells a request's fields, so that an error names what the caller wrote.
enum class Spelling { Cli, Python };
/// Key "point_size" as the caller wrote it: "--point-size" (CLI) or "point_size=" (Python).
std::string spelt(Spelling spelling, const std::string& key);

/// Throws graspscope::Error "--camera must be kinect or realsense ..., not 'X'" for any other
/// camera: the check of the request functions that Python calls without CLI11.
void requireCamera(const std::string& camera);

/// "0:1" → {0, 1}; throws graspscope::Error for anything else.
ValueRange parseRange(const std::string& text, const std::string& option);

/// "R,G,B" (0–255), "white", "black" or "#rrggbb" → linear [0, 1] colour.
Eigen::Vector3f parseColor(const std::string& text, const std::string& option);

/// Sets display setting `row` of `out` from its text (a CLI flag's value, a Python keyword's
/// value as text): numbers, counts, MIN:MAX ranges ("auto": none), colours as parseColor reads
/// them. `name` is how the caller spelt it ("--point-size", "point_size="): errors name it.
/// Throws graspscope::Error for text the setting cannot take or a value it refuses.
void setDisplayText(DisplayState& out, const DisplaySetting& row, const std::string& text,
                    const std::string& name);
/// Sets a bool display setting (a CLI flag given, a Python True/False). Throws
/// graspscope::Error when `row` is no bool, or when the caller already set the other value.
void setDisplayFlag(DisplayState& out, const DisplaySetting& row, bool value,
                    const std::string& name);

/// The colormap called `name`; throws graspscope::Error listing the choices.
ColormapId parseColormap(const std::string& name);

/// "A:B" (half-open, like Python), "A" (one), or empty (all of `available`): the members of
/// `available` selected. Throws graspscope::Error naming `option` for bad text or an empty pick.
std::vector<int> parseSelection(const std::string& text, const std::vector<int>& available,
                                const char* option);

/// The frames (scene, frame) of `camera` that --scenes `scenes` and --frames `frames` select in a
/// dataset, in the unsharded order (scene by scene, frames ascending), or shard `shard`'s block
/// of them ("I/N", engine/core/shard.h; empty: all). Throws graspscope::Error for a bad
/// selection, a scene without frames or a bad --shard.
std::vector<std::pair<int, int>> datasetFrames(const std::string& root, const std::string& camera,
                                               const std::string& scenes, const std::string& frames,
                                               const std::string& shard);

/// The selection of a per-frame batch mode over a dataset (detect --dump, render --all-frames):
/// its outputs are one file per frame, so shards need no merge.
struct FrameBatchFlags {
  std::string scenes, frames, shard;
  bool resume = false;  ///< keep outputs that already exist
  bool any() const { return !scenes.empty() || !frames.empty() || !shard.empty(); }
};

/// Whether paths `a` and `b` name one file: compared by identity when both exist, else by
/// normalised absolute path (so a file about to be created is caught too).
bool sameFile(const std::string& a, const std::string& b);

/// Refuses an output file that would destroy an input or hold the wrong format: `output` the
/// same file as any of `inputs` (compared by identity when both exist, else by normalised
/// path), or a name that does not end in `extension` (".png", ".npy", ...; case-insensitive).
/// Throws graspscope::Error naming the output.
void checkOutputPath(const std::string& output, const std::vector<std::string>& inputs,
                     const std::string& extension);

/// The options every verb that loads an INPUT shares: --label, --no-mask, --drop-nan, --field.
struct InputFlags {
  std::string input;
  std::string label;
  bool noMask = false;
  bool dropNan = false;
  std::vector<std::string> fields;  ///< NAME=FILE.npy
  int scene = 0, frame = 0;
  std::string camera = "kinect";

  void add(CLI::App& verb);
  io::InputOptions options() const;
};

}  // namespace graspscope::app
