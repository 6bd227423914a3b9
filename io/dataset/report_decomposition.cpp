// graspscope: io/dataset/report_decomposition.cpp
#include "io/dataset/report_decomposition.h"

#include <array>
#include <cstdio>

#include "engine/color/colormap.h"
#include "engine/eval/verdict_category.h"
#include "io/dataset/report_page.h"

namespace graspscope::io {
namespace {

std::string hex(const Eigen::Vector3f& c) {
  const Rgb8 q = toRgb8(c);
  char b[16];
  std::snprintf(b, sizeof b, "#%02x%02x%02x", q.r, q.g, q.b);
  return b;
}

std::string pct(double v, int digits = 1) {
  char b[32];
  std::snprintf(b, sizeof b, "%.*f", digits, 100 * v);
  return b;
}

double meanOf(const std::array<double, 6>& v) {
  double s = 0;
  for (double x : v)
    s += x;
  return s / 6;
}

// The parts of a bar, averaged over μ (frame AP is the mean over μ): earned, then each cause.
struct Part {
  const char* name;
  std::string colour;
  double value;
};

std::vector<Part> parts(const ApShare& s) {
  const Colormap& p = colormap(ColormapId::Verdict);
  const auto c = [&](VerdictCategory v) { return hex(p.category(static_cast<int>(v))); };
  return {{"earned", c(VerdictCategory::SuccessLowFriction), meanOf(s.earned)},
          {"collision", c(VerdictCategory::Collision), meanOf(s.lost[0])},
          {"empty", c(VerdictCategory::Empty), meanOf(s.lost[1])},
          {"no contact", c(VerdictCategory::NoContact), meanOf(s.lost[2])},
          {"no force closure", c(VerdictCategory::NoForceClosure), meanOf(s.lost[3])},
          {"unfilled ranks", "#c8c8c8", meanOf(s.lost[4])}};
}

// A stacked bar of `width` px whose full length is `scale` (1 for a frame's whole AP).
std::string bar(const ApShare& s, double scale = 1, int width = 360) {
  std::string h = "<span class=bar style=\"width:" + std::to_string(width) + "px\">";
  for (const Part& p : parts(s)) {
    if (!(p.value > 0)) continue;
    char w[32];
    std::snprintf(w, sizeof w, "%.3f", 100 * p.value / scale);
    h += "<span style=\"width:" + std::string(w) + "%;background:" + p.colour + "\" title=\"" +
         p.name + " " + pct(p.value, 2) + "\"></span>";
  }
  return h + "</span>";
}

std::string cells(const ApShare& s) {
  std::string h;
  for (const Part& p : parts(s))
    h += "<td>" + pct(p.value, 2) + "</td>";
  return h;
}

std::string header(const char* first) {
  std::string h = std::string("<tr><th class=l>") + first + "</th><th class=l></th>";
  for (const Part& p : parts(ApShare{}))
    h += std::string("<th>") + p.name + "</th>";
  return h + "</tr>\n";
}

// An inline SVG plot of lines over x (0..n-1), y in [0, 1].
std::string plot(const std::vector<std::pair<std::string, std::vector<double>>>& lines,
                 const std::vector<std::string>& xLabels, const std::string& xTitle,
                 const std::string& yTitle) {
  const int w = 420, h = 220, l = 44, r = 110, t = 12, b = 34;
  const double pw = w - l - r, ph = h - t - b;
  const std::size_t n = xLabels.size();
  const auto x = [&](std::size_t i) { return l + (n > 1 ? pw * double(i) / double(n - 1) : 0); };
  const auto y = [&](double v) { return t + ph * (1 - v); };
  char buf[256];
  std::string s = "<svg width=" + std::to_string(w) + " height=" + std::to_string(h) +
                  " font-size=11 font-family=sans-serif>";
  for (int k = 0; k <= 4; ++k) {
    std::snprintf(buf, sizeof buf,
                  "<line x1=%d y1=%.1f x2=%.1f y2=%.1f stroke=#ddd /><text x=%d y=%.1f "
                  "text-anchor=end>%d</text>",
                  l, y(k / 4.0), l + pw, y(k / 4.0), l - 4, y(k / 4.0) + 4, 25 * k);
    s += buf;
  }
  const std::size_t step = n > 10 ? n / 5 : 1;
  for (std::size_t i = 0; i < n; i += step) {
    std::snprintf(buf, sizeof buf, "<text x=%.1f y=%.1f text-anchor=middle>", x(i), t + ph + 14);
    s += buf + xLabels[i] + "</text>";
  }
  std::snprintf(buf, sizeof buf, "<text x=%.1f y=%d text-anchor=middle>", l + pw / 2, h - 4);
  s += buf + xTitle + "</text>";
  std::snprintf(buf, sizeof buf,
                "<text transform=\"translate(12,%.1f) rotate(-90)\" text-anchor=middle>",
                t + ph / 2);
  s += buf + yTitle + "</text>";
  const std::array<const char*, 6> colours = {"#1f77b4", "#ff7f0e", "#2ca02c",
                                              "#d62728", "#9467bd", "#8c564b"};
  for (std::size_t k = 0; k < lines.size(); ++k) {
    std::string pts;
    for (std::size_t i = 0; i < lines[k].second.size(); ++i) {
      std::snprintf(buf, sizeof buf, "%.1f,%.1f ", x(i), y(lines[k].second[i]));
      pts += buf;
    }
    const char* c = colours[k % colours.size()];
    s += std::string("<polyline fill=none stroke-width=2 stroke=") + c + " points=\"" + pts +
         "\" />";
    std::snprintf(buf, sizeof buf, "<text x=%.1f y=%.1f fill=%s>", l + pw + 8,
                  t + 14.0 * double(k + 1), c);
    s += buf + lines[k].first + "</text>";
  }
  return s + "</svg>";
}

}  // namespace

std::string frameDecompositionHtml(const FrameScore& frame) {
  return "<p>where its AP went: " + bar(frame.shares, 1, 300) + "</p>";
}

std::string decompositionHtml(const EvalRun& run) {
  std::string h =
      "<h2>Where the AP went</h2>\n<p>GraspNet's AP at a friction &mu; is a weighted sum over the "
      "top-" +
      std::to_string(run.topK) +
      " ranked positions (position i weighs (1/K)&middot;&Sigma;<sub>k&ge;i</sub> 1/k), so it "
      "splits exactly into what the successful positions <b>earned</b> and what the others "
      "<b>lost</b>, each to one cause: collision with the scene, an empty gripper, a finger "
      "without contact, no force closure at that &mu;, or ranks left unfilled. Bars and numbers "
      "are means over the six frictions (earned = AP); colours are the grippers' in the "
      "pictures.</p>\n<p>";
  for (const Part& p : parts(ApShare{}))
    h += "<span class=sw style=\"background:" + p.colour + "\"></span>" + p.name;
  h += "</p>\n<table>" + header("") + "<tr><td class=l><b>all</b></td><td class=l>" +
       bar(run.shares) + "</td>" + cells(run.shares) + "</tr>\n";
  for (const SplitScore& s : run.splits)
    h += "<tr><td class=l>" + htmlEscape(s.name) + "</td><td class=l>" + bar(s.shares) + "</td>" +
         cells(s.shares) + "</tr>\n";
  h += "</table>\n<table>" + header("scene");
  for (const SceneScore& s : run.scenes)
    h += "<tr><td class=l>" + std::to_string(s.scene) + "</td><td class=l>" + bar(s.shares) +
         "</td>" + cells(s.shares) + "</tr>\n";
  h += "</table>\n";
  if (!run.objectShares.empty()) {
    // An object's bar is its share of the frames' AP: the positions its grasps took.
    double widest = 0;
    for (const auto& [model, s] : run.objectShares) {
      double t = 0;
      for (const Part& p : parts(s))
        t += p.value;
      widest = std::max(widest, t);
    }
    h += "<p>Per object: the share of the run's ranked positions its grasps took, and how they "
         "ended (the bar's length is that share, the longest object's filling the bar).</p>"
         "\n<table>" +
         header("model");
    for (const auto& [model, s] : run.objectShares)
      h += "<tr><td class=l>" + std::to_string(model) + "</td><td class=l>" +
           bar(s, widest > 0 ? widest : 1) + "</td>" + cells(s) + "</tr>\n";
    h += "</table>\n";
  }
  // AP against μ (earned per friction), and precision@k against k at three frictions.
  std::vector<std::string> mus;
  for (double m : kEvalFrictions) {
    char b[16];
    std::snprintf(b, sizeof b, "%.1f", m);
    mus.push_back(b);
  }
  std::vector<std::pair<std::string, std::vector<double>>> apLines = {
      {"all", std::vector<double>(run.shares.earned.begin(), run.shares.earned.end())}};
  for (const SplitScore& s : run.splits)
    apLines.push_back(
        {htmlEscape(s.name), std::vector<double>(s.shares.earned.begin(), s.shares.earned.end())});
  std::vector<std::string> ranks;
  for (std::size_t k = 1; k <= run.topK; ++k)
    ranks.push_back(std::to_string(k));
  std::vector<std::pair<std::string, std::vector<double>>> precision;
  for (std::size_t j : {1u, 3u, 5u}) {
    std::vector<double> line(run.topK, 0.0);
    std::size_t frames = 0;
    for (const SceneScore& s : run.scenes)
      for (const FrameScore& f : s.frames) {
        ++frames;
        for (std::size_t k = 0; k < run.topK && k < f.accuracy.size(); ++k)
          line[k] += f.accuracy[k][j];
      }
    for (double& v : line)
      v = frames ? v / double(frames) : 0;
    precision.push_back({"mu " + mus[j], line});
  }
  h += "<p>" + plot(apLines, mus, "friction mu", "AP (%)") + " " +
       plot(precision, ranks, "rank k", "precision@k (%)") + "</p>\n";
  return h;
}

}  // namespace graspscope::io
