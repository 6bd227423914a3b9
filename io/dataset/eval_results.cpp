// graspscope: io/dataset/eval_results.cpp
#include "io/dataset/eval_results.h"

#include <algorithm>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "engine/core/error.h"
#include "io/dataset/eval_json.h"
#include "io/formats/atomic_file.h"
#include "io/formats/json_text.h"
#include "io/formats/npy.h"

namespace graspscope::io {
namespace fs = std::filesystem;
using nlohmann::json;

FrameScore frameScore(int frame, const FrameEvaluation& e) {
  FrameScore f;
  f.frame = frame;
  f.ap = e.ap;
  f.ap08 = e.ap08;
  f.ap04 = e.ap04;
  f.input = e.input;
  f.afterNms = e.afterNms;
  f.afterCap = e.afterCap;
  f.evaluated = e.evaluated;
  f.accuracy = e.accuracy;
  for (const auto& v : e.verdicts) {
    if (v.stage == EvalStage::Evaluated) ++f.outcomes[static_cast<std::size_t>(v.outcome)];
    if (v.widthClipped != 0) ++f.widthClipped;
    if (v.stage != EvalStage::RemovedByNms && v.objectDistance > kFarFromObjects)
      ++f.farFromObjects;
  }
  FrameApShares shares = decomposeFrameAp(e);
  f.shares = shares.frame;
  f.objectShares = std::move(shares.objects);
  return f;
}

void summariseRun(EvalRun& run, const std::vector<SplitScore>& splits) {
  const auto mean = [](auto begin, auto end, auto field) {
    double s = 0;
    std::size_t n = 0;
    for (auto it = begin; it != end; ++it, ++n)
      s += field(*it);
    return n ? s / static_cast<double>(n) : 0.0;
  };
  // Shares are means as AP is (scene of frames, split and overall of scenes), so each level's
  // decomposition adds up to its AP; an object absent from a frame adds 0 there.
  const auto meanShares = [](const auto& items, auto share, auto objects, ApShare& out,
                             std::map<int, ApShare>* outObjects) {
    out = {};
    if (outObjects) outObjects->clear();
    if (items.empty()) return;
    const double scale = 1.0 / static_cast<double>(items.size());
    for (const auto& item : items) {
      out.add(share(item), scale);
      if (outObjects)
        for (const auto& [model, s] : objects(item))
          (*outObjects)[model].add(s, scale);
    }
  };
  for (SceneScore& s : run.scenes) {
    meanShares(
        s.frames, [](const FrameScore& f) -> const ApShare& { return f.shares; },
        [](const FrameScore& f) -> const std::map<int, ApShare>& { return f.objectShares; },
        s.shares, &s.objectShares);
    s.ap = mean(s.frames.begin(), s.frames.end(), [](const FrameScore& f) { return f.ap; });
    s.ap08 = mean(s.frames.begin(), s.frames.end(), [](const FrameScore& f) { return f.ap08; });
    s.ap04 = mean(s.frames.begin(), s.frames.end(), [](const FrameScore& f) { return f.ap04; });
  }
  meanShares(
      run.scenes, [](const SceneScore& s) -> const ApShare& { return s.shares; },
      [](const SceneScore& s) -> const std::map<int, ApShare>& { return s.objectShares; },
      run.shares, &run.objectShares);
  run.ap = mean(run.scenes.begin(), run.scenes.end(), [](const SceneScore& s) { return s.ap; });
  run.ap08 = mean(run.scenes.begin(), run.scenes.end(), [](const SceneScore& s) { return s.ap08; });
  run.ap04 = mean(run.scenes.begin(), run.scenes.end(), [](const SceneScore& s) { return s.ap04; });
  run.splits = splits;
  for (SplitScore& sp : run.splits) {
    std::vector<const SceneScore*> in;
    for (const SceneScore& s : run.scenes)
      if (std::find(sp.scenes.begin(), sp.scenes.end(), s.scene) != sp.scenes.end())
        in.push_back(&s);
    meanShares(
        in, [](const SceneScore* s) -> const ApShare& { return s->shares; },
        [](const SceneScore* s) -> const std::map<int, ApShare>& { return s->objectShares; },
        sp.shares, nullptr);
    sp.ap = mean(in.begin(), in.end(), [](const SceneScore* s) { return s->ap; });
    sp.ap08 = mean(in.begin(), in.end(), [](const SceneScore* s) { return s->ap08; });
    sp.ap04 = mean(in.begin(), in.end(), [](const SceneScore* s) { return s->ap04; });
  }
}

namespace {

json scores(double ap, double ap08, double ap04) {
  return {{"ap", ap * 100}, {"ap_0.8", ap08 * 100}, {"ap_0.4", ap04 * 100}};
}

std::string accuracyPath(const std::string& results) {
  const fs::path p(results);
  return (p.parent_path() / (p.stem().string() + "_accuracy.npy")).string();
}

}  // namespace

std::string evalResultsJson(const EvalRun& run) {
  json j;
  j["format"] = "graspscope-eval";
  j["version"] = 1;
  j["dataset"] = run.dataset;
  j["dump"] = run.dump;
  j["camera"] = run.camera;
  j["top_k"] = run.topK;
  j["frictions"] = kEvalFrictions;
  j["note"] =
      "AP values are percentages (graspnetAPI's mean accuracy x 100); accuracy rows are "
      "precision@k per friction";
  j["overall"] = scores(run.ap, run.ap08, run.ap04);
  j["overall"]["decomposition"] = apShareJson(run.shares);
  j["objects"] = objectSharesJson(run.objectShares);
  json splits = json::array();
  for (const SplitScore& s : run.splits) {
    json e = scores(s.ap, s.ap08, s.ap04);
    e["decomposition"] = apShareJson(s.shares);
    e["name"] = s.name;
    e["scenes"] = s.scenes;
    splits.push_back(e);
  }
  j["splits"] = splits;
  json scenesJson = json::array();
  for (const SceneScore& s : run.scenes) {
    json sj = scores(s.ap, s.ap08, s.ap04);
    sj["scene"] = s.scene;
    json frames = json::array();
    for (const FrameScore& f : s.frames) {
      json fj = scores(f.ap, f.ap08, f.ap04);
      fj["frame"] = f.frame;
      fj["grasps"] = {{"input", f.input},
                      {"after_nms", f.afterNms},
                      {"after_object_cap", f.afterCap},
                      {"evaluated", f.evaluated}};
      json outcomes;
      for (int k = 0; k < 5; ++k)
        outcomes[evalOutcomeName(static_cast<EvalOutcome>(k))] = f.outcomes[k];
      fj["outcomes"] = outcomes;
      fj["attrition"] = {{"read", f.input},
                         {"width_clipped", f.widthClipped},
                         {"after_nms", f.afterNms},
                         {"far_from_objects", f.farFromObjects},
                         {"after_object_cap", f.afterCap},
                         {"ranked", f.evaluated}};
      fj["decomposition"] = apShareJson(f.shares);
      fj["objects"] = objectSharesJson(f.objectShares);
      fj["accuracy"] = f.accuracy;
      if (!f.warning.empty()) fj["warning"] = f.warning;
      frames.push_back(fj);
    }
    sj["frames"] = frames;
    json models = json::object();
    for (const auto& [id, name] : s.contactModels)
      models[std::to_string(id)] = name;
    sj["contact_models"] = models;
    sj["decomposition"] = apShareJson(s.shares);
    sj["objects"] = objectSharesJson(s.objectShares);
    scenesJson.push_back(sj);
  }
  j["scenes"] = scenesJson;
  j["verdict_columns"] = verdictColumns();
  return j.dump(1) + "\n";
}

std::vector<double> evalAccuracyArray(const EvalRun& run, std::array<std::size_t, 4>& shape) {
  std::size_t maxFrames = 0;
  for (const SceneScore& s : run.scenes)
    maxFrames = std::max(maxFrames, s.frames.size());
  // graspnetAPI's res array: (scenes, frames, K, 6), frames padded with zeros where missing.
  std::vector<double> acc(run.scenes.size() * maxFrames * run.topK * 6, 0.0);
  for (std::size_t s = 0; s < run.scenes.size(); ++s)
    for (std::size_t f = 0; f < run.scenes[s].frames.size(); ++f)
      for (std::size_t k = 0; k < run.topK && k < run.scenes[s].frames[f].accuracy.size(); ++k)
        for (std::size_t m = 0; m < 6; ++m)
          acc[((s * maxFrames + f) * run.topK + k) * 6 + m] =
              run.scenes[s].frames[f].accuracy[k][m];
  shape = {run.scenes.size(), maxFrames, run.topK, 6};
  return acc;
}

void writeEvalResults(const std::string& path, const EvalRun& run) {
  writeFileAtomic(path, evalResultsJson(run));
  std::array<std::size_t, 4> shape{};
  const std::vector<double> acc = evalAccuracyArray(run, shape);
  writeNpy(accuracyPath(path), DType::Float64, {shape[0], shape[1], shape[2], shape[3]},
           acc.data());
}

EvalRun readEvalResults(const std::string& path) {
  const auto bytes = readFileBytes(path);
  return parseEvalResults(
      std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()), path);
}

namespace {

FrameScore frameScoreFromJson(const json& f) {
  FrameScore fs;
  const auto read3 = [](const json& e, double& ap, double& ap08, double& ap04) {
    ap = e.at("ap").get<double>() / 100;
    ap08 = e.at("ap_0.8").get<double>() / 100;
    ap04 = e.at("ap_0.4").get<double>() / 100;
  };
  fs.frame = f.at("frame");
  read3(f, fs.ap, fs.ap08, fs.ap04);
  fs.input = f.at("grasps").at("input");
  fs.afterNms = f.at("grasps").at("after_nms");
  fs.afterCap = f.at("grasps").at("after_object_cap");
  fs.evaluated = f.at("grasps").at("evaluated");
  fs.accuracy = f.at("accuracy").get<std::vector<std::array<double, 6>>>();
  fs.warning = f.value("warning", "");
  if (f.contains("decomposition")) {
    fs.shares = apShareFromJson(f.at("decomposition"));
    fs.objectShares = objectSharesFromJson(f.at("objects"));
    fs.widthClipped = f.at("attrition").at("width_clipped");
    fs.farFromObjects = f.at("attrition").at("far_from_objects");
  }
  for (int k = 0; k < 5; ++k)
    fs.outcomes[k] = f.at("outcomes").value(evalOutcomeName(static_cast<EvalOutcome>(k)), 0u);
  return fs;
}

// Converts each scenes[i].frames[k] object into a FrameScore the moment it is parsed and drops
// it from the DOM: the keys on the way down say where the parser is.
struct FrameCollector {
  std::string path;
  std::vector<std::string> keys = std::vector<std::string>(8);
  std::vector<std::vector<FrameScore>> scenes;
  std::vector<FrameScore> current;

  bool operator()(int depth, json::parse_event_t event, json& parsed) {
    if (event == json::parse_event_t::key && depth < 8) {
      keys[static_cast<std::size_t>(depth)] = parsed.get<std::string>();
      return true;
    }
    const bool inScenes = depth >= 2 && keys[1] == "scenes";
    if (event == json::parse_event_t::object_end && inScenes && depth == 4 && keys[3] == "frames") {
      try {
        current.push_back(frameScoreFromJson(parsed));
      } catch (const json::exception& e) {  // not a JSON syntax error: say what it is
        throw Error(path, std::string("is not a readable eval results file: ") + e.what());
      }
      return false;
    }
    if (event == json::parse_event_t::object_end && inScenes && depth == 2) {
      scenes.push_back(std::move(current));
      current.clear();
    }
    return true;
  }
};

}  // namespace

EvalRun parseEvalResults(std::string_view text, const std::string& path) {
  FrameCollector collected;
  collected.path = path;
  const json j =
      parseJson(text, path, [&collected](int depth, json::parse_event_t event, json& parsed) {
        return collected(depth, event, parsed);
      });
  try {
    if (j.value("format", "") != "graspscope-eval")
      throw Error(path, "is not a graspscope eval results file");
    EvalRun run;
    run.dataset = j.at("dataset");
    run.dump = j.at("dump");
    run.camera = j.at("camera");
    run.topK = j.at("top_k");
    const auto read3 = [](const json& e, double& ap, double& ap08, double& ap04) {
      ap = e.at("ap").get<double>() / 100;
      ap08 = e.at("ap_0.8").get<double>() / 100;
      ap04 = e.at("ap_0.4").get<double>() / 100;
    };
    read3(j.at("overall"), run.ap, run.ap08, run.ap04);
    // Files written before the decomposition still read; compare refuses them by name.
    run.decomposed = j.at("overall").contains("decomposition");
    if (run.decomposed) {
      run.shares = apShareFromJson(j.at("overall").at("decomposition"));
      run.objectShares = objectSharesFromJson(j.at("objects"));
    }
    for (const json& s : j.at("splits")) {
      SplitScore sp;
      sp.name = s.at("name");
      sp.scenes = s.at("scenes").get<std::vector<int>>();
      read3(s, sp.ap, sp.ap08, sp.ap04);
      if (run.decomposed) sp.shares = apShareFromJson(s.at("decomposition"));
      run.splits.push_back(sp);
    }
    const json& scenes = j.at("scenes");
    if (collected.scenes.size() != scenes.size())
      throw Error(path, "is not a readable eval results file: its scenes hold " +
                            std::to_string(collected.scenes.size()) + " frame lists for " +
                            std::to_string(scenes.size()) + " scenes");
    for (std::size_t i = 0; i < scenes.size(); ++i) {
      const json& s = scenes[i];
      SceneScore sc;
      sc.scene = s.at("scene");
      read3(s, sc.ap, sc.ap08, sc.ap04);
      sc.frames = std::move(collected.scenes[i]);
      if (s.contains("contact_models"))
        for (const auto& [id, name] : s.at("contact_models").items())
          sc.contactModels[std::stoi(id)] = name.get<std::string>();
      if (run.decomposed) {
        sc.shares = apShareFromJson(s.at("decomposition"));
        sc.objectShares = objectSharesFromJson(s.at("objects"));
      }
      run.scenes.push_back(sc);
    }
    return run;
  } catch (const json::exception& e) {
    throw Error(path, std::string("is not a readable eval results file: ") + e.what());
  }
}

const std::vector<std::string>& verdictColumns() {
  static const std::vector<std::string> c = {
      "stage",           "outcome",       "score",         "rank",       "object",    "model_id",
      "object_distance", "width_clipped", "left",          "right",      "bottom",    "inner",
      "table",           "own_object",    "other_objects", "contacts",   "angle1",    "angle2",
      "fc_0.2",          "fc_0.4",        "fc_0.6",        "fc_0.8",     "fc_1.0",    "fc_1.2",
      "contact_model",   "contact1_x",    "contact1_y",    "contact1_z", "normal1_x", "normal1_y",
      "normal1_z",       "contact2_x",    "contact2_y",    "contact2_z", "normal2_x", "normal2_y",
      "normal2_z"};
  return c;
}

namespace {
// Verdict files written before the contact columns existed (graspscope 0.x, 24 columns).
constexpr std::size_t kLegacyVerdictColumns = 24;
}  // namespace

std::vector<double> verdictRows(const std::vector<GraspEvalVerdict>& verdicts) {
  const std::size_t w = verdictColumns().size();
  std::vector<double> rows;
  rows.reserve(verdicts.size() * w);
  for (const GraspEvalVerdict& v : verdicts) {
    for (double x : {double(v.stage), double(v.outcome), v.score, double(v.rank), double(v.object),
                     double(v.modelId), v.objectDistance, double(v.widthClipped),
                     double(v.leftPoints), double(v.rightPoints), double(v.bottomPoints),
                     double(v.innerPoints), double(v.tablePoints), double(v.ownObjectPoints),
                     double(v.otherObjectPoints), double(v.contacts), v.angle1, v.angle2})
      rows.push_back(x);
    for (int fc : v.forceClosure)
      rows.push_back(fc);
    rows.push_back(static_cast<double>(v.contactModel));
    for (const Eigen::Vector3d* p : {&v.contact1, &v.normal1, &v.contact2, &v.normal2})
      for (int k = 0; k < 3; ++k)
        rows.push_back((*p)[k]);
  }
  return rows;
}

void writeVerdicts(const std::string& path, const std::vector<GraspEvalVerdict>& verdicts) {
  const std::vector<double> rows = verdictRows(verdicts);
  fs::create_directories(fs::path(path).parent_path());
  writeNpy(path, DType::Float64, {verdicts.size(), verdictColumns().size()}, rows.data());
}

std::vector<GraspEvalVerdict> readVerdicts(const std::string& path) {
  const NpyArray a = readNpy(path);
  const std::size_t full = verdictColumns().size();
  if (a.shape.size() != 2 || (a.shape[1] != full && a.shape[1] != kLegacyVerdictColumns) ||
      !a.isFloating())
    throw Error(path, "verdict array is " + a.describe() + "; expected float64 (N, " +
                          std::to_string(full) + ")");
  const std::size_t w = a.shape[1];
  const std::vector<double> d = a.toDouble();
  std::vector<GraspEvalVerdict> out(a.shape[0]);
  for (std::size_t i = 0; i < out.size(); ++i) {
    const double* r = &d[i * w];
    GraspEvalVerdict& v = out[i];
    if (r[0] < 0 || r[0] > 3 || r[1] < 0 || r[1] > 5)
      throw Error(path, "row " + std::to_string(i) + " has an unknown stage or outcome");
    v.stage = static_cast<EvalStage>(static_cast<int>(r[0]));
    v.outcome = static_cast<EvalOutcome>(static_cast<int>(r[1]));
    v.score = r[2];
    v.rank = static_cast<int>(r[3]);
    v.object = static_cast<int>(r[4]);
    v.modelId = static_cast<int>(r[5]);
    v.objectDistance = r[6];
    v.widthClipped = static_cast<int>(r[7]);
    v.leftPoints = static_cast<int>(r[8]);
    v.rightPoints = static_cast<int>(r[9]);
    v.bottomPoints = static_cast<int>(r[10]);
    v.innerPoints = static_cast<int>(r[11]);
    v.tablePoints = static_cast<int>(r[12]);
    v.ownObjectPoints = static_cast<int>(r[13]);
    v.otherObjectPoints = static_cast<int>(r[14]);
    v.contacts = static_cast<int>(r[15]);
    v.angle1 = r[16];
    v.angle2 = r[17];
    for (int k = 0; k < 6; ++k)
      v.forceClosure[static_cast<std::size_t>(k)] = static_cast<int>(r[18 + k]);
    if (w == full) {
      if (r[24] < 0 || r[24] > 2)
        throw Error(path, "row " + std::to_string(i) + " has an unknown contact model");
      v.contactModel = static_cast<ContactModel>(static_cast<int>(r[24]));
      Eigen::Vector3d* fields[4] = {&v.contact1, &v.normal1, &v.contact2, &v.normal2};
      for (int f = 0; f < 4; ++f)
        *fields[f] = Eigen::Vector3d(r[25 + 3 * f], r[26 + 3 * f], r[27 + 3 * f]);
    }
  }
  return out;
}

std::vector<SplitScore> datasetSplits(const std::string& root, const std::vector<int>& scenes) {
  std::vector<SplitScore> all;
  const fs::path file = fs::path(root) / "splits.json";
  if (fs::exists(file)) {
    const json j = readJsonFile(file.string());
    try {
      for (const auto& [name, ids] : j.items())
        all.push_back({name, ids.get<std::vector<int>>(), 0, 0, 0});
    } catch (const json::exception& e) {
      throw Error(file.string(),
                  std::string("must map split names to lists of scene ids: ") + e.what());
    }
  } else {
    const auto range = [](int a, int b) {
      std::vector<int> v;
      for (int i = a; i <= b; ++i)
        v.push_back(i);
      return v;
    };
    all = {{"train", range(0, 99), 0, 0, 0},
           {"test_seen", range(100, 129), 0, 0, 0},
           {"test_similar", range(130, 159), 0, 0, 0},
           {"test_novel", range(160, 189), 0, 0, 0}};
  }
  std::vector<SplitScore> used;
  for (SplitScore& s : all) {
    std::vector<int> in;
    for (int id : s.scenes)
      if (std::find(scenes.begin(), scenes.end(), id) != scenes.end()) in.push_back(id);
    if (!in.empty()) used.push_back({s.name, in, 0, 0, 0});
  }
  return used;
}

}  // namespace graspscope::io
