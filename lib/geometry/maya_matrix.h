#pragma once
// Maya's 4×4 matrices (appendix C: .jnt, .mus, .end) and the rigid transforms sinew uses.
//
// Maya writes a matrix row-major for row vectors: a point transforms as p' = p·M, the
// upper-left 3×3 block holds the frame's axes as rows (x axis first), and the translation
// is the last row. sinew's transforms act on column vectors (Eigen): X_WF·p.

#include <array>

#include <Eigen/Geometry>

namespace sinew {

// The 16 numbers of a matrix as the file writes them, row by row.
using MayaMatrix = std::array<double, 16>;

// The transform X_WF (frame F in world W) of a Maya matrix. Its rotation is the nearest
// rotation to the matrix's 3×3 block (exporters write axes with ~1e-8 noise and may carry
// scale); `scale_out`, when given, receives the block's mean axis length.
Eigen::Isometry3d isometry_from_maya(const MayaMatrix& matrix, double* scale_out = nullptr);

// A frame's axis as Maya stores it: row `axis` (0 = x, 1 = y, 2 = z), not normalised.
Eigen::Vector3d maya_axis(const MayaMatrix& matrix, int axis);

// The translation row of a Maya matrix.
Eigen::Vector3d maya_translation(const MayaMatrix& matrix);

}  // namespace sinew
