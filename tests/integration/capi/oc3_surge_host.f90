! A Fortran 2008 host of the core C ABI through the cabledyn_capi module: the OC3-like example
! (deck without its motionFile) under 600 s of the example's prescribed surge, its fairlead
! loads compared with those the C++ core wrote (oc3_surge_reference) to 1e-12 relative.
! usage: oc3_surge_host_fortran <deck> <reference file>
program oc3_surge_host_fortran
  use, intrinsic :: iso_c_binding, only: c_ptr, c_int, c_double, c_bool, c_null_ptr
  use cabledyn_capi
  implicit none
  integer, parameter :: n_steps = 6000, n_dof = 18
  real(c_double), parameter :: dt = 0.1_c_double
  integer, parameter :: fairlead_blocks(3) = [1, 3, 5]
  type(c_ptr) :: handle
  integer(c_int) :: status, n, iterations
  logical(c_bool) :: converged, stalled
  real(c_double) :: q0(n_dof), q(n_dof), v(n_dof), a(n_dof), loads(n_dof), expected(9)
  real(c_double) :: x, vx, ax, worst, scale
  character(len=1024) :: deck, reference
  integer :: k, b, c, unit, io

  if (command_argument_count() /= 2) stop 2
  call get_command_argument(1, deck)
  call get_command_argument(2, reference)
  if (CableDyn_GetAbiMinor() < 2) stop 1
  open (newunit=unit, file=trim(reference), status='old', action='read', iostat=io)
  if (io /= 0) stop 1

  handle = c_null_ptr
  call CableDyn_Create(handle, status)
  if (.not. cabledyn_check(status, handle, "CableDyn_Create")) stop 1
  call cabledyn_init_deck(handle, trim(deck), status)
  if (.not. cabledyn_check(status, handle, "CableDyn_InitDeck")) stop 1
  n = CableDyn_NCoupledDOF(handle, status)
  if (n /= n_dof) stop 1
  call CableDyn_GetCoupledMotion(handle, q0, v, a, n, status)
  if (.not. cabledyn_check(status, handle, "CableDyn_GetCoupledMotion")) stop 1
  q = q0

  worst = 0
  do k = 1, n_steps
    call surge(k * dt, x, vx, ax)
    do b = 1, 3
      q(3 * fairlead_blocks(b) + 1) = q0(3 * fairlead_blocks(b) + 1) + x
      v(3 * fairlead_blocks(b) + 1) = vx
      a(3 * fairlead_blocks(b) + 1) = ax
    end do
    call CableDyn_Step(handle, dt, q, v, a, n, converged, stalled, iterations, status)
    if (.not. cabledyn_check(status, handle, "CableDyn_Step")) stop 1
    call CableDyn_CalcOutput(handle, loads, n, status)
    if (.not. cabledyn_check(status, handle, "CableDyn_CalcOutput")) stop 1
    read (unit, *, iostat=io) expected
    if (io /= 0) stop 1
    do b = 1, 3
      scale = maxval(abs(expected(3 * b - 2:3 * b)))
      do c = 1, 3
        worst = max(worst, abs(loads(3 * fairlead_blocks(b) + c) - expected(3 * (b - 1) + c)) / scale)
      end do
    end do
  end do
  close (unit)
  call CableDyn_Close(handle, status)
  write (*, '(a, i0, a, es10.3)') "oc3 surge Fortran host: ", n_steps, &
      " steps, largest relative fairlead-load difference from the core ", worst
  if (worst > 1.0e-12_c_double) stop 1

contains

  ! x(t) = A r(t) sin(w t), the quintic ramp r over the first period (make_motion.py).
  subroutine surge(t, x, v, a)
    real(c_double), intent(in) :: t
    real(c_double), intent(out) :: x, v, a
    real(c_double), parameter :: amplitude = 5, period = 12
    real(c_double) :: w, s, r, dr, ddr, sn, cs
    w = 2 * acos(-1.0_c_double) / period
    s = min(max(t / period, 0.0_c_double), 1.0_c_double)
    r = 1; dr = 0; ddr = 0
    if (s < 1) then
      r = s**3 * (10 - 15 * s + 6 * s * s)
      dr = 30 * s * s * (1 - s)**2 / period
      ddr = 60 * s * (1 - s) * (1 - 2 * s) / period**2
    end if
    sn = sin(w * t); cs = cos(w * t)
    x = amplitude * r * sn
    v = amplitude * (dr * sn + r * w * cs)
    a = amplitude * (ddr * sn + 2 * dr * w * cs - r * w * w * sn)
  end subroutine

end program oc3_surge_host_fortran
