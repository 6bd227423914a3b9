// graspscope: engine/geometry/kd_tree.h — nearest neighbours in 3-D (nanoflann inside the .cpp).
#pragma once

#include <Eigen/Core>
#include <memory>
#include <vector>

namespace graspscope {

/// A static k-d tree over 3-D points for exact nearest-neighbour queries.
class KdTree3 {
 public:
  explicit KdTree3(std::vector<Eigen::Vector3f> points);
  ~KdTree3();
  KdTree3(KdTree3&&) noexcept;
  KdTree3& operator=(KdTree3&&) noexcept;

  /// Index of the point nearest to `query` (Euclidean); −1 for an empty tree. Between exactly
  /// equidistant points the choice is the tree's (the reference's CUDA knn is no better defined).
  int nearest(const Eigen::Vector3f& query) const;
  /// nearest() for many queries, in parallel; results in query order.
  std::vector<int> nearest(const std::vector<Eigen::Vector3f>& queries) const;
  std::size_t size() const;
  const std::vector<Eigen::Vector3f>& points() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace graspscope
