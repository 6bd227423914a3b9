// graspscope: io/dataset/run_comparison.cpp
#include "io/dataset/run_comparison.h"

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <set>

#include "engine/core/error.h"

namespace graspscope::io {
namespace {

double meanOf(const std::array<double, 6>& v) {
  double s = 0;
  for (double x : v)
    s += x;
  return s / 6;
}

ComparedScore compared(double apA, double apB, const ApShare& a, const ApShare& b) {
  ComparedScore c;
  c.apA = apA;
  c.apB = apB;
  c.delta = apB - apA;
  for (std::size_t k = 0; k < kLossCauseCount; ++k)
    c.deltaLost[k] = meanOf(b.lost[k]) - meanOf(a.lost[k]);
  return c;
}

std::set<std::pair<int, int>> frameSet(const EvalRun& r) {
  std::set<std::pair<int, int>> s;
  for (const SceneScore& sc : r.scenes)
    for (const FrameScore& f : sc.frames)
      s.insert({sc.scene, f.frame});
  return s;
}

std::string firstOf(const std::set<std::pair<int, int>>& s) {
  return "scene " + std::to_string(s.begin()->first) + " frame " +
         std::to_string(s.begin()->second);
}

void requireComparable(const EvalRun& a, const EvalRun& b, const std::string& nameA,
                       const std::string& nameB) {
  for (const auto& [run, name] : {std::pair{&a, &nameA}, std::pair{&b, &nameB}})
    if (!run->decomposed)
      throw Error(*name,
                  "has no AP decomposition (written by an older graspscope eval): "
                  "evaluate the dump again");
  const auto differ = [&](const std::string& what, const std::string& va, const std::string& vb) {
    throw Error("cannot compare " + nameA + " and " + nameB + ": " + what + " differ (" + va +
                " vs " + vb + ")");
  };
  if (a.dataset != b.dataset) differ("the datasets", a.dataset, b.dataset);
  if (a.camera != b.camera) differ("the cameras", a.camera, b.camera);
  if (a.topK != b.topK) differ("the top-K", std::to_string(a.topK), std::to_string(b.topK));
  const auto fa = frameSet(a), fb = frameSet(b);
  if (fa != fb) {
    std::set<std::pair<int, int>> onlyA, onlyB;
    for (const auto& f : fa)
      if (!fb.count(f)) onlyA.insert(f);
    for (const auto& f : fb)
      if (!fa.count(f)) onlyB.insert(f);
    differ("the frames evaluated",
           std::to_string(fa.size()) + " frames" +
               (onlyA.empty() ? ""
                              : ", " + std::to_string(onlyA.size()) +
                                    " only here (first: " + firstOf(onlyA) + ")"),
           std::to_string(fb.size()) + " frames" +
               (onlyB.empty() ? ""
                              : ", " + std::to_string(onlyB.size()) +
                                    " only here (first: " + firstOf(onlyB) + ")"));
  }
}

}  // namespace

RunComparison compareRuns(const EvalRun& a, const EvalRun& b, const std::string& nameA,
                          const std::string& nameB, std::size_t resamples, std::uint64_t seed) {
  requireComparable(a, b, nameA, nameB);
  RunComparison c;
  c.dataset = a.dataset;
  c.camera = a.camera;
  c.dumpA = a.dump;
  c.dumpB = b.dump;
  c.topK = a.topK;
  std::vector<double> sceneDeltas;
  for (std::size_t s = 0; s < a.scenes.size(); ++s) {
    const SceneScore& sa = a.scenes[s];
    const SceneScore* sb = nullptr;
    for (const SceneScore& x : b.scenes)
      if (x.scene == sa.scene) sb = &x;
    ComparedScore sc = compared(sa.ap, sb->ap, sa.shares, sb->shares);
    sc.scene = sa.scene;
    c.scenes.push_back(sc);
    sceneDeltas.push_back(sc.delta);
    for (const FrameScore& fa : sa.frames)
      for (const FrameScore& fb : sb->frames)
        if (fb.frame == fa.frame) {
          ComparedScore fc = compared(fa.ap, fb.ap, fa.shares, fb.shares);
          fc.scene = sa.scene;
          fc.frame = fa.frame;
          c.frames.push_back(fc);
        }
  }
  for (const SplitScore& pa : a.splits)
    for (const SplitScore& pb : b.splits)
      if (pa.name == pb.name) {
        ComparedScore pc = compared(pa.ap, pb.ap, pa.shares, pb.shares);
        pc.name = pa.name;
        c.splits.push_back(pc);
      }
  std::set<int> models;
  for (const auto* run : {&a, &b})
    for (const auto& [model, share] : run->objectShares)
      models.insert(model);
  for (int model : models) {
    const auto ia = a.objectShares.find(model), ib = b.objectShares.find(model);
    const ApShare none;
    const ApShare& sa = ia == a.objectShares.end() ? none : ia->second;
    const ApShare& sb = ib == b.objectShares.end() ? none : ib->second;
    ComparedScore oc = compared(meanOf(sa.earned), meanOf(sb.earned), sa, sb);
    oc.model = model;
    c.objects.push_back(oc);
  }
  c.overall = compared(a.ap, b.ap, a.shares, b.shares);
  c.statistics = pairedStatistics(sceneDeltas, resamples, seed);
  return c;
}

std::vector<ComparedScore> largestChanges(const std::vector<ComparedScore>& scores,
                                          std::size_t count) {
  std::vector<ComparedScore> out = scores;
  std::stable_sort(out.begin(), out.end(), [](const ComparedScore& x, const ComparedScore& y) {
    return std::abs(x.delta) > std::abs(y.delta);
  });
  if (out.size() > count) out.resize(count);
  return out;
}

namespace {
nlohmann::json transitionsJson(const GraspTransitions& t, bool all) {
  nlohmann::json j = {{"matched", t.matchedCount()},
                      {"changed", t.changedCount()},
                      {"gone", t.goneCount()},
                      {"new", t.addedCount()}};
  nlohmann::json m = nlohmann::json::object();
  for (std::size_t s = 0; s < kGraspStateCount; ++s) {
    const char* from = graspStateName(static_cast<GraspState>(s));
    for (std::size_t u = 0; u < kGraspStateCount; ++u)
      if (all || t.matched[s][u])
        m[transitionKey(from, graspStateName(static_cast<GraspState>(u)))] = t.matched[s][u];
    if (all || t.gone[s]) m[transitionKey(from, "gone")] = t.gone[s];
    if (all || t.added[s]) m[transitionKey("new", from)] = t.added[s];
  }
  j["transitions"] = m;
  return j;
}
}  // namespace

std::string runComparisonJson(const RunComparison& c) {
  using nlohmann::json;
  const auto score = [](const ComparedScore& s) {
    json j = {{"ap_a", 100 * s.apA}, {"ap_b", 100 * s.apB}, {"delta", 100 * s.delta}};
    json causes = json::object();
    for (std::size_t k = 0; k < kLossCauseCount; ++k)
      causes[lossCauseName(static_cast<LossCause>(k))] = 100 * s.deltaLost[k];
    j["delta_by_cause"] = causes;
    if (s.scene >= 0) j["scene"] = s.scene;
    if (s.frame >= 0) j["frame"] = s.frame;
    if (!s.name.empty()) j["name"] = s.name;
    if (s.model >= 0) j["model_id"] = s.model;
    return j;
  };
  json j;
  j["format"] = "graspscope-compare";
  j["version"] = 1;
  j["dataset"] = c.dataset;
  j["camera"] = c.camera;
  j["top_k"] = c.topK;
  j["a"] = {{"dump", c.dumpA}};
  j["b"] = {{"dump", c.dumpB}};
  j["note"] =
      "AP and deltas are percentages; delta = B - A; delta_by_cause[c] = B's loss to c minus "
      "A's (mean over frictions), so delta = -(sum of delta_by_cause)";
  for (const auto& [key, list] :
       {std::pair{"frames", &c.frames}, std::pair{"scenes", &c.scenes},
        std::pair{"splits", &c.splits}, std::pair{"objects", &c.objects}}) {
    json a = json::array();
    for (const ComparedScore& s : *list)
      a.push_back(score(s));
    j[key] = a;
  }
  json o = score(c.overall);
  const PairedStatistics& st = c.statistics;
  o["bootstrap_ci95"] = {100 * st.ci95Low, 100 * st.ci95High};
  o["resamples"] = st.resamples;
  o["seed"] = st.seed;
  o["percentile"] = "linear (numpy.percentile default)";
  o["mean_scene_delta"] = 100 * st.meanDelta;
  o["sign_test_p"] = st.signTestP;
  o["scenes_better"] = st.better;
  o["scenes_worse"] = st.worse;
  o["scenes_tied"] = st.ties;
  j["overall"] = o;
  json g;
  g["available"] = c.grasps.available;
  if (!c.grasps.available) {
    g["missing"] = c.grasps.missing;
  } else {
    g["matching"] =
        "same object, translation < 3 cm and rotation < 30 deg (the NMS thresholds); greedy "
        "and one to one, A's ranked grasps in rank order each taking the nearest unmatched B "
        "grasp";
    g["overall"] = transitionsJson(c.grasps.overall, true);
    json frames = json::array();
    for (const FrameTransitions& f : c.grasps.frames) {
      json fj = transitionsJson(f.counts, false);
      fj["scene"] = f.scene;
      fj["frame"] = f.frame;
      frames.push_back(fj);
    }
    g["frames"] = frames;
  }
  j["grasps"] = g;
  return j.dump(1) + "\n";
}

}  // namespace graspscope::io
