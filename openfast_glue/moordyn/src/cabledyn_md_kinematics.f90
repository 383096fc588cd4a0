!> Rigid motion of the platform's interface node, below OpenFAST's types: the Coupled points it
!> carries, the rotations it needs and the time interpolation of inputs (OpenFAST's InterpOrder
!> 1 and 2). Plain arrays only, so CI tests it without OpenFAST (docs/openfast.md).
module cabledyn_md_kinematics
  use, intrinsic :: iso_c_binding, only: c_double
  implicit none
  private

  integer, parameter :: dp = c_double

  !> One 6-DOF motion in the global frame (z up): the reference point's position, the rotation
  !> from platform axes to global axes (a vector p in platform axes sits at r + rot p), and the
  !> translational and angular velocity and acceleration (global axes).
  type, public :: cd_md_motion
    real(dp) :: r(3) = 0
    real(dp) :: rot(3, 3) = reshape([1, 0, 0, 0, 1, 0, 0, 0, 1], [3, 3])
    real(dp) :: v(3) = 0, omega(3) = 0, a(3) = 0, alpha(3) = 0
  end type

  public :: rotation_from_platform_angles, skew, cross, rotation_exp, rotation_log
  public :: carry_point, lagrange_weights, interpolate_motion

contains

  !> The rotation (platform axes to global) of OpenFAST's PtfmInit / PlatformPosInit angles
  !> (roll, pitch, yaw in rad) as MoorDyn-F applies them: the transpose of NWTC's
  !> EulerConstructZYX, i.e. R = Rz(yaw) Ry(pitch) Rx(roll).
  pure function rotation_from_platform_angles(theta) result(rot)
    real(dp), intent(in) :: theta(3)
    real(dp) :: rot(3, 3)
    real(dp) :: cx, sx, cy, sy, cz, sz
    cx = cos(theta(1)); sx = sin(theta(1))
    cy = cos(theta(2)); sy = sin(theta(2))
    cz = cos(theta(3)); sz = sin(theta(3))
    rot(1, :) = [cy * cz, sx * sy * cz - sz * cx, sx * sz + sy * cx * cz]
    rot(2, :) = [sz * cy, sx * sy * sz + cx * cz, -sx * cz + sy * sz * cx]
    rot(3, :) = [-sy, sx * cy, cx * cy]
  end function

  !> The matrix of w x (.)
  pure function skew(w) result(s)
    real(dp), intent(in) :: w(3)
    real(dp) :: s(3, 3)
    s(1, :) = [0.0_dp, -w(3), w(2)]
    s(2, :) = [w(3), 0.0_dp, -w(1)]
    s(3, :) = [-w(2), w(1), 0.0_dp]
  end function

  pure function cross(a, b) result(c)
    real(dp), intent(in) :: a(3), b(3)
    real(dp) :: c(3)
    c = [a(2) * b(3) - a(3) * b(2), a(3) * b(1) - a(1) * b(3), a(1) * b(2) - a(2) * b(1)]
  end function

  !> exp([phi]x), Rodrigues' formula; the identity exactly for phi = 0.
  pure function rotation_exp(phi) result(rot)
    real(dp), intent(in) :: phi(3)
    real(dp) :: rot(3, 3), k(3, 3), angle, a, b
    integer :: i
    angle = norm2(phi)
    k = skew(phi)
    if (angle < 1.0e-4_dp) then
      ! Taylor series to the rounding level at this size.
      a = 1 - angle**2 / 6 + angle**4 / 120
      b = 0.5_dp - angle**2 / 24 + angle**4 / 720
    else
      a = sin(angle) / angle
      b = (1 - cos(angle)) / angle**2
    end if
    rot = a * k + b * matmul(k, k)
    do i = 1, 3
      rot(i, i) = rot(i, i) + 1
    end do
  end function

  !> The rotation vector phi with exp([phi]x) = rot, |phi| <= pi.
  pure function rotation_log(rot) result(phi)
    real(dp), intent(in) :: rot(3, 3)
    real(dp) :: phi(3), w(3), c, angle, s
    integer :: i
    w = 0.5_dp * [rot(3, 2) - rot(2, 3), rot(1, 3) - rot(3, 1), rot(2, 1) - rot(1, 2)]
    c = max(-1.0_dp, min(1.0_dp, 0.5_dp * (rot(1, 1) + rot(2, 2) + rot(3, 3) - 1)))
    s = norm2(w)
    angle = atan2(s, c)
    if (angle < 1.0e-4_dp) then
      phi = w * (1 + angle**2 / 6 + 7 * angle**4 / 360)
    else if (angle < 3.0_dp) then
      phi = w * (angle / s)
    else
      ! Near pi the skew part vanishes: take the axis from the symmetric part.
      i = maxloc([rot(1, 1), rot(2, 2), rot(3, 3)], dim=1)
      phi = 0.5_dp * (rot(:, i) + rot(i, :))
      phi(i) = rot(i, i) - c
      phi = phi / norm2(phi)
      if (dot_product(phi, w) < 0) phi = -phi
      phi = angle * phi
    end if
  end function

  !> The motion of a point fixed in platform axes at arm (m): position, velocity, acceleration.
  pure subroutine carry_point(m, arm, x, v, a)
    type(cd_md_motion), intent(in) :: m
    real(dp), intent(in) :: arm(3)
    real(dp), intent(out) :: x(3), v(3), a(3)
    real(dp) :: s(3)
    s = matmul(m%rot, arm)
    x = m%r + s
    v = m%v + cross(m%omega, s)
    a = m%a + cross(m%alpha, s) + cross(m%omega, cross(m%omega, s))
  end subroutine

  !> Lagrange weights of the nodes times(:) at t (1 node: a hold; 2: linear; 3: quadratic), as
  !> OpenFAST's ExtrapInterp1/2. At a node the weights are exactly 1 and 0. ok is false for
  !> coincident nodes or more than 3 of them.
  pure subroutine lagrange_weights(times, t, w, ok)
    real(dp), intent(in) :: times(:), t
    real(dp), intent(out) :: w(size(times))
    logical, intent(out) :: ok
    integer :: i, j, n
    n = size(times)
    w = 0
    ok = n >= 1 .and. n <= 3
    if (.not. ok) return
    do i = 1, n
      w(i) = 1
      do j = 1, n
        if (j == i) cycle
        if (times(i) == times(j)) then
          ok = .false.
          return
        end if
        w(i) = w(i) * (t - times(j)) / (times(i) - times(j))
      end do
    end do
  end subroutine

  !> The motion at t from motions(:) at times(:): Lagrange interpolation of r, v, omega, a,
  !> alpha, and of the rotation as rot_1 exp(sum_k w_k log(rot_1^T rot_k)) (the rotations
  !> relative to the first node are small over a glue step, so no branch of the logarithm is
  !> crossed). Exact at the nodes; exact for a rotation about a fixed axis at an angle that is
  !> a polynomial of the interpolation's order.
  pure subroutine interpolate_motion(motions, times, t, out, ok)
    type(cd_md_motion), intent(in) :: motions(:)
    real(dp), intent(in) :: times(:), t
    type(cd_md_motion), intent(out) :: out
    logical, intent(out) :: ok
    real(dp) :: w(size(times)), phi(3)
    integer :: k
    ok = size(motions) == size(times)
    if (.not. ok) return
    call lagrange_weights(times, t, w, ok)
    if (.not. ok) return
    out%r = 0; out%v = 0; out%omega = 0; out%a = 0; out%alpha = 0
    phi = 0
    do k = 1, size(times)
      out%r = out%r + w(k) * motions(k)%r
      out%v = out%v + w(k) * motions(k)%v
      out%omega = out%omega + w(k) * motions(k)%omega
      out%a = out%a + w(k) * motions(k)%a
      out%alpha = out%alpha + w(k) * motions(k)%alpha
      if (k > 1 .and. w(k) /= 0) &
          phi = phi + w(k) * rotation_log(matmul(transpose(motions(1)%rot), motions(k)%rot))
    end do
    if (all(phi == 0)) then
      out%rot = motions(1)%rot
    else
      out%rot = matmul(motions(1)%rot, rotation_exp(phi))
    end if
  end subroutine

end module cabledyn_md_kinematics
