#include "lib/geometry/maya_matrix.h"

#include <Eigen/SVD>

namespace sinew {

Eigen::Vector3d maya_axis(const MayaMatrix& matrix, int axis) {
  return {matrix[4 * axis], matrix[4 * axis + 1], matrix[4 * axis + 2]};
}

Eigen::Vector3d maya_translation(const MayaMatrix& matrix) {
  return {matrix[12], matrix[13], matrix[14]};
}

Eigen::Isometry3d isometry_from_maya(const MayaMatrix& matrix, double* scale_out) {
  // Row i of the block is axis i, so the column-vector rotation has the axes as columns.
  Eigen::Matrix3d block;
  for (int axis = 0; axis < 3; ++axis) block.col(axis) = maya_axis(matrix, axis);
  if (scale_out) *scale_out = (block.col(0).norm() + block.col(1).norm() + block.col(2).norm()) / 3;
  // Nearest rotation (polar decomposition through the SVD), keeping det = +1.
  Eigen::JacobiSVD<Eigen::Matrix3d> svd(block, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d rotation = svd.matrixU() * svd.matrixV().transpose();
  if (rotation.determinant() < 0) {
    Eigen::Matrix3d flip = Eigen::Matrix3d::Identity();
    flip(2, 2) = -1;
    rotation = svd.matrixU() * flip * svd.matrixV().transpose();
  }
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = rotation;
  X.translation() = maya_translation(matrix);
  return X;
}

}  // namespace sinew
