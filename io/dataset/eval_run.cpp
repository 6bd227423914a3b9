// graspscope: io/dataset/eval_run.cpp
#include "io/dataset/eval_run.h"

#include <cstdio>
#include <filesystem>
#include <mutex>

#include "engine/core/error.h"
#include "engine/core/log.h"
#include "engine/core/parallel.h"
#include "engine/core/progress.h"
#include "io/dataset/eval_dataset.h"

namespace graspscope::io {
namespace fs = std::filesystem;

namespace {

// A frame's dump in messages: its file, or "dump[(S, F)]" for a dump held in memory.
std::string dumpName(const EvalRequest& q, int scene, int frame) {
  if (q.memoryDump) return "dump[(" + std::to_string(scene) + ", " + std::to_string(frame) + ")]";
  return dumpPath(q.dump, scene, q.camera, frame);
}

}  // namespace

std::string verdictPath(const std::string& verdictDir, int scene, const std::string& camera,
                        int frame) {
  char rel[64];
  std::snprintf(rel, sizeof rel, "scene_%04d/%s/%04d.npy", scene, camera.c_str(), frame);
  return (fs::path(verdictDir) / rel).string();
}

std::vector<EvalItem> evalFrames(const EvalRequest& q) {
  const GraspNetLayout layout(q.dataset);
  if (!GraspNetLayout::looksLikeDataset(q.dataset))
    throw Error(q.dataset, "is not a dataset root in the GraspNet layout (scenes/, models/)");
  const std::vector<int> scenes = q.scenes.empty() ? layout.scenes() : q.scenes;
  if (scenes.empty()) throw Error(q.dataset, "has no scenes");
  std::vector<EvalItem> items;
  for (int s : scenes) {
    const int count = layout.frameCount(s, q.camera);
    const int end = q.endFrame < 0 ? count : std::min(q.endFrame, count);
    if (q.firstFrame >= end)
      throw Error(layout.cameraDir(s, q.camera),
                  "has " + std::to_string(count) + " frames; none in the range asked for");
    for (int f = q.firstFrame; f < end; ++f)
      items.emplace_back(s, f);
  }
  return items;
}

EvalRun evaluateDump(const EvalRequest& q, const FrameCallback& onFrame) {
  const GraspNetLayout layout(q.dataset);
  const std::vector<EvalItem> all = evalFrames(q);
  if (!q.memoryDump && !fs::is_directory(q.dump))
    throw Error(q.dump, "is not a folder of predictions (scene_XXXX/<camera>/NNNN.npy)");
  std::vector<int> scenes;
  for (const EvalItem& item : all)
    if (scenes.empty() || scenes.back() != item.first) scenes.push_back(item.first);
  // A shard's block of the (scene, frame) list meets each scene in one run of frames.
  struct Job {
    int scene, first, end;
  };
  std::vector<Job> jobs;
  const std::vector<EvalItem> mine = q.shard.pick(all);
  for (const EvalItem& item : mine) {
    if (jobs.empty() || jobs.back().scene != item.first)
      jobs.push_back({item.first, item.second, item.second});
    jobs.back().end = item.second + 1;
  }
  // A dump that lacks a frame is refused before the first frame is scored: finding out after
  // every other frame was evaluated costs hours on the full benchmark.
  if (!q.missingAsEmpty) {
    std::vector<std::string> missing;
    for (const EvalItem& item : mine) {
      const std::string path = dumpName(q, item.first, item.second);
      if (q.memoryDump ? !q.memoryDump->count(item) : !fs::exists(path)) missing.push_back(path);
    }
    if (!missing.empty())
      throw Error(q.memoryDump ? "the dump" : q.dump,
                  "lacks " + std::to_string(missing.size()) + " of the " +
                      std::to_string(mine.size()) +
                      " frames to evaluate (first: " + missing.front() +
                      "); finish the dump, or score the missing frames as zero with "
                      "--missing-as-empty");
  }
  const std::size_t total = mine.size();
  EvalRun run;
  run.dataset = q.dataset;
  run.dump = q.dump;
  run.camera = q.camera;
  run.topK = q.options.topK;
  Progress progress("eval " + q.camera, total);
  for (const Job& job : jobs) {
    const EvalSceneModels models(layout, job.scene, q.camera, q.options);
    const std::size_t n = static_cast<std::size_t>(job.end - job.first);
    std::vector<FrameScore> frames(n);
    std::vector<std::string> errors(n);
    std::mutex callbackMutex;
    parallelFor(
        n,
        [&](std::size_t begin, std::size_t end) {
          for (std::size_t k = begin; k < end; ++k) {
            const int frame = job.first + static_cast<int>(k);
            try {
              const std::string path = dumpName(q, job.scene, frame);
              GraspGroup dump;
              std::string warning;
              const auto held = q.memoryDump ? q.memoryDump->find({job.scene, frame})
                                             : decltype(q.memoryDump->end()){};
              const bool present = q.memoryDump ? held != q.memoryDump->end() : fs::exists(path);
              if (!present && q.missingAsEmpty) {
                warning = path + " is missing: scored zero";
              } else {
                dump = q.memoryDump ? held->second : readDump(path);
                if (dump.empty()) warning = path + " holds no grasps: scored zero";
              }
              const FrameEvaluation e = evaluateFrame(dump, models.frame(frame), q.options);
              frames[k] = frameScore(frame, e);
              frames[k].warning = warning;
              if (!q.verdictDir.empty())
                writeVerdicts(verdictPath(q.verdictDir, job.scene, q.camera, frame), e.verdicts);
              if (onFrame) {
                std::lock_guard lock(callbackMutex);
                onFrame(job.scene, frame, dump, e);
              }
            } catch (const std::exception& ex) {
              errors[k] = ex.what();
            }
            progress.advance();
          }
        },
        1);
    for (const std::string& e : errors)
      if (!e.empty()) throw Error(e);
    for (const FrameScore& f : frames)
      if (!f.warning.empty()) Log::warn(f.warning);
    run.scenes.push_back({job.scene, 0, 0, 0, std::move(frames), models.contactModels()});
  }
  progress.finish();
  summariseRun(run, datasetSplits(q.dataset, scenes));  // a shard keeps the whole job's splits
  return run;
}

}  // namespace graspscope::io
