// graspscope: io/formats/grasp_label_files.cpp
#include "io/formats/grasp_label_files.h"

#include <unistd.h>

#include <filesystem>

#include "engine/core/error.h"
#include "io/formats/npz.h"

namespace graspscope::io {
namespace fs = std::filesystem;

namespace {
std::string temporaryDir(const std::string& path) {
  const std::string dir = path + ".parts." + std::to_string(::getpid());
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}
}  // namespace

GraspLabelWriter::GraspLabelWriter(const std::string& path,
                                   const std::vector<Eigen::Vector3f>& points)
    : path_(path), tmpDir_(temporaryDir(path)) {
  const std::size_t n = points.size();
  NpyFileWriter p(tmpDir_ + "/points.npy", DType::Float32, {n, 3});
  p.append(points.data(), n * 3 * sizeof(float));
  p.finish();
  offsets_ = std::make_unique<NpyFileWriter>(tmpDir_ + "/offsets.npy", DType::Float32,
                                             std::vector<std::size_t>{n, 300, 12, 4, 3});
  collision_ = std::make_unique<NpyFileWriter>(tmpDir_ + "/collision.npy", DType::Bool,
                                               std::vector<std::size_t>{n, 300, 12, 4});
  scores_ = std::make_unique<NpyFileWriter>(tmpDir_ + "/scores.npy", DType::Float32,
                                            std::vector<std::size_t>{n, 300, 12, 4});
}

GraspLabelWriter::~GraspLabelWriter() {
  offsets_.reset();
  collision_.reset();
  scores_.reset();
  std::error_code ec;
  fs::remove_all(tmpDir_, ec);  // an unfinished writer leaves nothing that looks complete
}

void GraspLabelWriter::append(std::size_t points, const float* offsets,
                              const std::uint8_t* collision, const float* scores) {
  const std::size_t g = points * kLabelGraspsPerPoint;
  offsets_->append(offsets, g * 3 * sizeof(float));
  collision_->append(collision, g);
  scores_->append(scores, g * sizeof(float));
}

void GraspLabelWriter::finish() {
  offsets_->finish();
  collision_->finish();
  scores_->finish();
  writeNpzFromFiles(path_, {{"points", tmpDir_ + "/points.npy"},
                            {"offsets", tmpDir_ + "/offsets.npy"},
                            {"collision", tmpDir_ + "/collision.npy"},
                            {"scores", tmpDir_ + "/scores.npy"}});
  finished_ = true;
}

GraspLabelReader::GraspLabelReader(const std::string& path) : path_(path) {
  const NpzReader z(path);
  const NpyArray p = z.read("points");
  if (p.shape.size() != 2 || p.shape[1] != 3)
    throw Error(path + "[points]", "is " + p.describe() + "; expected (Np, 3)");
  const auto v = p.toFloat();
  for (std::size_t i = 0; i < p.shape[0]; ++i)
    points_.emplace_back(v[3 * i], v[3 * i + 1], v[3 * i + 2]);
  offsets_ = std::make_unique<NpzMemberStream>(path, "offsets");
  scores_ = std::make_unique<NpzMemberStream>(path, "scores");
  if (z.has("collision")) collision_ = std::make_unique<NpzMemberStream>(path, "collision");
  const std::vector<std::size_t> grid = {p.shape[0], 300, 12, 4};
  std::vector<std::size_t> offsetShape = grid;
  offsetShape.push_back(3);
  if (offsets_->shape() != offsetShape)
    throw Error(path + "[offsets]", "shape does not match (Np, 300, 12, 4, 3)");
  if (scores_->shape() != grid)
    throw Error(path + "[scores]", "shape does not match (Np, 300, 12, 4)");
  if (collision_ && collision_->shape() != grid)
    throw Error(path + "[collision]", "shape does not match (Np, 300, 12, 4)");
}

bool GraspLabelReader::next(std::size_t count, std::vector<float>& offsets,
                            std::vector<float>& scores, std::vector<std::uint8_t>& collision) {
  count = std::min(count, scores_->rowsLeft());
  if (count == 0) return false;
  offsets_->readRows(count, offsets);
  scores_->readRows(count, scores);
  if (collision_) {
    collision_->readRows(count, collision);
  } else {
    collision.assign(count * kLabelGraspsPerPoint, 0);
  }
  return true;
}

CollisionLabelWriter::CollisionLabelWriter(const std::string& path)
    : path_(path), tmpDir_(temporaryDir(path)) {}

CollisionLabelWriter::~CollisionLabelWriter() {
  current_.reset();
  std::error_code ec;
  fs::remove_all(tmpDir_, ec);
}

void CollisionLabelWriter::beginObject(std::size_t index, std::size_t points) {
  if (current_) current_->finish();
  const std::string name = "arr_" + std::to_string(index);
  members_.emplace_back(name, tmpDir_ + "/" + name + ".npy");
  current_ = std::make_unique<NpyFileWriter>(members_.back().second, DType::Bool,
                                             std::vector<std::size_t>{points, 300, 12, 4});
}

void CollisionLabelWriter::append(std::size_t points, const std::uint8_t* collision) {
  current_->append(collision, points * kLabelGraspsPerPoint);
}

void CollisionLabelWriter::finish() {
  if (current_) current_->finish();
  current_.reset();
  writeNpzFromFiles(path_, members_);
  finished_ = true;
}

}  // namespace graspscope::io
