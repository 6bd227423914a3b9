// graspscope: tests/fuzz/fuzz_regressions_test.cpp — every input the fuzzers (tests/fuzz)
// crashed on, kept in tests/fuzz/regressions/ and read again by the reader that failed: it may
// refuse the file with graspscope::Error, and nothing else may escape. The file's name says
// which reader it is for (its harness name, then what went wrong).
#include <gtest/gtest.h>

#include <filesystem>
#include <functional>
#include <map>
#include <string>

#include "engine/core/error.h"
#include "engine/gsnet/python_pickle.h"
#include "engine/gsnet/torch_zip.h"
#include "io/formats/atomic_file.h"
#include "io/formats/cloud_files.h"
#include "io/formats/frame_loader.h"
#include "io/formats/grasp_files.h"
#include "io/formats/intrinsics_file.h"
#include "io/formats/mat_file.h"
#include "io/formats/npy.h"
#include "io/formats/npy_stream.h"
#include "io/formats/npz.h"
#include "io/formats/replay_script.h"
#include "io/formats/sdf_file.h"
#include "io/formats/view_spec_json.h"

namespace graspscope {
namespace {
namespace fs = std::filesystem;

/// Reads the file's bytes (`source` is its name) or, for readers that take a path, `path`.
using Reader = std::function<void(const std::string& bytes, const std::string& source,
                                  const std::string& path)>;

const std::map<std::string, Reader>& readers() {
  static const std::map<std::string, Reader> r = {
      {"npy",
       [](const std::string& b, const std::string& s, const std::string&) {
         const auto a = io::parseNpy(reinterpret_cast<const std::uint8_t*>(b.data()), b.size(), s);
         (void)a.toInt64();
         (void)a.toFloat();
       }},
      {"view_json",
       [](const std::string& b, const std::string& s, const std::string&) {
         for (auto parse : {+[](const std::string&t, const std::string&src) {
                              (void)io::viewSpecFromJson(t, src);
                            },
                            +[](const std::string&t, const std::string&src) {
                              (void)io::viewStateFromJson(t, src);
                            },
                            +[](const std::string&t, const std::string&src) {
                              (void)io::displayStateFromJson(t, src);
                            }}) {
           try {
             parse(b, s);
           } catch (const Error&) {
           }
         }
       }},
      {"replay", [](const std::string& b, const std::string& s,
                    const std::string&) { io::parseReplayScript(b, s); }},
      {"gripper_spec", [](const std::string& b, const std::string& s,
                          const std::string&) { io::parseGripperSpec(b, s); }},
      {"intrinsics", [](const std::string& b, const std::string& s,
                        const std::string&) { (void)io::parseIntrinsicsJson(b, s); }},
      {"sdf", [](const std::string&, const std::string&,
                 const std::string& path) { (void)io::readSdf(path); }},
      {"pcd", [](const std::string&, const std::string&,
                 const std::string& path) { (void)io::readPcd(path); }},
      {"ply", [](const std::string&, const std::string&,
                 const std::string& path) { (void)io::readPly(path); }},
      {"mat",  // meta.mat as a frame reads it, then its variables one by one
       [](const std::string&, const std::string&, const std::string& path) {
         try {
           RgbdFrame frame;
           io::readMeta(path, frame);
         } catch (const Error&) {
         }
         const io::MatFile mat(path);
         for (const char* name : {"poses", "cls_indexes", "intrinsic_matrix", "factor_depth"})
           if (mat.has(name)) (void)mat.get(name);
       }},
      {"npz",  // whole members, then streamed row by row as the label readers do
       [](const std::string&, const std::string&, const std::string& path) {
         const io::NpzReader npz(path);
         for (const std::string& name : npz.names()) {
           try {
             (void)npz.read(name);
           } catch (const Error&) {
           }
           io::NpzMemberStream stream(path, name);
           std::vector<std::uint8_t> rows;
           while (stream.rowsLeft() > 0)
             stream.readRows(1, rows);
         }
       }},
      {"weights",  // the torch-free part of a weight file's reading: container, then pickle
       [](const std::string&, const std::string&, const std::string& path) {
         try {
           const gsnet::TorchZipArchive zip(path);
           zip.checkLibTorchCanOpen();
           (void)gsnet::unpickle(zip.read("data.pkl"), path);
         } catch (const gsnet::TorchSaveError& e) {
           throw Error(e.what());  // what() starts with the path already
         }
       }},
  };
  return r;
}

TEST(FuzzRegressions, EveryCrashInputIsRefusedCleanly) {
  const fs::path dir = fs::path(GRASPSCOPE_SOURCE_DIR) / "tests/fuzz/regressions";
  int files = 0;
  for (const auto& entry : fs::directory_iterator(dir)) {
    const std::string name = entry.path().filename().string();
    const Reader* reader = nullptr;
    for (const auto& [prefix, r] : readers())
      if (name.rfind(prefix + "_", 0) == 0) reader = &r;
    ASSERT_NE(reader, nullptr) << name << ": no reader for this prefix; add one above";
    const auto bytes = io::readFileBytes(entry.path().string());
    try {
      (*reader)(std::string(bytes.begin(), bytes.end()), name, entry.path().string());
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find(name), std::string::npos)
          << "the error names the file: " << e.what();
    }
    ++files;
  }
  EXPECT_GE(files, 4);
}

}  // namespace
}  // namespace graspscope
