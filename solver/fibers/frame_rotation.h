// Local orthonormal frames of the rule-based methods (paper Sec. 2.1; Bayer
// et al. 2012): construction from two gradients, rotation by the helix and
// sheetlet angles, unit quaternions and Bayer's bislerp.
#pragma once

#include <deal.II/base/tensor.h>

#include <array>

namespace solver::fibers
{
  /// A frame is a rotation matrix whose columns are its axes:
  /// frame[i][j] is component i of axis j.
  using Frame = dealii::Tensor<2, 3>;

  /// Unit quaternion \f$w + x\,i + y\,j + z\,k\f$, stored as {w, x, y, z}.
  using Quaternion = std::array<double, 4>;

  /**
   * The local frame \f$[\hat e_C, \hat e_L, \hat e_T]\f$ of paper Sec. 2.1:
   * \f$\hat e_T = t/|t|\f$ (transmural, primary),
   * \f$\hat e_L = (l-(l\cdot\hat e_T)\hat e_T)/|\cdot|\f$ (apico-basal) and
   * \f$\hat e_C=\hat e_L\times\hat e_T\f$ (circumferential), a right-handed
   * rotation. Unlike Bayer's `axis`, the transmural direction is kept exact,
   * so that s0 is along \f$\nabla\phi\f$ for beta = 0.
   *
   * If @p apicobasal is (nearly) parallel to @p transmural, the z axis is
   * used instead, then any direction normal to @p transmural.
   *
   * @param[in] apicobasal l, pointing from the apex to the base.
   * @param[in] transmural t, pointing from the endocardium to the epicardium;
   *   nonzero.
   */
  Frame
  local_frame(const dealii::Tensor<1, 3> &apicobasal,
              const dealii::Tensor<1, 3> &transmural);

  /**
   * Rotates a local frame by the helix angle alpha about \f$\hat e_T\f$ and
   * then by the sheetlet angle beta about the new first axis (Bayer's
   * `orient`, Bayer et al. 2012):
   * \f[ Q\begin{pmatrix}\cos\alpha&-\sin\alpha&0\\ \sin\alpha&\cos\alpha&0\\
   *     0&0&1\end{pmatrix}\begin{pmatrix}1&0&0\\0&\cos\beta&\sin\beta\\
   *     0&-\sin\beta&\cos\beta\end{pmatrix}. \f]
   * Column 0 is the fiber \f$f=\cos\alpha\,\hat e_C+\sin\alpha\,\hat e_L\f$,
   * column 2 the sheet \f$s=\cos\beta\,\hat e_T+\sin\beta\,(\hat e_T\times
   * f)\f$.
   *
   * @param[in] alpha, beta [rad]
   */
  Frame
  orient(const Frame &frame, double alpha, double beta);

  /// The unit quaternion of a rotation matrix (Shepperd's branches: the
  /// trace, or the largest diagonal entry), with w >= 0 on the trace branch.
  Quaternion
  rotation_to_quaternion(const Frame &rotation);

  /// The rotation matrix of a quaternion (normalised first).
  Frame
  quaternion_to_rotation(const Quaternion &q);

  /// Hamilton product \f$a\,b\f$.
  Quaternion
  multiply(const Quaternion &a, const Quaternion &b);

  /// Spherical linear interpolation from @p a (t = 0) to @p b (t = 1) on the
  /// shorter arc: b is negated when \f$a\cdot b<0\f$; linear interpolation,
  /// renormalised, when \f$a\cdot b>0.9999\f$.
  Quaternion
  slerp(const Quaternion &a, const Quaternion &b, double t);

  /**
   * Bayer's bidirectional spherical interpolation (Bayer 2012, Sec. 2 and
   * supplement) of unit quaternions: among
   * \f$\{q_a, q_a i, q_a j, q_a k\}\f$ (q_a composed with a rotation by pi
   * about its own 1st, 2nd or 3rd axis, that is with the signs of two of its
   * axes flipped) the one \f$q_m\f$ maximising \f$|q_m\cdot q_b|\f$ is
   * interpolated towards q_b by slerp. The result does not depend on the
   * signs of q_a and q_b.
   */
  Quaternion
  bislerp(const Quaternion &a, const Quaternion &b, double t);

  /// bislerp of two frames (rotation matrices); t = 0 gives @p a up to the
  /// signs of two axes, t = 1 gives @p b.
  Frame
  bislerp(const Frame &a, const Frame &b, double t);
} // namespace solver::fibers
