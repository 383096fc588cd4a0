! OpenFAST's calling sequence replayed on the mooring adapter's core (openfast_glue/moordyn,
! docs/openfast.md) with the OC3-like example deck (without its motionFile): init, CalcOutput
! at t0, then UpdateStates/CalcOutput pairs with one correction each step (a predictor with
! perturbed inputs, then the state copied back and the step re-run), a checkpoint and restart
! in the middle (a core whose handle this process did not create), InterpOrder 1 and 2.
! Independent references: the core C ABI driven directly (Step + CalcOutput with the same
! closed-form platform motion, its sums done here), closed forms of the step rule and of the
! interpolation, central differences of CalcOutput for dY/du.
! usage: md_core_replay_test <deck without motionFile>
program md_core_replay_test
  use md_test_checks, only: check, finish
  use, intrinsic :: iso_c_binding, only: c_ptr, c_null_ptr, c_int, c_int8_t, c_double, c_bool
  use cabledyn_capi
  use cabledyn_md_kinematics
  use cabledyn_md_deck, only: cd_md_choose_step
  use cabledyn_md_core
  implicit none
  integer, parameter :: dp = c_double
  ! The deck's fairleads (points 2, 4, 6) in platform axes, the example's environment.
  real(dp), parameter :: fairleads(3, 3) = reshape([-5.2_dp, 0.0_dp, -70.0_dp, &
      2.6_dp, 4.50333210_dp, -70.0_dp, 2.6_dp, -4.50333210_dp, -70.0_dp], [3, 3])
  integer, parameter :: fairlead_blocks(3) = [2, 4, 6]
  character(len=1024) :: deck

  if (command_argument_count() /= 1) stop 2
  call get_command_argument(1, deck)

  call test_step_choice()
  call test_interpolation()
  call test_replay(interp_order=1, dt_glue=0.1_dp)
  call test_replay(interp_order=2, dt_glue=0.1_dp)
  call test_held_loads_between_commits()
  call test_jacobian()
  call test_refusals()
  call test_state_as_values()
  call test_channels()

  call finish("md_core_replay_test")

contains

  ! ---- the step rule: largest multiple of DT not above dtM, 0.1 s by default ------------------
  subroutine test_step_choice()
    ! DT, deck dtM (0: none), expected multiple, expected warning
    real(dp), parameter :: cases(4, 9) = reshape([ &
        0.025_dp, 0.025_dp, 1.0_dp, 0.0_dp, &  ! dtM = DT: every glue step
        0.01_dp, 0.025_dp, 2.0_dp, 1.0_dp, &   ! not a multiple: 0.02 and a warning
        0.05_dp, 0.01_dp, 1.0_dp, 0.0_dp, &    ! dtM < DT: DT
        0.025_dp, 0.0_dp, 4.0_dp, 0.0_dp, &    ! no dtM: 0.1 s
        0.03_dp, 0.0_dp, 3.0_dp, 0.0_dp, &     ! no dtM: 0.09 s
        0.04_dp, 0.0_dp, 2.0_dp, 0.0_dp, &     ! no dtM: 0.08 s, not 0.12
        0.1_dp, 0.3_dp, 3.0_dp, 0.0_dp, &      ! 0.3 / 0.1 = 2.9999999999999996 in doubles
        0.0125_dp, 0.1_dp, 8.0_dp, 0.0_dp, &
        0.01_dp, 0.1_dp, 10.0_dp, 0.0_dp], [4, 9])
    integer :: k, n_sub
    real(dp) :: dt_cd
    character(len=:), allocatable :: note
    logical :: warn, ok
    character(len=80) :: label
    do k = 1, size(cases, 2)
      call cd_md_choose_step(cases(1, k), cases(2, k) > 0, cases(2, k), n_sub, dt_cd, note, warn, ok)
      write (label, '("step rule DT ", es9.2, " dtM ", es9.2)') cases(1, k), cases(2, k)
      call check(ok .and. n_sub == nint(cases(3, k)), trim(label) // ": multiple")
      call check(abs(dt_cd - cases(3, k) * cases(1, k)) <= 1.0e-15_dp, trim(label) // ": step")
      call check(warn .eqv. (cases(4, k) > 0), trim(label) // ": warning")
    end do
    call cd_md_choose_step(0.025_dp, .false., 0.0_dp, n_sub, dt_cd, note, warn, ok)
    call check(note == "CableDyn time step dtM = 1.00000E-01 s (4 x glue DT; the default )", &
               "step rule console text: " // note)
    call cd_md_choose_step(0.0_dp, .true., 0.1_dp, n_sub, dt_cd, note, warn, ok)
    call check(.not. ok, "step rule refuses DT = 0")
  end subroutine

  ! ---- time interpolation of inputs (OpenFAST's InterpOrder 1 and 2) -------------------------
  subroutine test_interpolation()
    type(cd_md_motion) :: nodes(3), out, exact
    real(dp) :: times(3), t, worst, err1
    logical :: ok
    integer :: k
    times = [2.0_dp, 1.9_dp, 1.8_dp] ! OpenFAST's order: newest first
    do k = 1, 3
      nodes(k) = quadratic_motion(times(k))
    end do
    ! Quadratic inputs, order 2: exact at any time (inside and extrapolated).
    worst = 0
    do k = 0, 10
      t = 1.75_dp + 0.03_dp * k
      call interpolate_motion(nodes, times, t, out, ok)
      exact = quadratic_motion(t)
      worst = max(worst, motion_difference(out, exact))
    end do
    call check(ok .and. worst < 1.0e-12_dp, "order-2 interpolation of quadratic motion is exact")
    ! Order 1 on the same motion: the error is c2 (t - t1)(t - t2) for each quadratic component.
    t = 1.93_dp
    call interpolate_motion(nodes(1:2), times(1:2), t, out, ok)
    exact = quadratic_motion(t)
    err1 = out%r(1) - exact%r(1)
    call check(ok .and. abs(err1 + 0.7_dp * (t - times(1)) * (t - times(2))) < 1.0e-13_dp, &
               "order-1 interpolation error is the closed form -c2 (t - t1)(t - t2)")
    ! At a node the interpolated motion is that node's, bit for bit.
    call interpolate_motion(nodes, times, times(1), out, ok)
    call check(all(out%r == nodes(1)%r) .and. all(out%rot == nodes(1)%rot) .and. all(out%v == nodes(1)%v) &
               .and. all(out%alpha == nodes(1)%alpha), "interpolation at the newest node is bit-exact")
    ! PtfmInit angles: yaw turns +x toward +y, pitch turns +z toward +x, roll turns +y toward +z.
    call check(maxval(abs(matmul(rotation_from_platform_angles([0.0_dp, 0.0_dp, 0.3_dp]), [1.0_dp, 0.0_dp, 0.0_dp]) &
                          - [cos(0.3_dp), sin(0.3_dp), 0.0_dp])) < 1.0e-15_dp, "PtfmInit yaw")
    call check(maxval(abs(matmul(rotation_from_platform_angles([0.0_dp, 0.3_dp, 0.0_dp]), [0.0_dp, 0.0_dp, 1.0_dp]) &
                          - [sin(0.3_dp), 0.0_dp, cos(0.3_dp)])) < 1.0e-15_dp, "PtfmInit pitch")
    call check(maxval(abs(matmul(rotation_from_platform_angles([0.3_dp, 0.0_dp, 0.0_dp]), [0.0_dp, 1.0_dp, 0.0_dp]) &
                          - [0.0_dp, cos(0.3_dp), sin(0.3_dp)])) < 1.0e-15_dp, "PtfmInit roll")
    ! Yaw-pitch-roll order: R = Rz Ry Rx, so roll acts first (in platform axes).
    call check(maxval(abs(rotation_from_platform_angles([0.1_dp, 0.2_dp, 0.3_dp]) - &
                          matmul(rotation_exp([0.0_dp, 0.0_dp, 0.3_dp]), matmul(rotation_exp([0.0_dp, 0.2_dp, 0.0_dp]), &
                          rotation_exp([0.1_dp, 0.0_dp, 0.0_dp]))))) < 1.0e-15_dp, "PtfmInit is Rz Ry Rx")
    call interpolate_motion(nodes(1:2), [1.0_dp, 1.0_dp], 1.0_dp, out, ok)
    call check(.not. ok, "coincident input times are refused")
  end subroutine

  pure function quadratic_motion(t) result(m)
    real(dp), intent(in) :: t
    type(cd_md_motion) :: m
    real(dp), parameter :: axis(3) = [0.3_dp, -0.4_dp, 0.8660254037844386_dp]
    real(dp) :: beta
    m%r = [1.0_dp + 2.0_dp * t + 0.7_dp * t * t, -0.5_dp * t + 0.2_dp * t * t, 3.0_dp - 0.1_dp * t * t]
    m%v = [2.0_dp + 1.4_dp * t, -0.5_dp + 0.4_dp * t, -0.2_dp * t]
    m%a = [1.4_dp, 0.4_dp, -0.2_dp]
    beta = 0.2_dp + 0.05_dp * t - 0.03_dp * t * t
    m%rot = matmul(rotation_exp(beta * axis / norm2(axis)), rotation_from_platform_angles([0.1_dp, -0.2_dp, 0.3_dp]))
    m%omega = (0.05_dp - 0.06_dp * t) * axis / norm2(axis)
    m%alpha = -0.06_dp * axis / norm2(axis)
  end function

  real(dp) function motion_difference(a, b)
    type(cd_md_motion), intent(in) :: a, b
    motion_difference = max(maxval(abs(a%r - b%r)), maxval(abs(a%rot - b%rot)), maxval(abs(a%v - b%v)), &
                            maxval(abs(a%omega - b%omega)), maxval(abs(a%a - b%a)), maxval(abs(a%alpha - b%alpha)))
  end function

  ! ---- the platform motion of the replays: surge, sway, heave and a rotation about a fixed
  ! axis, all behind the quintic ramp of the example (examples/oc3_spar_surge/make_motion.py).
  function platform_motion(t) result(m)
    real(dp), intent(in) :: t
    type(cd_md_motion) :: m
    real(dp), parameter :: period = 12, amplitude(3) = [5.0_dp, 1.0_dp, 0.5_dp], beta_amplitude = 0.02_dp
    real(dp), parameter :: axis(3) = [0.2_dp, 0.9_dp, 0.3_dp] / norm2([0.2_dp, 0.9_dp, 0.3_dp])
    real(dp) :: x, v, a, beta, dbeta, ddbeta
    integer :: c
    do c = 1, 3
      call ramped_sine(t, period, c * 0.4_dp, x, v, a)
      m%r(c) = amplitude(c) * x
      m%v(c) = amplitude(c) * v
      m%a(c) = amplitude(c) * a
    end do
    call ramped_sine(t, period, 1.0_dp, beta, dbeta, ddbeta)
    m%rot = rotation_exp(beta_amplitude * beta * axis)
    m%omega = beta_amplitude * dbeta * axis
    m%alpha = beta_amplitude * ddbeta * axis
  end function

  subroutine ramped_sine(t, period, phase, x, v, a)
    real(dp), intent(in) :: t, period, phase
    real(dp), intent(out) :: x, v, a
    real(dp) :: w, s, r, dr, ddr, sn, cs
    w = 2 * acos(-1.0_dp) / period
    s = min(max(t / period, 0.0_dp), 1.0_dp)
    r = 1; dr = 0; ddr = 0
    if (s < 1) then
      r = s**3 * (10 - 15 * s + 6 * s * s)
      dr = 30 * s * s * (1 - s)**2 / period
      ddr = 60 * s * (1 - s) * (1 - 2 * s) / period**2
    end if
    sn = sin(w * t + phase); cs = cos(w * t + phase)
    x = r * sn
    v = dr * sn + r * w * cs
    a = ddr * sn + 2 * dr * w * cs - r * w * w * sn
  end subroutine

  !> A predictor's input: the true motion with deliberate errors.
  function predicted(t) result(m)
    real(dp), intent(in) :: t
    type(cd_md_motion) :: m
    m = platform_motion(t)
    m%r = m%r + [0.02_dp, -0.01_dp, 0.005_dp]
    m%v = m%v + 0.01_dp
    m%rot = matmul(rotation_exp([1.0e-4_dp, 0.0_dp, -2.0e-4_dp]), m%rot)
  end function

  function host_settings(dt_glue, t_max) result(host)
    real(dp), intent(in) :: dt_glue, t_max
    type(cd_md_host) :: host
    host%g = 9.80665_dp
    host%rho_w = 1025
    host%water_depth = 320
    host%dt_glue = dt_glue
    host%t_max = t_max
  end function

  !> The direct ABI reference: a handle of the deck stepped with the fairleads at the platform
  !> motion (x = r + R p written out here), its force and moment summed here.
  subroutine direct_loads(handle, q, v, a, dt, m, force, moment)
    type(c_ptr), intent(in) :: handle
    real(dp), intent(inout) :: q(:), v(:), a(:)
    real(dp), intent(in) :: dt
    type(cd_md_motion), intent(in) :: m
    real(dp), intent(out) :: force(3), moment(3)
    real(dp) :: loads(size(q)), s(3)
    logical(c_bool) :: converged, stalled
    integer(c_int) :: status, n_iter
    integer :: i, b
    do i = 1, 3
      b = fairlead_blocks(i)
      s = matmul(m%rot, fairleads(:, i))
      q(3 * b - 2:3 * b) = m%r + s
      v(3 * b - 2:3 * b) = m%v + cross(m%omega, s)
      a(3 * b - 2:3 * b) = m%a + cross(m%alpha, s) + cross(m%omega, cross(m%omega, s))
    end do
    call CableDyn_Step(handle, dt, q, v, a, size(q), converged, stalled, n_iter, status)
    call check(status == CD_C_OK .and. converged, "direct ABI step")
    call CableDyn_CalcOutput(handle, loads, size(q), status)
    force = 0
    moment = 0
    do i = 1, 3
      b = fairlead_blocks(i)
      force = force + loads(3 * b - 2:3 * b)
      moment = moment + cross(matmul(m%rot, fairleads(:, i)), loads(3 * b - 2:3 * b))
    end do
  end subroutine

  ! ---- OpenFAST's sequence: init, CalcOutput(t0), then per step a predictor UpdateStates/
  ! CalcOutput and a correction (state copied back, step re-run) ------------------------------
  !> The deck's OUTPUTS channels for OpenFAST's WriteOutput: names and units in deck order, and
  !> FairTen1 at t0 equal to the magnitude of the direct ABI's load at line 1's fairlead block
  !> (an independent path: the coupled loads, at rest, carry no end inertia).
  subroutine test_channels()
    type(cd_md_core) :: core
    integer(c_int8_t), allocatable :: x(:)
    real(dp) :: force(3), moment(3), values(6), fairlead
    real(dp), allocatable :: q(:), v(:), a(:), loads(:)
    character(len=20) :: name, unit
    type(c_ptr) :: direct
    integer(c_int) :: status, n
    integer :: err_stat
    character(len=:), allocatable :: err_msg

    call cd_md_init(core, trim(deck), host_settings(0.1_dp, 3.0_dp), x, err_stat, err_msg)
    call check(err_stat == CD_MD_OK, "channels: init: " // err_msg)
    if (err_stat /= CD_MD_OK) return
    call check(cd_md_channel_count(core) == 6, "channels: the deck's six OUTPUTS channels")
    call cd_md_channel_info(core, 1, name, unit, err_stat, err_msg)
    call check(err_stat == CD_MD_OK .and. name == "FairTen1" .and. unit == "(N)", "channels: FairTen1 (N) first")
    call cd_md_channel_info(core, 5, name, unit, err_stat, err_msg)
    call check(err_stat == CD_MD_OK .and. name == "FairIncl1" .and. unit == "(deg)", "channels: FairIncl1 (deg) fifth")
    call cd_md_channel_info(core, 7, name, unit, err_stat, err_msg)
    call check(err_stat /= CD_MD_OK .and. index(err_msg, "out of range") > 0, "channels: index 7 refused by name")
    call cd_md_calc_output(core, 0.0_dp, platform_motion(0.0_dp), x, force, moment, err_stat, err_msg)
    call cd_md_channel_values(core, values, err_stat, err_msg)
    call check(err_stat == CD_MD_OK, "channels: values: " // err_msg)

    direct = c_null_ptr
    call CableDyn_Create(direct, status)
    call cabledyn_init_deck(direct, trim(deck), status)
    n = CableDyn_NCoupledDOF(direct, status)
    allocate(q(n), v(n), a(n), loads(n))
    call CableDyn_CalcOutput(direct, loads, n, status)
    fairlead = norm2(loads(3 * fairlead_blocks(1) - 2:3 * fairlead_blocks(1)))
    write (*, '(a, es16.9, a, es16.9, a)') "channels: FairTen1 ", values(1), " N, direct fairlead load ", fairlead, " N"
    call check(abs(values(1) - fairlead) <= 1.0e-9_dp * fairlead, "channels: FairTen1 is the fairlead load at t0")
    call CableDyn_Close(direct, status)
    call cd_md_end(core)
  end subroutine

  subroutine test_replay(interp_order, dt_glue)
    integer, intent(in) :: interp_order
    real(dp), intent(in) :: dt_glue
    integer, parameter :: n_steps = 300, restart_step = 150
    type(cd_md_core) :: core, restarted
    integer(c_int8_t), allocatable :: x_curr(:), x_pred(:), x_saved(:), x_restarted(:)
    type(cd_md_motion) :: inputs(interp_order + 1)
    real(dp) :: times(interp_order + 1), force(3), moment(3), ref_force(3), ref_moment(3)
    real(dp) :: history(6, n_steps), worst, t
    real(dp), allocatable :: q(:), v(:), a(:)
    type(c_ptr) :: direct
    integer(c_int) :: status, n
    integer :: err_stat, step
    character(len=:), allocatable :: err_msg
    character(len=40) :: label
    logical :: bit_exact_restart

    write (label, '("replay InterpOrder ", i0)') interp_order
    call cd_md_init(core, trim(deck), host_settings(dt_glue, n_steps * dt_glue), x_curr, err_stat, err_msg)
    call check(err_stat == CD_MD_OK, trim(label) // ": init: " // err_msg)
    if (err_stat /= CD_MD_OK) return
    call check(core%n_sub == 1, trim(label) // ": deck dtM 0.1 with DT 0.1 steps every glue step")

    direct = c_null_ptr
    call CableDyn_Create(direct, status)
    call cabledyn_init_deck(direct, trim(deck), status)
    n = CableDyn_NCoupledDOF(direct, status)
    allocate(q(n), v(n), a(n))
    call CableDyn_GetCoupledMotion(direct, q, v, a, n, status)

    ! t0: the static state's loads (with the platform at rest) against the direct ABI's.
    call cd_md_calc_output(core, 0.0_dp, platform_motion(0.0_dp), x_curr, force, moment, err_stat, err_msg)
    call check(err_stat == CD_MD_OK, trim(label) // ": CalcOutput at t0: " // err_msg)

    worst = 0
    do step = 0, n_steps - 1
      t = step * dt_glue
      if (step == restart_step) then
        ! OpenFAST's checkpoint keeps the adapter's data and x%states; a restart restores them
        ! in a new process, where the handle value means nothing (token 0: not ours).
        x_saved = x_curr
        restarted = core
        restarted%token = 0
      end if
      call fill_inputs(step, dt_glue, inputs, times, predictor=.true.)
      x_pred = x_curr
      call cd_md_update_states(core, t, step, inputs, times, x_pred, err_stat, err_msg)
      call check(err_stat == CD_MD_OK, trim(label) // ": predictor UpdateStates: " // err_msg)
      call cd_md_calc_output(core, times(1), inputs(1), x_pred, force, moment, err_stat, err_msg)
      ! Correction: the state copied back from the current one, the step re-run.
      call fill_inputs(step, dt_glue, inputs, times, predictor=.false.)
      x_pred = x_curr
      call cd_md_update_states(core, t, step, inputs, times, x_pred, err_stat, err_msg)
      call check(err_stat == CD_MD_OK, trim(label) // ": corrected UpdateStates: " // err_msg)
      call cd_md_calc_output(core, times(1), inputs(1), x_pred, force, moment, err_stat, err_msg)
      call check(err_stat == CD_MD_OK, trim(label) // ": CalcOutput: " // err_msg)
      x_curr = x_pred
      history(:, step + 1) = [force, moment]
      call direct_loads(direct, q, v, a, dt_glue, platform_motion((step + 1) * dt_glue), ref_force, ref_moment)
      worst = max(worst, maxval(abs([force - ref_force, moment - ref_moment]) / &
                                [spread(maxval(abs(ref_force)), 1, 3), spread(maxval(abs(ref_moment)), 1, 3)]))
    end do
    call check(cd_md_committed_step(x_curr) == n_steps, trim(label) // ": committed step count")
    write (*, '(a, ": ", i0, " steps with a correction each, largest relative load difference from ", &
              &"the direct ABI ", es10.3)') trim(label), n_steps, worst
    call check(worst <= 1.0e-12_dp, trim(label) // ": loads equal the direct ABI's to 1e-12")

    ! The restart: the same inputs (corrections included) from the saved state.
    bit_exact_restart = .true.
    allocate(x_restarted, source=x_saved)
    do step = restart_step, n_steps - 1
      t = step * dt_glue
      call fill_inputs(step, dt_glue, inputs, times, predictor=.true.)
      x_pred = x_restarted
      call cd_md_update_states(restarted, t, step, inputs, times, x_pred, err_stat, err_msg)
      call fill_inputs(step, dt_glue, inputs, times, predictor=.false.)
      x_pred = x_restarted
      call cd_md_update_states(restarted, t, step, inputs, times, x_pred, err_stat, err_msg)
      call check(err_stat == CD_MD_OK, trim(label) // ": UpdateStates after restart: " // err_msg)
      call cd_md_calc_output(restarted, times(1), inputs(1), x_pred, force, moment, err_stat, err_msg)
      x_restarted = x_pred
      bit_exact_restart = bit_exact_restart .and. all([force, moment] == history(:, step + 1))
    end do
    call check(bit_exact_restart, trim(label) // ": loads after the restart are bit-identical")
    call check(size(x_restarted) == size(x_curr), trim(label) // ": state sizes after the restart")
    if (size(x_restarted) == size(x_curr)) &
        call check(all(x_restarted == x_curr), trim(label) // ": final state bit-identical after the restart")
    call check(.not. c_associated_equal(restarted%handle, core%handle), &
               trim(label) // ": the restarted core built its own handle")

    ! Without predictors: the same final state, bit for bit (corrections leave no trace).
    call check(final_state_without_corrections(interp_order, dt_glue, n_steps, x_curr), &
               trim(label) // ": corrections leave the state bit-identical to single steps")
    call cd_md_end(core)
    call cd_md_end(restarted)
    call CableDyn_Close(direct, status)
  end subroutine

  logical function c_associated_equal(a, b)
    use, intrinsic :: iso_c_binding, only: c_associated
    type(c_ptr), intent(in) :: a, b
    c_associated_equal = c_associated(a, b)
  end function

  logical function final_state_without_corrections(interp_order, dt_glue, n_steps, expected)
    integer, intent(in) :: interp_order, n_steps
    real(dp), intent(in) :: dt_glue
    integer(c_int8_t), intent(in) :: expected(:)
    type(cd_md_core) :: core
    integer(c_int8_t), allocatable :: x(:)
    type(cd_md_motion) :: inputs(interp_order + 1)
    real(dp) :: times(interp_order + 1)
    integer :: err_stat, step
    character(len=:), allocatable :: err_msg
    call cd_md_init(core, trim(deck), host_settings(dt_glue, n_steps * dt_glue), x, err_stat, err_msg)
    do step = 0, n_steps - 1
      call fill_inputs(step, dt_glue, inputs, times, predictor=.false.)
      call cd_md_update_states(core, step * dt_glue, step, inputs, times, x, err_stat, err_msg)
    end do
    final_state_without_corrections = size(x) == size(expected)
    if (final_state_without_corrections) final_state_without_corrections = all(x == expected)
    call cd_md_end(core)
  end function

  !> OpenFAST's input arrays for UpdateStates at glue step n (t = n DT -> (n + 1) DT): the
  !> newest input at (n + 1) DT (the predictor's or the corrected one), then those at n DT and
  !> (n - 1) DT; times as OpenFAST computes them, t_initial + n DT.
  subroutine fill_inputs(n, dt, inputs, times, predictor)
    integer, intent(in) :: n
    real(dp), intent(in) :: dt
    type(cd_md_motion), intent(out) :: inputs(:)
    real(dp), intent(out) :: times(:)
    logical, intent(in) :: predictor
    integer :: k
    do k = 1, size(inputs)
      times(k) = (n + 2 - k) * dt
      inputs(k) = platform_motion(times(k))
    end do
    if (predictor) inputs(1) = predicted(times(1))
  end subroutine

  ! ---- DT 0.05 with the deck's dtM 0.1: a commit every second glue step, loads held between ---
  subroutine test_held_loads_between_commits()
    integer, parameter :: n_glue = 40
    real(dp), parameter :: dt_glue = 0.05_dp
    type(cd_md_core) :: core
    integer(c_int8_t), allocatable :: x(:), x_before(:)
    type(cd_md_motion) :: inputs(2)
    real(dp) :: times(2), force(3), moment(3), held(6), ref_force(3), ref_moment(3), worst
    real(dp), allocatable :: q(:), v(:), a(:)
    type(c_ptr) :: direct
    integer(c_int) :: status, n
    integer :: err_stat, step, k
    character(len=:), allocatable :: err_msg
    logical :: held_exact, unchanged

    call cd_md_init(core, trim(deck), host_settings(dt_glue, n_glue * dt_glue), x, err_stat, err_msg)
    call check(err_stat == CD_MD_OK .and. core%n_sub == 2 .and. abs(core%dt_cd - 0.1_dp) < 1.0e-15_dp, &
               "DT 0.05, dtM 0.1: two glue steps per CableDyn step: " // err_msg)
    direct = c_null_ptr
    call CableDyn_Create(direct, status)
    call cabledyn_init_deck(direct, trim(deck), status)
    n = CableDyn_NCoupledDOF(direct, status)
    allocate(q(n), v(n), a(n))
    call CableDyn_GetCoupledMotion(direct, q, v, a, n, status)
    held_exact = .true.
    unchanged = .true.
    worst = 0
    do step = 0, n_glue - 1
      do k = 1, 2
        times(k) = (step + 2 - k) * dt_glue
        inputs(k) = platform_motion(times(k))
      end do
      x_before = x
      call cd_md_update_states(core, step * dt_glue, step, inputs, times, x, err_stat, err_msg)
      call check(err_stat == CD_MD_OK, "held-load UpdateStates: " // err_msg)
      call cd_md_calc_output(core, times(1), inputs(1), x, force, moment, err_stat, err_msg)
      call check(err_stat == CD_MD_OK, "held-load CalcOutput: " // err_msg)
      if (mod(step + 1, 2) == 0) then
        call direct_loads(direct, q, v, a, 0.1_dp, inputs(1), ref_force, ref_moment)
        worst = max(worst, maxval(abs([force - ref_force, moment - ref_moment])) / maxval(abs(ref_moment)))
        held = [force, moment]
      else
        unchanged = unchanged .and. all(x == x_before)
        if (step > 0) held_exact = held_exact .and. all([force, moment] == held)
      end if
    end do
    call check(unchanged, "between commits UpdateStates leaves the state unchanged")
    call check(held_exact, "between commits CalcOutput returns the last commit's loads")
    call check(worst <= 1.0e-12_dp, "commits every 0.1 s equal the direct ABI's 0.1 s steps")
    write (*, '("DT 0.05 / dtM 0.1: ", i0, " glue steps, ", i0, " commits, largest relative difference ", &
              &"from the direct ABI ", es10.3)') n_glue, n_glue / 2, worst
    call cd_md_end(core)
    call CableDyn_Close(direct, status)
  end subroutine

  ! ---- dY/du against central differences of CalcOutput, with a nonzero PtfmInit -------------
  subroutine test_jacobian()
    type(cd_md_core) :: core
    type(cd_md_host) :: host
    integer(c_int8_t), allocatable :: x(:)
    type(cd_md_motion) :: inputs(2), u, up, um
    real(dp) :: times(2), dydu(6, 18), fd(6, 18), force(3), moment(3), yp(6), ym(6), h, worst_f, worst_m
    real(dp) :: scale_f, scale_m, placed_error
    real(dp), allocatable :: q(:), v(:), a(:)
    real(dp), parameter :: steps(6) = [1.0e-3_dp, 1.0e-5_dp, 1.0e-3_dp, 1.0e-5_dp, 1.0e-3_dp, 1.0e-5_dp]
    integer :: err_stat, step, col, group, c, i
    integer(c_int) :: status
    character(len=:), allocatable :: err_msg
    character(len=100) :: line

    host = host_settings(0.1_dp, 3.0_dp)
    host%platform_init = [2.0_dp, -1.0_dp, 0.5_dp, 0.01_dp, -0.02_dp, 0.05_dp]
    call cd_md_init(core, trim(deck), host, x, err_stat, err_msg)
    call check(err_stat == CD_MD_OK, "Jacobian case init with PtfmInit: " // err_msg)
    if (err_stat /= CD_MD_OK) return
    ! The statics were solved with the fairleads at PtfmInit: r0 + R0 p.
    allocate(q(core%n_dof), v(core%n_dof), a(core%n_dof))
    call CableDyn_GetCoupledMotion(core%handle, q, v, a, core%n_dof, status)
    placed_error = 0
    do i = 1, 3
      placed_error = max(placed_error, maxval(abs(q(3 * fairlead_blocks(i) - 2:3 * fairlead_blocks(i)) - &
          (host%platform_init(1:3) + matmul(rotation_from_platform_angles(host%platform_init(4:6)), fairleads(:, i))))))
    end do
    call check(placed_error < 1.0e-12_dp, "PtfmInit places the Coupled points at r0 + R0 p")
    ! Ten steps of platform motion about PtfmInit, then the operating point.
    do step = 0, 9
      do c = 1, 2
        times(c) = (step + 2 - c) * 0.1_dp
        inputs(c) = moved(platform_motion(times(c)), host%platform_init)
      end do
      call cd_md_update_states(core, step * 0.1_dp, step, inputs, times, x, err_stat, err_msg)
    end do
    u = inputs(1)
    u%r = u%r + [0.01_dp, -0.02_dp, 0.005_dp] ! off the committed motion: interior accelerations re-solved
    call cd_md_jacobian_input(core, 1.0_dp, u, x, dydu, force, moment, err_stat, err_msg)
    call check(err_stat == CD_MD_OK, "JacobianPInput: " // err_msg)
    do col = 1, 18
      group = (col - 1) / 3 + 1
      c = mod(col - 1, 3) + 1
      h = steps(group)
      up = u
      um = u
      call perturb(up, group, c, h)
      call perturb(um, group, c, -h)
      call cd_md_calc_output(core, 1.0_dp, up, x, yp(1:3), yp(4:6), err_stat, err_msg)
      call cd_md_calc_output(core, 1.0_dp, um, x, ym(1:3), ym(4:6), err_stat, err_msg)
      fd(:, col) = (yp - ym) / (2 * h)
    end do
    worst_f = 0
    worst_m = 0
    do group = 1, 6
      scale_f = maxval(abs(dydu(1:3, 3 * group - 2:3 * group)))
      scale_m = maxval(abs(dydu(4:6, 3 * group - 2:3 * group)))
      worst_f = max(worst_f, maxval(abs(fd(1:3, 3 * group - 2:3 * group) - dydu(1:3, 3 * group - 2:3 * group))) / scale_f)
      worst_m = max(worst_m, maxval(abs(fd(4:6, 3 * group - 2:3 * group) - dydu(4:6, 3 * group - 2:3 * group))) / scale_m)
      write (line, '("  dY/du group ", i0, ": |dF/du| ", es10.3, ", |dM/du| ", es10.3)') group, scale_f, scale_m
      write (*, '(a)') trim(line)
    end do
    write (*, '("dY/du against central differences: force rows ", es10.3, ", moment rows ", es10.3, &
              &" (relative to each 3x3 block''s largest entry)")') worst_f, worst_m
    call check(worst_f < 1.0e-5_dp .and. worst_m < 1.0e-5_dp, "dY/du equals central differences of CalcOutput")
    call cd_md_end(core)
  end subroutine

  !> The replay motion about a platform at PtfmInit (translation added, rotation composed).
  function moved(m, platform_init) result(out)
    type(cd_md_motion), intent(in) :: m
    real(dp), intent(in) :: platform_init(6)
    type(cd_md_motion) :: out
    out = m
    out%r = m%r + platform_init(1:3)
    out%rot = matmul(m%rot, rotation_from_platform_angles(platform_init(4:6)))
  end function

  subroutine perturb(m, group, c, h)
    type(cd_md_motion), intent(inout) :: m
    integer, intent(in) :: group, c
    real(dp), intent(in) :: h
    real(dp) :: e(3)
    e = 0
    e(c) = h
    select case (group)
    case (1); m%r = m%r + e
    case (2); m%rot = matmul(rotation_exp(e), m%rot)
    case (3); m%v = m%v + e
    case (4); m%omega = m%omega + e
    case (5); m%a = m%a + e
    case (6); m%alpha = m%alpha + e
    end select
  end subroutine

  ! ---- bad input is refused by name --------------------------------------------------------
  subroutine test_refusals()
    type(cd_md_core) :: core
    integer(c_int8_t), allocatable :: x(:)
    type(cd_md_motion) :: inputs(1)
    real(dp) :: force(3), moment(3)
    integer :: err_stat
    character(len=:), allocatable :: err_msg
    ! DT 0.05 with the deck's dtM 0.1: 21 glue steps do not end on a CableDyn step.
    call cd_md_init(core, trim(deck), host_settings(0.05_dp, 1.05_dp), x, err_stat, err_msg)
    call check(err_stat == CD_MD_FATAL .and. index(err_msg, "does not end on a CableDyn step boundary") > 0, &
               "TMax off a CableDyn step boundary is refused: " // err_msg)
    call cd_md_init(core, "no_such_mooring_file.dat", host_settings(0.1_dp, 1.0_dp), x, err_stat, err_msg)
    call check(err_stat == CD_MD_FATAL .and. index(err_msg, "no_such_mooring_file.dat") > 0, &
               "a missing MooringFile is named: " // err_msg)
    call cd_md_init(core, trim(deck), host_settings(0.1_dp, 1.0_dp), x, err_stat, err_msg)
    inputs(1) = platform_motion(0.2_dp)
    call cd_md_update_states(core, 0.1_dp, 1, inputs, [0.2_dp], x, err_stat, err_msg)
    call check(err_stat == CD_MD_FATAL .and. index(err_msg, "but the state it was given is that of t = 0") > 0, &
               "a state from the wrong time is refused: " // err_msg)
    x(3) = x(3) + 1_c_int8_t
    call cd_md_calc_output(core, 0.0_dp, inputs(1), x, force, moment, err_stat, err_msg)
    call check(err_stat == CD_MD_FATAL .and. index(err_msg, "not a CableDyn adapter state") > 0, &
               "a corrupted state header is refused: " // err_msg)
    call cd_md_end(core)
  end subroutine

  ! ---- the state as reals (OpenFAST's x%states): every byte value, a real state, round trips --
  subroutine test_state_as_values()
    type(cd_md_core) :: core
    integer(c_int8_t), allocatable :: x(:), back(:)
    real(dp), allocatable :: values(:)
    integer :: err_stat, k
    character(len=:), allocatable :: err_msg
    type(cd_md_motion) :: inputs(1)
    call cd_md_init(core, trim(deck), host_settings(0.1_dp, 1.0_dp), x, err_stat, err_msg)
    inputs(1) = platform_motion(0.1_dp)
    call cd_md_update_states(core, 0.0_dp, 0, inputs, [0.1_dp], x, err_stat, err_msg)
    ! Every byte value somewhere in the record (past the header).
    do k = 0, 255
      if (CD_MD_HEADER_BYTES + 1 + k <= size(x)) x(CD_MD_HEADER_BYTES + 1 + k) = int(k - 128, c_int8_t)
    end do
    call cd_md_state_to_values(x, values)
    call check(size(values) == (size(x) + 5) / 6, "state as values: six bytes to a value")
    call check(all(values >= 0 .and. values < 2.0_dp**48 .and. values == aint(values)), &
               "state as values: exact integers below 2^48 (never a NaN pattern)")
    call cd_md_values_to_state(values, back)
    call check(size(back) == size(x), "state as values: the header restores the length")
    if (size(back) == size(x)) call check(all(back == x), "state as values: bit-exact round trip")
    call cd_md_end(core)
  end subroutine

end program md_core_replay_test
