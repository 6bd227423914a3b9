// graspscope: engine/geometry/kd_tree.cpp
#include "engine/geometry/kd_tree.h"

#include <nanoflann.hpp>

#include "engine/core/parallel.h"

namespace graspscope {
namespace {

struct Adaptor {
  const std::vector<Eigen::Vector3f>* pts;
  std::size_t kdtree_get_point_count() const { return pts->size(); }
  float kdtree_get_pt(std::size_t i, std::size_t d) const { return (*pts)[i][static_cast<int>(d)]; }
  template <class Box>
  bool kdtree_get_bbox(Box&) const {
    return false;
  }
};

using Tree = nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<float, Adaptor>,
                                                 Adaptor, 3, std::uint32_t>;

}  // namespace

struct KdTree3::Impl {
  std::vector<Eigen::Vector3f> points;
  Adaptor adaptor;
  std::unique_ptr<Tree> tree;
};

KdTree3::KdTree3(std::vector<Eigen::Vector3f> points) : impl_(std::make_unique<Impl>()) {
  impl_->points = std::move(points);
  impl_->adaptor.pts = &impl_->points;
  impl_->tree =
      std::make_unique<Tree>(3, impl_->adaptor, nanoflann::KDTreeSingleIndexAdaptorParams(10));
  impl_->tree->buildIndex();
}

KdTree3::~KdTree3() = default;
KdTree3::KdTree3(KdTree3&&) noexcept = default;
KdTree3& KdTree3::operator=(KdTree3&&) noexcept = default;

int KdTree3::nearest(const Eigen::Vector3f& q) const {
  if (impl_->points.empty()) return -1;
  std::uint32_t index = 0;
  float dist2 = 0;
  nanoflann::KNNResultSet<float, std::uint32_t> result(1);
  result.init(&index, &dist2);
  impl_->tree->findNeighbors(result, q.data(), nanoflann::SearchParams());
  return static_cast<int>(index);
}

std::vector<int> KdTree3::nearest(const std::vector<Eigen::Vector3f>& queries) const {
  std::vector<int> out(queries.size());
  parallelFor(
      queries.size(),
      [&](std::size_t b, std::size_t e) {
        for (std::size_t i = b; i < e; ++i)
          out[i] = nearest(queries[i]);
      },
      4096);
  return out;
}

std::size_t KdTree3::size() const {
  return impl_->points.size();
}
const std::vector<Eigen::Vector3f>& KdTree3::points() const {
  return impl_->points;
}

}  // namespace graspscope
