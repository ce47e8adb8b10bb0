// Quaternions, orient and Bayer's bislerp (Bayer et al. 2012, Ann Biomed
// Eng), and the helix angle.
#include "solver/fibers/fiber_field.h"
#include "solver/fibers/frame_rotation.h"

#include <deal.II/base/numbers.h>

#include <gtest/gtest.h>

#include <cmath>

namespace solver::fibers
{
  namespace
  {
    using dealii::Tensor;
    constexpr double pi = dealii::numbers::PI;

    /// Rotation by @p angle about the unit @p axis (Rodrigues).
    Frame
    rotation(const Tensor<1, 3> &axis_in, const double angle)
    {
      const Tensor<1, 3> axis = axis_in / axis_in.norm();
      Frame              r;
      for (unsigned i = 0; i < 3; ++i)
        for (unsigned j = 0; j < 3; ++j)
          r[i][j] = (i == j ? std::cos(angle) : 0) +
                    (1 - std::cos(angle)) * axis[i] * axis[j];
      r[0][1] -= std::sin(angle) * axis[2];
      r[0][2] += std::sin(angle) * axis[1];
      r[1][0] += std::sin(angle) * axis[2];
      r[1][2] -= std::sin(angle) * axis[0];
      r[2][0] -= std::sin(angle) * axis[1];
      r[2][1] += std::sin(angle) * axis[0];
      return r;
    }

    Tensor<1, 3>
    vector(const double x, const double y, const double z)
    {
      Tensor<1, 3> v;
      v[0] = x;
      v[1] = y;
      v[2] = z;
      return v;
    }

    /// diag(s0, s1, s2): flips the signs of frame axes.
    Frame
    signs(const double s0, const double s1, const double s2)
    {
      Frame d;
      d[0][0] = s0;
      d[1][1] = s1;
      d[2][2] = s2;
      return d;
    }

    double
    distance(const Frame &a, const Frame &b)
    {
      return (a - b).norm();
    }

    /// Rotation angle of a^T b.
    double
    angle_between(const Frame &a, const Frame &b)
    {
      const Frame  r     = dealii::transpose(a) * b;
      const double trace = r[0][0] + r[1][1] + r[2][2];
      return std::acos(std::clamp((trace - 1) / 2, -1.0, 1.0));
    }

    const Frame frame_a = rotation(vector(1, 2, 3), 0.7);
  } // namespace

  TEST(FibersFrameRotation, QuaternionRoundTripOnEveryBranch)
  {
    // Trace > 0, then rotations by pi about x, y, z (largest-diagonal
    // branches), then a generic one.
    for (const Frame &r : {frame_a,
                           rotation(vector(1, 0, 0), pi),
                           rotation(vector(0, 1, 0), pi),
                           rotation(vector(0, 0, 1), pi),
                           rotation(vector(1, -1, 0.3), 2.9)})
      EXPECT_LT(distance(quaternion_to_rotation(rotation_to_quaternion(r)), r),
                1e-12);
  }

  TEST(FibersFrameRotation, RightMultiplicationByUnitsFlipsTwoAxes)
  {
    const Quaternion q = rotation_to_quaternion(frame_a);
    EXPECT_LT(distance(quaternion_to_rotation(multiply(q, {{0, 1, 0, 0}})),
                       frame_a * signs(1, -1, -1)),
              1e-12);
    EXPECT_LT(distance(quaternion_to_rotation(multiply(q, {{0, 0, 1, 0}})),
                       frame_a * signs(-1, 1, -1)),
              1e-12);
    EXPECT_LT(distance(quaternion_to_rotation(multiply(q, {{0, 0, 0, 1}})),
                       frame_a * signs(-1, -1, 1)),
              1e-12);
  }

  TEST(FibersBislerp, EndpointsForNearbyFrames)
  {
    const Frame b = frame_a * rotation(vector(0.2, 1, -0.5), 0.5);
    EXPECT_LT(distance(bislerp(frame_a, b, 0), frame_a), 1e-12);
    EXPECT_LT(distance(bislerp(frame_a, b, 1), b), 1e-12);
    // Halfway is half the rotation.
    EXPECT_NEAR(angle_between(frame_a, bislerp(frame_a, b, 0.5)), 0.25, 1e-12);
  }

  TEST(FibersBislerp, EndpointsUpToAxisSignsForDistantFrames)
  {
    const Frame b = rotation(vector(-1, 0.4, 2), 2.5);
    EXPECT_LT(distance(bislerp(frame_a, b, 1), b), 1e-12);
    const Frame start = dealii::transpose(frame_a) * bislerp(frame_a, b, 0);
    for (unsigned i = 0; i < 3; ++i)
      EXPECT_NEAR(std::abs(start[i][i]), 1, 1e-12);
  }

  TEST(FibersBislerp, IdentityForEqualFrames)
  {
    for (const double t : {0.0, 0.25, 0.5, 0.75, 1.0})
      EXPECT_LT(distance(bislerp(frame_a, frame_a, t), frame_a), 1e-12)
        << "t = " << t;
  }

  TEST(FibersBislerp, IndependentOfQuaternionSigns)
  {
    const Quaternion qa = rotation_to_quaternion(frame_a);
    const Quaternion qb =
      rotation_to_quaternion(frame_a * rotation(vector(1, 1, 0), 1.1));
    const auto negated = [](Quaternion q) {
      for (double &component : q)
        component = -component;
      return q;
    };
    for (const double t : {0.0, 0.3, 0.8, 1.0})
      {
        const Frame reference = quaternion_to_rotation(bislerp(qa, qb, t));
        EXPECT_LT(distance(quaternion_to_rotation(bislerp(negated(qa), qb, t)),
                           reference),
                  1e-12);
        EXPECT_LT(distance(quaternion_to_rotation(bislerp(qa, negated(qb), t)),
                           reference),
                  1e-12);
        EXPECT_LT(distance(quaternion_to_rotation(
                             bislerp(negated(qa), negated(qb), t)),
                           reference),
                  1e-12);
      }
  }

  TEST(FibersBislerp, ChoosesTheAxisFlipNearestTheTarget)
  {
    // B is A with two axes reversed (q_a i, q_a j, q_a k, Bayer 2012), then
    // turned by 0.4 rad: bislerp rotates by 0.4 rad at most, never by ~pi.
    const Frame turn = rotation(vector(0.3, -1, 0.6), 0.4);
    for (const Frame &flip :
         {signs(1, -1, -1), signs(-1, 1, -1), signs(-1, -1, 1)})
      {
        const Frame b = frame_a * flip * turn;
        EXPECT_LT(distance(bislerp(frame_a, frame_a * flip, 0.5),
                           frame_a * flip),
                  1e-12);
        EXPECT_LT(distance(bislerp(frame_a, b, 0), frame_a * flip), 1e-12);
        EXPECT_NEAR(angle_between(frame_a * flip, bislerp(frame_a, b, 0.5)),
                    0.2,
                    1e-12);
        EXPECT_LT(distance(bislerp(frame_a, b, 1), b), 1e-12);
      }
  }

  TEST(FibersFrameRotation, OrientRotatesFiberAndSheet)
  {
    // Local frame on the x = r side of an LV: transmural +x, long axis +z.
    const Frame        local = local_frame(vector(0.1, 0, 1), vector(1, 0, 0));
    const double       alpha = 1.0, beta = 0.3;
    const Frame        q   = orient(local, alpha, beta);
    const Tensor<1, 3> e_c = vector(0, 1, 0), e_l = vector(0, 0, 1),
                       e_t = vector(1, 0, 0);
    Tensor<1, 3> fiber, sheet;
    for (unsigned i = 0; i < 3; ++i)
      {
        fiber[i] = q[i][0];
        sheet[i] = q[i][2];
      }
    EXPECT_LT((fiber - (std::cos(alpha) * e_c + std::sin(alpha) * e_l)).norm(),
              1e-14);
    EXPECT_LT((sheet - (std::cos(beta) * e_t +
                        std::sin(beta) * dealii::cross_product_3d(e_t, fiber)))
                .norm(),
              1e-14);
    EXPECT_NEAR(helix_angle(fiber, e_t, e_l), alpha, 1e-14);
    EXPECT_NEAR(helix_angle(-fiber, e_t, e_l), alpha, 1e-14);
  }

  TEST(FibersHelixAngle, RightHandedHelixIsPositive)
  {
    // A right-handed helix (cos s, sin s, s) about +z, at (1, 0, 0): tangent
    // (0, 1, 1), 45 degrees.
    EXPECT_NEAR(helix_angle(vector(0, 1, 1), vector(1, 0, 0), vector(0, 0, 1)),
                pi / 4,
                1e-14);
    EXPECT_NEAR(helix_angle(vector(0, 1, -1), vector(1, 0, 0), vector(0, 0, 1)),
                -pi / 4,
                1e-14);
    // Longitudinal fibers are +90 degrees, never -90.
    EXPECT_NEAR(helix_angle(vector(0, 0, -1), vector(1, 0, 0), vector(0, 0, 1)),
                pi / 2,
                1e-14);
  }
} // namespace solver::fibers
