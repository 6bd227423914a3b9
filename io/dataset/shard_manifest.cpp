// graspscope: io/dataset/shard_manifest.cpp
#include "io/dataset/shard_manifest.h"

#include <filesystem>
#include <nlohmann/json.hpp>
#include <regex>
#include <set>

#include "engine/core/error.h"
#include "io/dataset/eval_json.h"
#include "io/formats/atomic_file.h"
#include "io/formats/json_text.h"

namespace graspscope::io {
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

constexpr int kManifestVersion = 2;  // 2: frames carry their AP decomposition

json frameJson(const FrameScore& f) {
  return {{"frame", f.frame},
          {"ap", f.ap},
          {"ap08", f.ap08},
          {"ap04", f.ap04},
          {"input", f.input},
          {"after_nms", f.afterNms},
          {"after_object_cap", f.afterCap},
          {"evaluated", f.evaluated},
          {"outcomes", f.outcomes},
          {"accuracy", f.accuracy},
          {"warning", f.warning},
          {"decomposition", apShareJson(f.shares)},
          {"objects", objectSharesJson(f.objectShares)},
          {"width_clipped", f.widthClipped},
          {"far_from_objects", f.farFromObjects}};
}

FrameScore frameFromJson(const json& j) {
  FrameScore f;
  f.frame = j.at("frame");
  f.ap = j.at("ap");
  f.ap08 = j.at("ap08");
  f.ap04 = j.at("ap04");
  f.input = j.at("input");
  f.afterNms = j.at("after_nms");
  f.afterCap = j.at("after_object_cap");
  f.evaluated = j.at("evaluated");
  f.outcomes = j.at("outcomes").get<std::array<std::size_t, 6>>();
  f.accuracy = j.at("accuracy").get<std::vector<std::array<double, 6>>>();
  f.warning = j.at("warning");
  f.shares = apShareFromJson(j.at("decomposition"));
  f.objectShares = objectSharesFromJson(j.at("objects"));
  f.widthClipped = j.at("width_clipped");
  f.farFromObjects = j.at("far_from_objects");
  return f;
}

std::string itemText(const std::pair<int, int>& item) {
  return "scene " + std::to_string(item.first) +
         (item.second < 0 ? "" : " frame " + std::to_string(item.second));
}

}  // namespace

std::string shardManifestPath(const std::string& dir, const ShardSpec& shard) {
  return (fs::path(dir) / (shard.fileStem() + ".json")).string();
}

void writeShardManifest(const std::string& dir, const ShardManifest& m) {
  json j;
  j["format"] = "graspscope-shard";
  j["version"] = kManifestVersion;
  j["verb"] = m.verb;
  j["shard"] = m.shard.index;
  j["count"] = m.shard.count;
  j["parameters"] = m.parameters;
  j["items_total"] = m.itemsTotal;
  j["items"] = m.items;
  json splits = json::array();
  for (const SplitScore& s : m.run.splits)
    splits.push_back({{"name", s.name}, {"scenes", s.scenes}});
  j["splits"] = splits;
  json scenes = json::array();
  for (const SceneScore& s : m.run.scenes) {
    json frames = json::array();
    for (const FrameScore& f : s.frames)
      frames.push_back(frameJson(f));
    json models = json::object();
    for (const auto& [id, name] : s.contactModels)
      models[std::to_string(id)] = name;
    scenes.push_back({{"scene", s.scene}, {"contact_models", models}, {"frames", frames}});
  }
  j["scenes"] = scenes;
  writeFileAtomic(shardManifestPath(dir, m.shard), j.dump(1) + "\n");
}

ShardManifest readShardManifest(const std::string& path) {
  const json j = readJsonFile(path);
  try {
    if (j.value("format", "") != "graspscope-shard")
      throw Error(path, "is not a graspscope shard manifest");
    if (j.at("version") != kManifestVersion)
      throw Error(path, "is a shard manifest of version " + j.at("version").dump() +
                            "; this graspscope reads version " + std::to_string(kManifestVersion));
    ShardManifest m;
    m.verb = j.at("verb");
    m.shard = {j.at("shard"), j.at("count")};
    m.parameters = j.at("parameters").get<std::map<std::string, std::string>>();
    m.itemsTotal = j.at("items_total");
    m.items = j.at("items").get<std::vector<std::pair<int, int>>>();
    for (const json& s : j.at("splits"))
      m.run.splits.push_back({s.at("name"), s.at("scenes").get<std::vector<int>>(), 0, 0, 0});
    for (const json& s : j.at("scenes")) {
      SceneScore sc;
      sc.scene = s.at("scene");
      for (const auto& [id, name] : s.at("contact_models").items())
        sc.contactModels[std::stoi(id)] = name.get<std::string>();
      for (const json& f : s.at("frames"))
        sc.frames.push_back(frameFromJson(f));
      m.run.scenes.push_back(std::move(sc));
    }
    return m;
  } catch (const json::exception& e) {
    throw Error(path, std::string("is not a readable shard manifest: ") + e.what());
  } catch (const std::invalid_argument&) {
    throw Error(path, "is not a readable shard manifest: a contact model id is not a number");
  }
}

std::vector<ShardManifest> readCompleteShardSet(const std::string& dir) {
  // Names only: temporary files of a shard still writing (NAME.tmp.*) are not manifests.
  static const std::regex name("shard-([0-9]{1,6})-of-([0-9]{1,6})\\.json");
  std::set<int> counts;
  std::error_code ec;
  if (!fs::is_directory(dir, ec))
    throw Error(dir, "has no shard manifests (no such folder): run the shards (--shard I/N) first");
  for (const auto& e : fs::directory_iterator(dir)) {
    std::smatch m;
    const std::string file = e.path().filename().string();
    if (std::regex_match(file, m, name)) counts.insert(std::stoi(m[2].str()));
  }
  if (counts.empty()) throw Error(dir, "holds no shard manifest (shard-I-of-N.json)");
  if (counts.size() > 1) {
    std::string list;
    for (int n : counts)
      list += (list.empty() ? "" : ", ") + std::to_string(n);
    throw Error(dir, "mixes shard sets of different sizes (N = " + list +
                         "); remove the manifests of the stale set");
  }
  const int n = *counts.begin();
  std::vector<ShardManifest> set;
  for (int i = 0; i < n; ++i) {
    const std::string path = shardManifestPath(dir, {i, n});
    if (!fs::exists(path))
      throw Error(path, "is missing: shard " + std::to_string(i) + "/" + std::to_string(n) +
                            " has not finished; run it (--shard " + std::to_string(i) + "/" +
                            std::to_string(n) + ") before merging");
    set.push_back(readShardManifest(path));
  }
  const ShardManifest& first = set.front();
  std::pair<int, int> last{-1, -1};
  std::size_t covered = 0;
  for (const ShardManifest& m : set) {
    const std::string path = shardManifestPath(dir, m.shard);
    if (m.shard.count != n || m.shard.index != &m - set.data())
      throw Error(path, "says it is shard " + m.shard.text() + ", not what its name says");
    if (m.verb != first.verb)
      throw Error(path, "was written by " + m.verb + ", shard 0 by " + first.verb);
    for (const auto& [key, value] : first.parameters) {
      const auto it = m.parameters.find(key);
      const std::string other = it == m.parameters.end() ? "(not set)" : it->second;
      if (other != value)
        throw Error(path, "was run with different parameters: " + key + " is '" + other +
                              "', in shard 0 '" + value + "'");
    }
    for (const auto& [key, value] : m.parameters)
      if (!first.parameters.count(key))
        throw Error(path, "was run with different parameters: " + key + " is '" + value +
                              "', shard 0 has none");
    if (m.itemsTotal != first.itemsTotal)
      throw Error(path, "counts " + std::to_string(m.itemsTotal) + " work items, shard 0 " +
                            std::to_string(first.itemsTotal));
    const auto [from, to] = m.shard.block(m.itemsTotal);
    if (m.items.size() != to - from)
      throw Error(path, "holds " + std::to_string(m.items.size()) + " items; shard " +
                            m.shard.text() + " of " + std::to_string(m.itemsTotal) + " has " +
                            std::to_string(to - from));
    for (const auto& item : m.items) {
      if (!(last < item))
        throw Error(path, itemText(item) + " overlaps or precedes an earlier shard's items");
      last = item;
    }
    covered += m.items.size();
  }
  if (covered != first.itemsTotal)
    throw Error(dir, "the shards cover " + std::to_string(covered) + " of " +
                         std::to_string(first.itemsTotal) + " work items");
  return set;
}

EvalRun mergeEvalShards(const std::vector<ShardManifest>& set) {
  EvalRun run;
  const auto& p = set.front().parameters;
  const auto get = [&](const std::string& key) {
    const auto it = p.find(key);
    if (it == p.end()) throw Error("shard manifests lack the parameter " + key);
    return it->second;
  };
  run.dataset = get("dataset");
  run.dump = get("dump");
  run.camera = get("camera");
  run.topK = std::stoul(get("top"));
  for (const ShardManifest& m : set)
    for (const SceneScore& s : m.run.scenes) {
      if (run.scenes.empty() || run.scenes.back().scene != s.scene) {
        run.scenes.push_back({s.scene, 0, 0, 0, {}, s.contactModels});
      } else if (run.scenes.back().contactModels != s.contactModels) {
        throw Error("shard " + m.shard.text() +
                    " disagrees with an earlier shard on the contact models of scene " +
                    std::to_string(s.scene) + " (a model's textured.sdf changed between them?)");
      }
      auto& frames = run.scenes.back().frames;
      frames.insert(frames.end(), s.frames.begin(), s.frames.end());
    }
  summariseRun(run, set.front().run.splits);
  return run;
}

}  // namespace graspscope::io
