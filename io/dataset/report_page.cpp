// graspscope: io/dataset/report_page.cpp
#include "io/dataset/report_page.h"

#include <algorithm>

#include <map>
#include <set>

#include <cstdio>
#include <filesystem>

#include "engine/color/colormap.h"
#include "engine/eval/verdict_category.h"
#include "io/dataset/eval_run.h"
#include "io/dataset/report_decomposition.h"

namespace graspscope::io {
std::string htmlEscape(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '&':
        out += "&amp;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

namespace {

std::string escape(const std::string& s) {
  return htmlEscape(s);
}

std::string percent(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.2f", 100 * v);
  return b;
}

std::string apCells(double ap, double ap08, double ap04) {
  return "<td>" + percent(ap) + "</td><td>" + percent(ap08) + "</td><td>" + percent(ap04) + "</td>";
}

std::string hexColour(const Eigen::Vector3f& c) {
  const Rgb8 q = toRgb8(c);
  char b[16];
  std::snprintf(b, sizeof b, "#%02x%02x%02x", q.r, q.g, q.b);
  return b;
}

const char* kStyle =
    "body{font-family:sans-serif;margin:24px;background:#fafafa;color:#222}"
    "table{border-collapse:collapse;margin:8px 0 20px}td,th{border:1px solid #ccc;padding:4px "
    "8px;text-align:right}th{background:#eee}td.l,th.l{text-align:left}"
    ".frame{display:inline-block;vertical-align:top;margin:0 16px 20px 0;background:#fff;"
    "border:1px solid #ddd;padding:8px}.frame img{display:block;max-width:640px}"
    ".sw{display:inline-block;width:12px;height:12px;margin:0 4px 0 12px;vertical-align:middle}"
    ".bar{display:inline-flex;height:14px;background:#f0f0f0;vertical-align:middle}"
    ".bar span{display:block;height:14px}img.closeup{width:240px;display:block}";

}  // namespace

void attachWorstLostPositions(std::vector<ReportFrame>& frames, const std::string& verdictDir,
                              const std::string& camera, std::size_t topK, std::size_t count,
                              const std::string& reportDir) {
  for (ReportFrame& f : frames) {
    const std::string path = verdictPath(verdictDir, f.scene, camera, f.score.frame);
    std::error_code ec;
    if (!std::filesystem::exists(path, ec)) continue;
    f.worst = worstLostPositions(readVerdicts(path), topK, count);
    f.closeups.assign(f.worst.size(), "");
    if (reportDir.empty()) continue;
    for (std::size_t k = 0; k < f.worst.size(); ++k) {
      const std::string name = reportCloseupName(f.scene, camera, f.score.frame, f.worst[k].row);
      if (std::filesystem::exists(std::filesystem::path(reportDir) / name, ec))
        f.closeups[k] = name;
    }
  }
}

std::string reportCloseupName(int scene, const std::string& camera, int frame, std::size_t row) {
  char name[128];
  std::snprintf(name, sizeof name, "frames/scene_%04d_%s_%04d_row_%zu.png", scene, camera.c_str(),
                frame, row);
  return name;
}

namespace {

// "no force closure": the results key with spaces, for the page.
std::string causeText(LossCause cause) {
  std::string t = lossCauseName(cause);
  for (char& c : t)
    if (c == '_') c = ' ';
  return t;
}

}  // namespace

std::string servedViewerLink(const std::string& viewer, int scene, int frame,
                             const std::string& camera, long row) {
  if (viewer.empty()) return "";
  std::string link = viewer + "#scene=" + std::to_string(scene) +
                     "&frame=" + std::to_string(frame) + "&camera=" + camera;
  if (row >= 0) link += "&grasp=" + std::to_string(row);
  return link;
}

std::string servedViewerHelp(const std::string& viewer, const std::string& serveCommand) {
  if (viewer.empty()) return "";
  return "<p>The frame titles and grasp rows link to the viewer in a browser (<code>" +
         htmlEscape(viewer) + "</code>): on the machine with the dataset run <code>" +
         htmlEscape(serveCommand) +
         "</code> (S: the frame's scene; REPORT: this page's folder), reach it with <code>ssh -L "
         "8765:localhost:8765 "
         "HOST</code> and open the URL it prints once; then the links open their frame and "
         "grasp.</p>\n";
}

std::string reportFrameName(int scene, const std::string& camera, int frame) {
  char name[96];
  std::snprintf(name, sizeof name, "frames/scene_%04d_%s_%04d.png", scene, camera.c_str(), frame);
  return name;
}

namespace {

std::string pointCaption(const ReportPictures& p) {
  if (p.color == "rgb") return "the camera's colours (RGB)";
  if (p.color == "label") return "object labels (one colour per object)";
  if (p.color == "graspness") return "ground-truth graspness (" + p.colormap + ", 0 to 1)";
  if (p.color == "depth") return "depth (" + p.colormap + ", m)";
  if (p.color == "height") return "height above the table (" + p.colormap + ", m)";
  return p.color + " (" + p.colormap + ")";
}

/// "dex-net SDF" or "dex-net SDF (12 models), Embree rays (2 models)": how the run found the
/// contacts, from the scenes' own records.
std::string contactCaption(const EvalRun& run) {
  std::map<std::string, std::set<int>> models;
  for (const auto& s : run.scenes)
    for (const auto& [id, name] : s.contactModels)
      models[name].insert(id);
  if (models.empty()) return "no scene had objects to contact";
  std::string text;
  for (const auto& [name, ids] : models)
    text += (text.empty() ? "" : ", ") + name +
            (models.size() > 1 ? " (" + std::to_string(ids.size()) + " models)" : "");
  return text;
}

}  // namespace

std::string reportHtml(const EvalRun& run, const std::vector<ReportFrame>& frames,
                       const std::string& resultsFile, const ReportPictures& pictures) {
  std::string h =
      "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>graspscope "
      "report</title><style>";
  h += kStyle;
  h += "</style></head><body>\n<h1>GraspNet evaluation</h1>\n<p>dataset <code>" +
       escape(run.dataset) + "</code>, dump <code>" + escape(run.dump) + "</code>, camera " +
       escape(run.camera) + ", top-" + std::to_string(run.topK) +
       ". AP is the mean precision@k (k = 1..top) over friction 0.2&ndash;1.2 (GraspNet-1Billion "
       "semantics; contacts: " +
       escape(contactCaption(run)) + "). The same numbers: <a href=\"" + escape(resultsFile) +
       "\">" + escape(resultsFile) + "</a>.</p>\n";
  h += "<table><tr><th class=l></th><th>AP</th><th>AP0.8</th><th>AP0.4</th><th>scenes</th></tr>\n";
  h += "<tr><td class=l><b>all</b></td>" + apCells(run.ap, run.ap08, run.ap04) + "<td>" +
       std::to_string(run.scenes.size()) + "</td></tr>\n";
  for (const auto& s : run.splits)
    h += "<tr><td class=l>" + escape(s.name) + "</td>" + apCells(s.ap, s.ap08, s.ap04) + "<td>" +
         std::to_string(s.scenes.size()) + "</td></tr>\n";
  h += "</table>\n<table><tr><th class=l>scene</th><th>AP</th><th>AP0.8</th><th>AP0.4</th>"
       "<th>frames</th></tr>\n";
  for (const auto& s : run.scenes)
    h += "<tr><td class=l>" + std::to_string(s.scene) + "</td>" + apCells(s.ap, s.ap08, s.ap04) +
         "<td>" + std::to_string(s.frames.size()) + "</td></tr>\n";
  h += "</table>\n";
  if (run.decomposed) h += decompositionHtml(run);
  h += "<p>Grasp colours:";
  const Colormap& palette = colormap(ColormapId::Verdict);
  for (int c = 1; c < kVerdictCategoryCount; ++c) {
    if (c == static_cast<int>(VerdictCategory::RemovedByNms)) break;  // not drawn: evaluated only
    h += "<span class=sw style=\"background:" + hexColour(palette.category(c)) + "\"></span>" +
         escape(verdictCategoryName(static_cast<VerdictCategory>(c)));
  }
  h += ". Grippers: the dump's grasps that the verdict filter <code>" + escape(pictures.show) +
       "</code> selects. Points: " + escape(pointCaption(pictures)) + ".</p>\n<h2>Frames</h2>\n" +
       servedViewerHelp(
           pictures.viewer,
           "graspscope serve " + run.dataset + " --scene S --camera " + run.camera + " --grasps " +
               run.dump +
               (pictures.verdicts.empty() ? "" : " --verdicts REPORT/" + pictures.verdicts));
  const std::string& viewer = pictures.viewer;
  for (const ReportFrame& f : frames) {
    const FrameScore& s = f.score;
    char title[96];
    std::snprintf(title, sizeof title, "scene %d, frame %d", f.scene, s.frame);
    const std::string link = servedViewerLink(viewer, f.scene, s.frame, run.camera);
    h += "<div class=frame><b>" +
         (link.empty() ? std::string(title)
                       : "<a href=\"" + escape(link) + "\">" + std::string(title) + "</a>") +
         "</b>";
    if (!f.image.empty()) h += "<img src=\"" + escape(f.image) + "\" alt=\"" + title + "\">";
    h += "<table><tr><th>AP</th><th>AP0.8</th><th>AP0.4</th><th>input</th><th>NMS</th>"
         "<th>cap</th><th>evaluated</th></tr><tr>" +
         apCells(s.ap, s.ap08, s.ap04) + "<td>" + std::to_string(s.input) + "</td><td>" +
         std::to_string(s.afterNms) + "</td><td>" + std::to_string(s.afterCap) + "</td><td>" +
         std::to_string(s.evaluated) + "</td></tr></table>";
    h += "<table><tr>";
    for (int k = 0; k < 5; ++k)
      h += "<th>" + std::string(evalOutcomeName(static_cast<EvalOutcome>(k))) + "</th>";
    h += "</tr><tr>";
    for (int k = 0; k < 5; ++k)
      h += "<td>" + std::to_string(s.outcomes[static_cast<std::size_t>(k)]) + "</td>";
    h += "</tr></table>";
    if (run.decomposed) h += frameDecompositionHtml(s);
    if (!f.worst.empty()) {
      // The grasps to look at first, by their row in the dump (the window's grasp list shows it).
      const bool pictures = std::any_of(f.closeups.begin(), f.closeups.end(),
                                        [](const std::string& c) { return !c.empty(); });
      h += "<table><tr><th>rank</th><th>row</th><th>model</th><th class=l>lost to</th>"
           "<th>AP lost</th><th>closes at &mu;</th>" +
           std::string(pictures
                           ? "<th class=l>why (graspscope explain): the evaluator's boxes (green "
                             "left finger, pink right "
                             "finger, cyan palm), the points that hit them as balls, blue points "
                             "between the fingers, contacts yellow, friction cones green where "
                             "they close, red where no &mu; does</th>"
                           : "") +
           "</tr>";
      for (std::size_t k = 0; k < f.worst.size(); ++k) {
        const LostPosition& p = f.worst[k];
        const std::string closeup = k < f.closeups.size() ? f.closeups[k] : "";
        char closes[16] = "never";
        if (p.closesAt > 0) std::snprintf(closes, sizeof closes, "%.1f", p.closesAt);
        char lost[16];
        std::snprintf(lost, sizeof lost, "%.2f", 100 * p.lost);
        const std::string rowLink =
            servedViewerLink(viewer, f.scene, s.frame, run.camera, static_cast<long>(p.row));
        const std::string rowText = rowLink.empty() ? std::to_string(p.row)
                                                    : "<a href=\"" + escape(rowLink) + "\">" +
                                                          std::to_string(p.row) + "</a>";
        h += "<tr><td>" + std::to_string(p.rank + 1) + "</td><td>" + rowText + "</td><td>" +
             std::to_string(p.modelId) + "</td><td class=l>" + causeText(p.cause) + "</td><td>" +
             lost + "</td><td>" + closes + "</td>" +
             (pictures ? "<td class=l>" +
                             (closeup.empty()
                                  ? std::string()
                                  : "<a href=\"" + escape(closeup) +
                                        "\"><img class=closeup src=\"" + escape(closeup) +
                                        "\" alt=\"row " + std::to_string(p.row) + "\"></a>") +
                             "</td>"
                       : "") +
             "</tr>";
      }
      h += "</table>";
    }
    if (!s.warning.empty()) h += "<p><b>warning:</b> " + escape(s.warning) + "</p>";
    h += "</div>\n";
  }
  h += "</body></html>\n";
  return h;
}

}  // namespace graspscope::io
