// graspscope: app/cli/picture_flags_cli.cpp — the flags that fill a picture request
// (PictureFlags, GraspFlags, CollisionFlags, LandscapeFlags of app/session/): render and view.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <cctype>
#include <type_traits>

#include "app/cli/cli_support.h"
#include "app/session/grasp_flags.h"
#include "app/session/landscape_picture.h"
#include "app/session/picture_flags.h"
#include "app/session/request_parsing.h"

namespace graspscope::app {

namespace {

// The display settings' table as flags: each row is --key ('-' for '_'); a bool that is on by
// default is turned off by --no-key.
void addDisplayOptions(CLI::App& verb, DisplayState& display) {
  const PictureSettings defaults;
  for (const DisplaySetting& row : displaySettings()) {
    if (!row.option) continue;
    std::string flag = std::string("--") + row.key;
    std::replace(flag.begin(), flag.end(), '_', '-');
    if (const auto* member = std::get_if<bool PictureSettings::*>(&row.field)) {
      const bool onByDefault = defaults.**member;
      if (!onByDefault)
        verb.add_flag_function(
            flag,
            [&display, &row, flag](std::int64_t n) { setDisplayFlag(display, row, n > 0, flag); },
            row.help);
      if (onByDefault || row.negatable) {
        const std::string off = "--no-" + flag.substr(2);
        std::string help = row.help;
        help[0] = static_cast<char>(std::tolower(static_cast<unsigned char>(help[0])));
        verb.add_flag_function(
            off,
            [&display, &row, off](std::int64_t n) { setDisplayFlag(display, row, n <= 0, off); },
            "Turn off: " + help + (onByDefault ? " (on by default)" : ""));
      }
      continue;
    }
    verb.add_option_function<std::string>(
            flag,
            [&display, &row, flag](const std::string& t) { setDisplayText(display, row, t, flag); },
            row.help)
        ->type_name(std::visit(
            [](auto member) -> std::string {
              using T = std::decay_t<decltype(PictureSettings{}.*member)>;
              if constexpr (std::is_same_v<T, std::optional<ValueRange>>) return "MIN:MAX";
              if constexpr (std::is_same_v<T, std::optional<Eigen::Vector3f>>) return "COLOUR";
              if constexpr (std::is_same_v<T, std::size_t> ||
                            std::is_same_v<T, std::optional<std::size_t>>)
                return "COUNT";
              if constexpr (std::is_same_v<T, float> || std::is_same_v<T, std::optional<double>>)
                return "NUMBER";
              return "TEXT";
            },
            row.field))
        ->default_str(std::visit(
            [&defaults](auto member) -> std::string {
              const auto& v = defaults.*member;
              using T = std::decay_t<decltype(v)>;
              if constexpr (std::is_same_v<T, std::size_t>) return std::to_string(v);
              if constexpr (std::is_same_v<T, std::string>) return v;
              return "";
            },
            row.field));
  }
}

}  // namespace

void PictureFlags::add(CLI::App& verb) {
  addDisplayOptions(verb, display);
  verb.add_option("--bundle", bundle,
                  "GSNet prediction bundle (.npz of end_points) shown with the input");
  verb.add_option("--batch", batch, "Sample of a bundle with a batch dimension")
      ->capture_default_str()
      ->check(nonNegativeInteger());
  verb.add_option("--model", model,
                  "Predict with GSNet (weights from graspscope train or a graspness_implementation "
                  "checkpoint .tar; 'default' = the shipped assets/models/gsnet_small.pt) and "
                  "show the prediction like a --bundle");
  verb.add_option(
      "--annotations", annotations,
      "Annotation sidecar JSON (default: beside the input; a dataset frame's in its scene folder)");
  grasps.add(verb);
}

void CollisionFlags::add(CLI::App& verb) {
  verb.add_option("--voxel", voxel, "Collision check: voxel size of the down-sampled scene (m)")
      ->capture_default_str()
      ->check(positiveNumber());
  verb.add_option("--approach", approach, "Collision check: approach corridor behind the palm (m)")
      ->capture_default_str()
      ->check(nonNegativeNumber());
  verb.add_option("--threshold", threshold,
                  "Collision check: collide when scene voxels / gripper volume exceeds this")
      ->capture_default_str()
      ->check(nonNegativeNumber());
  verb.add_option(
          "--empty-threshold", emptyThreshold,
          "Collision check: empty when voxels between the fingers / their volume is below this")
      ->capture_default_str()
      ->check(nonNegativeNumber());
}

void GraspFlags::add(CLI::App& verb) {
  verb.add_option("--grasps", path,
                  "GraspGroup .npy (N x 17, float32 or float64) drawn over the cloud");
  verb.add_flag("--allow-far-grasps", allowFar,
                "Draw grasps whose centres lie away from the cloud (refused by default: a file "
                "of another scene or frame), with a warning");
  verb.add_option("--verdicts", verdicts,
                  "Verdicts of these grasps written by graspscope eval "
                  "(verdicts/scene_XXXX/<camera>/NNNN.npy): colours grasps by verdict");
  verb.add_option("--compare", compare,
                  "A second run's dump (folder or this frame's .npy) compared with --grasps grasp "
                  "by grasp: each run's top-50 drawn in the colour of what happened to it "
                  "(--grasp-color transition, --compare-run a|b|both); verdicts either run "
                  "lacks are evaluated on the dataset frame's models");
  verb.add_option("--compare-verdicts", compareVerdicts,
                  "The verdicts of --compare written by graspscope eval (else evaluated here)");
  verb.add_option("--gripper", gripperPath,
                  "Gripper dimensions JSON (default: assets/grippers/graspnet.json)");
  collide.add(verb);
}

void LandscapeFlags::add(CLI::App& verb) {
  verb.add_option(
      "--landscape", at,
      "Draw the 300-view graspness landscape of a dataset point: POINT_INDEX (into the drawn "
      "cloud) or x,y,z (camera frame, m)");
  verb.add_option("--landscape-json", json,
                  "Also write the landscape (views, graspness, 12x4 tables) as JSON");
  verb.add_option("--landscape-closeup", closeup,
                  "Close-up PNG of the sphere alone (default: OUT_closeup.png)");
  verb.add_option("--landscape-radius", radius, "Sphere radius (m)")
      ->capture_default_str()
      ->check(positiveNumber());
}

}  // namespace graspscope::app
