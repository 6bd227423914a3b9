// graspscope: io/dataset/compare_report.cpp
#include "io/dataset/compare_report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "engine/color/colormap.h"
#include "engine/eval/verdict_category.h"
#include "io/dataset/report_page.h"

namespace graspscope::io {
namespace {

constexpr double kDegrees = 180.0 / 3.14159265358979323846;

std::string hex(const Eigen::Vector3f& c) {
  const Rgb8 q = toRgb8(c);
  char b[16];
  std::snprintf(b, sizeof b, "#%02x%02x%02x", q.r, q.g, q.b);
  return b;
}

std::string num(double v, const char* f = "%+.2f") {
  char b[32];
  std::snprintf(b, sizeof b, f, v);
  return b;
}

const char* kCauseNames[kLossCauseCount] = {"collision", "empty", "no contact", "no force closure",
                                            "unfilled ranks"};

std::string causeColour(std::size_t k) {
  const Colormap& p = colormap(ColormapId::Verdict);
  const VerdictCategory v[] = {VerdictCategory::Collision, VerdictCategory::Empty,
                               VerdictCategory::NoContact, VerdictCategory::NoForceClosure};
  return k < 4 ? hex(p.category(static_cast<int>(v[k]))) : "#b0b0b0";
}

std::string scoreCells(const ComparedScore& s) {
  std::string h = "<td>" + num(100 * s.apA, "%.2f") + "</td><td>" + num(100 * s.apB, "%.2f") +
                  "</td><td><b>" + num(100 * s.delta) + "</b></td>";
  for (double d : s.deltaLost)
    h += "<td>" + num(100 * d) + "</td>";
  return h;
}

// ΔAP by cause as a diverging bar: B's extra losses to the left (they cost AP), B's savings to
// the right; `scale` AP points span the half-width.
std::string divergingBar(const ComparedScore& s, double scale, int half = 160) {
  std::string left, right;
  for (std::size_t k = 0; k < kLossCauseCount; ++k) {
    const double d = 100 * s.deltaLost[k];
    if (!(std::abs(d) > 0)) continue;
    const int w = static_cast<int>(std::lround(half * std::min(1.0, std::abs(d) / scale)));
    const std::string seg = "<span style=\"width:" + std::to_string(w) +
                            "px;background:" + causeColour(k) + "\" title=\"" + kCauseNames[k] +
                            " " + num(-d) + "\"></span>";
    (d > 0 ? left : right) += seg;
  }
  return "<span class=dv><span class=neg style=\"width:" + std::to_string(half) + "px\">" + left +
         "</span><span class=pos style=\"width:" + std::to_string(half) + "px\">" + right +
         "</span></span>";
}

std::string scoreTable(const char* first, const std::vector<ComparedScore>& rows,
                       const std::vector<std::string>& names, double scale) {
  std::string h = std::string("<table><tr><th class=l>") + first +
                  "</th><th>AP A</th><th>AP B</th><th>&Delta;AP</th>";
  for (const char* c : kCauseNames)
    h += std::string("<th>more lost to ") + c + "</th>";
  h += "<th class=l>&Delta;AP by cause (left: B lost more, right: B lost less)</th></tr>\n";
  for (std::size_t i = 0; i < rows.size(); ++i)
    h += "<tr><td class=l>" + htmlEscape(names[i]) + "</td>" + scoreCells(rows[i]) +
         "<td class=l>" + divergingBar(rows[i], scale) + "</td></tr>\n";
  return h + "</table>\n";
}

double scaleOf(const std::vector<ComparedScore>& rows) {
  double m = 0.01;
  for (const ComparedScore& s : rows)
    for (double d : s.deltaLost)
      m = std::max(m, 100 * std::abs(d));
  return m;
}

std::string transitionTable(const GraspTransitions& t) {
  std::string h = "<table><tr><th class=l>A &darr; &nbsp; B &rarr;</th>";
  for (std::size_t u = 0; u < kGraspStateCount; ++u)
    h += std::string("<th>") + graspStateName(static_cast<GraspState>(u)) + "</th>";
  h += "<th>only in A</th></tr>\n";
  std::size_t top = 1;
  for (const auto& row : t.matched)
    for (std::size_t n : row)
      top = std::max(top, n);
  // Each cell tinted in the colour of its change (kept, fixed, broken, failing), deeper with
  // its count.
  const Colormap& palette = colormap(ColormapId::Transition);
  const auto cell = [&](std::size_t n, std::size_t s, std::size_t u) {
    const bool okA = s == 0, okB = u == 0;
    const GraspChange c = okA ? (okB ? GraspChange::Kept : GraspChange::Broken)
                              : (okB ? GraspChange::Fixed : GraspChange::Failing);
    const Rgb8 q = toRgb8(palette.category(static_cast<int>(c)));
    const double a = std::sqrt(static_cast<double>(n) / static_cast<double>(top));
    char style[96];
    std::snprintf(style, sizeof style, " style=\"background:rgba(%d,%d,%d,%.2f)\"", q.r, q.g, q.b,
                  0.10 + 0.55 * a);
    return "<td" + std::string(n ? style : "") + ">" + std::to_string(n) + "</td>";
  };
  for (std::size_t s = 0; s < kGraspStateCount; ++s) {
    h += std::string("<tr><th class=l>") + graspStateName(static_cast<GraspState>(s)) + "</th>";
    for (std::size_t u = 0; u < kGraspStateCount; ++u)
      h += cell(t.matched[s][u], s, u);
    h += "<td>" + std::to_string(t.gone[s]) + "</td></tr>\n";
  }
  h += "<tr><th class=l>only in B</th>";
  for (std::size_t u = 0; u < kGraspStateCount; ++u)
    h += "<td>" + std::to_string(t.added[u]) + "</td>";
  return h + "<td></td></tr></table>\n";
}

std::string legend() {
  const Colormap& p = colormap(ColormapId::Transition);
  std::string h = "<p>";
  for (int c = 1; c <= 6; ++c)
    h += "<span class=sw style=\"background:" + hex(p.category(c)) + "\"></span>" +
         htmlEscape(graspChangeName(static_cast<GraspChange>(c)));
  return h + "</p>\n";
}

// The matched pairs, then (folded) the grasps of one run only.
std::string pairTable(const FrameGraspMatch& m) {
  const Colormap& p = colormap(ColormapId::Transition);
  const std::string head =
      "<table class=pairs><tr><th>rank A</th><th>rank B</th><th>object</th><th class=l>A</th>"
      "<th class=l>B</th><th class=l>what happened</th><th>apart (mm)</th><th>turned "
      "(&deg;)</th></tr>\n";
  std::string h = head;
  bool folded = false;
  for (const GraspPair& pr : m.pairs) {
    if (!folded && (pr.a < 0 || pr.b < 0)) {
      folded = true;
      h += "</table>\n<details><summary>the grasps of one run only</summary>\n" + head;
    }
    const RankedGrasp* a = pr.a >= 0 ? &m.a[static_cast<std::size_t>(pr.a)] : nullptr;
    const RankedGrasp* b = pr.b >= 0 ? &m.b[static_cast<std::size_t>(pr.b)] : nullptr;
    const GraspChange c = graspChange(m.a, m.b, pr);
    const auto state = [](const RankedGrasp* g) {
      if (!g) return std::string("&mdash;");
      std::string s = graspStateName(g->state);
      if (g->state == GraspState::Success) s += num(g->mu, " (&mu; %.1f)");
      return s;
    };
    h += "<tr><td>" + (a ? std::to_string(a->rank + 1) : "") + "</td><td>" +
         (b ? std::to_string(b->rank + 1) : "") + "</td><td>" +
         std::to_string((a ? a : b)->modelId) + "</td><td class=l>" + state(a) +
         "</td><td class=l>" + state(b) + "</td><td class=l><span class=sw style=\"background:" +
         hex(p.category(static_cast<int>(c))) + "\"></span>" + htmlEscape(graspChangeName(c)) +
         "</td><td>" +
         (a && b ? num(1000 * graspTranslationDistance(a->grasp, b->grasp), "%.1f") : "") +
         "</td><td>" +
         (a && b ? num(kDegrees * graspRotationDistance(a->grasp, b->grasp), "%.1f") : "") +
         "</td></tr>\n";
  }
  return h + "</table>\n" + (folded ? "</details>\n" : "");
}

const char* kStyle =
    "body{font-family:sans-serif;margin:24px;background:#fafafa;color:#222}"
    "table{border-collapse:collapse;margin:8px 0 20px}td,th{border:1px solid #ccc;padding:3px "
    "7px;text-align:right}th{background:#eee}td.l,th.l{text-align:left}"
    ".sw{display:inline-block;width:12px;height:12px;margin:0 4px 0 10px;vertical-align:middle}"
    ".dv{display:inline-flex;vertical-align:middle}.dv .neg{display:inline-flex;"
    "justify-content:flex-end;border-right:1px solid #444}.dv .pos{display:inline-flex}"
    ".dv span span{display:block;height:13px}.pair{display:flex;gap:8px}"
    ".pair figure{margin:0}.pair img{display:block;max-width:560px}"
    ".frame{background:#fff;border:1px solid #ddd;padding:10px;margin:0 0 22px}"
    "table.pairs{font-size:13px}";

}  // namespace

std::string compareReportHtml(const RunComparison& c, const std::vector<CompareReportFrame>& frames,
                              const std::string& jsonFile, const std::string& viewer) {
  const PairedStatistics& st = c.statistics;
  std::string h =
      "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>graspscope compare</title>"
      "<style>";
  h += kStyle;
  h += "</style></head><body>\n<h1>What changed: A &rarr; B</h1>\n<p>A: dump <code>" +
       htmlEscape(c.dumpA) + "</code><br>B: dump <code>" + htmlEscape(c.dumpB) +
       "</code><br>dataset <code>" + htmlEscape(c.dataset) + "</code>, camera " +
       htmlEscape(c.camera) + ", top-" + std::to_string(c.topK) +
       ". AP in %, &Delta; = B &minus; A; &ldquo;more lost to&rdquo; a cause is B's loss to it "
       "minus A's, so &Delta;AP = &minus;&Sigma; of them. All numbers: <a href=\"" +
       htmlEscape(jsonFile) + "\">" + htmlEscape(jsonFile) + "</a>.</p>\n";
  char stats[512];
  std::snprintf(stats, sizeof stats,
                "<p>Over %zu scenes: mean &Delta;AP %+.2f, paired bootstrap 95%% interval "
                "<b>[%+.2f, %+.2f]</b> (%zu resamples, seed %llu); B better in %zu scenes, worse "
                "in %zu, tied in %zu; exact sign test p = %.4g.</p>\n",
                st.pairs, 100 * st.meanDelta, 100 * st.ci95Low, 100 * st.ci95High, st.resamples,
                static_cast<unsigned long long>(st.seed), st.better, st.worse, st.ties,
                st.signTestP);
  h += stats;
  std::vector<ComparedScore> top = c.splits;
  std::vector<std::string> names;
  for (const ComparedScore& s : c.splits)
    names.push_back(s.name);
  top.push_back(c.overall);
  names.push_back("all");
  const double scale = std::max({scaleOf(top), scaleOf(c.scenes), scaleOf(c.objects)});
  h += "<h2>Splits</h2>\n" + scoreTable("", top, names, scale);
  names.clear();
  for (const ComparedScore& s : c.scenes)
    names.push_back("scene " + std::to_string(s.scene));
  h += "<h2>Scenes</h2>\n" + scoreTable("scene", c.scenes, names, scale);
  names.clear();
  for (const ComparedScore& s : c.objects)
    names.push_back("model " + std::to_string(s.model));
  h += "<h2>Objects</h2>\n<p>The AP each object's grasps earned in each run (their positions' "
       "share; the objects add up to the run's AP) and what they lost.</p>\n" +
       scoreTable("object", c.objects, names, scale);
  h += "<h2>Grasp by grasp</h2>\n";
  if (!c.grasps.available) {
    h += "<p>Not compared: " + htmlEscape(c.grasps.missing) + "</p>\n";
  } else {
    const GraspTransitions& t = c.grasps.overall;
    h += "<p>A's and B's ranked grasps of each frame matched: the same object, closer than 3 cm "
         "and 30&deg; (the NMS thresholds), one to one, A's in rank order each taking the "
         "nearest. " +
         std::to_string(t.matchedCount()) + " matched, " + std::to_string(t.changedCount()) +
         " of them changed; " + std::to_string(t.goneCount()) + " only in A, " +
         std::to_string(t.addedCount()) + " only in B.</p>\n" + transitionTable(t);
  }
  h += "<h2>The frames that changed most</h2>\n" + legend() +
       servedViewerHelp(viewer, "graspscope serve " + c.dataset + " --scene S --camera " +
                                    c.camera + " --grasps " + c.dumpA + " --compare " + c.dumpB);
  for (const CompareReportFrame& f : frames) {
    const std::string title =
        "scene " + std::to_string(f.score.scene) + ", frame " + std::to_string(f.score.frame);
    const std::string link = servedViewerLink(viewer, f.score.scene, f.score.frame, c.camera);
    h += "<div class=frame><h3>" +
         (link.empty() ? title : "<a href=\"" + htmlEscape(link) + "\">" + title + "</a>") +
         ": AP " + num(100 * f.score.apA, "%.2f") + " &rarr; " + num(100 * f.score.apB, "%.2f") +
         " (" + num(100 * f.score.delta) + ")</h3>\n";
    h += "<div class=pair><figure><img src=\"" + htmlEscape(f.pictureA) +
         "\" alt=\"run A\"><figcaption>A</figcaption></figure><figure><img src=\"" +
         htmlEscape(f.pictureB) + "\" alt=\"run B\"><figcaption>B</figcaption></figure></div>\n";
    h += "<p>" + std::to_string(f.match.counts.matchedCount()) + " matched (" +
         std::to_string(f.match.counts.changedCount()) + " changed), " +
         std::to_string(f.match.counts.goneCount()) + " only in A, " +
         std::to_string(f.match.counts.addedCount()) + " only in B.</p>\n" + pairTable(f.match) +
         "</div>\n";
  }
  return h + "</body></html>\n";
}

}  // namespace graspscope::io
