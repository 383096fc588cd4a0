! The host's fluid at the line nodes through the OpenFAST adapter's core (openfast_glue/moordyn,
! docs/openfast.md "SeaState at the line nodes"): what OpenFAST's SeaState field becomes in
! module MoorDyn, here a closed-form field from the test. A 320 m chain from a Coupled fairlead
! to an anchor in 50 m of water:
! - the sampler is asked at the library's published nodes (the committed line's node positions)
!   at the step's generalised-alpha force level, and the adapter's loads under OpenFAST's calling sequence (a
!   predictor and a correction every step, a restart at mid-run) equal those of the C ABI
!   driven directly with the same field, bit for bit;
! - independent physics: a uniform 1 m/s current given as host samples settles the chain to
!   the static equilibrium the library solves with the same current written in the deck;
! - a deck with its own current beside host sampling, and a failing sampler, are refused.
! usage: md_core_fluid_test <scratch directory of this test>
!> The test's fields, module procedures (a sampler the adapter calls back must not be an
!> internal procedure: that would need an executable-stack trampoline), and their record.
module md_core_fluid_samplers
  use, intrinsic :: iso_c_binding, only: c_double
  use cabledyn_md_core, only: CD_MD_OK, CD_MD_FATAL
  implicit none
  integer, parameter, private :: dp = c_double
  real(dp), parameter :: current_speed = 1.0_dp
  ! What the sampler saw last (the test's record of the adapter's calls).
  real(dp) :: sampled_t = -1
  real(dp), allocatable :: sampled_xyz(:, :)
  integer :: n_samples = 0
  logical :: sampler_fails = .false.

contains

  !> A regular wave of 2 m height and 10 s period in deep water over a 0.3 m/s current along +x
  !> (the field's form does not matter to the wiring checks; its time and position do).
  subroutine wave_field(t, xyz, velocity, acceleration, waterline_z, err_stat, err_msg)
    real(dp), intent(in) :: t, xyz(:, :)
    real(dp), intent(out) :: velocity(:, :), acceleration(:, :), waterline_z(:)
    integer, intent(out) :: err_stat
    character(len=:), allocatable, intent(out) :: err_msg
    real(dp), parameter :: a = 1.0_dp, period = 10.0_dp, g = 9.80665_dp
    real(dp) :: w, k, phase, decay
    integer :: i
    err_stat = CD_MD_OK
    err_msg = ""
    w = 2 * acos(-1.0_dp) / period
    k = w * w / g
    do i = 1, size(xyz, 2)
      phase = k * xyz(1, i) - w * t
      decay = exp(k * min(xyz(3, i), 0.0_dp))
      velocity(:, i) = [0.3_dp + a * w * decay * cos(phase), 0.0_dp, a * w * decay * sin(phase)]
      acceleration(:, i) = [a * w * w * decay * sin(phase), 0.0_dp, -a * w * w * decay * cos(phase)]
      waterline_z(i) = a * cos(phase)
    end do
    sampled_t = t
    sampled_xyz = xyz
    n_samples = n_samples + 1
    if (sampler_fails) then
      err_stat = CD_MD_FATAL
      err_msg = "the test's sampler fails on purpose"
    end if
  end subroutine

  !> A uniform current across the line (+y) below a flat surface.
  subroutine uniform_current(t, xyz, velocity, acceleration, waterline_z, err_stat, err_msg)
    real(dp), intent(in) :: t, xyz(:, :)
    real(dp), intent(out) :: velocity(:, :), acceleration(:, :), waterline_z(:)
    integer, intent(out) :: err_stat
    character(len=:), allocatable, intent(out) :: err_msg
    err_stat = CD_MD_OK
    err_msg = ""
    velocity = 0
    velocity(2, :) = current_speed
    acceleration = 0
    waterline_z = 0
    sampled_t = t
    if (size(xyz, 2) < 0) err_stat = CD_MD_FATAL
  end subroutine

end module md_core_fluid_samplers

program md_core_fluid_test
  use md_test_checks, only: check, finish
  use md_core_fluid_samplers
  use, intrinsic :: iso_c_binding, only: c_ptr, c_null_ptr, c_int, c_int8_t, c_double, c_bool, c_char
  use cabledyn_capi
  use cabledyn_md_kinematics, only: cd_md_motion
  use cabledyn_md_deck, only: cd_md_write_text, cd_md_delete_file
  use cabledyn_md_core
  implicit none
  integer, parameter :: dp = c_double
  character(len=*), parameter :: newline = achar(10)
  real(dp), parameter :: dt = 0.1_dp
  ! The generalised-alpha force level of the deck's default rhoInf 0.4: t + (1 - alpha_f) dt,
  ! alpha_f = rhoInf / (1 + rhoInf) (docs/capi.md, "Host-sampled fluid at the nodes").
  real(dp), parameter :: force_level = 1 - 0.4_dp / 1.4_dp
  character(len=1024) :: scratch
  character(len=:), allocatable :: plain_deck, current_deck, seastate_deck

  if (command_argument_count() /= 1) stop 2
  call get_command_argument(1, scratch)
  plain_deck = trim(scratch) // "/plain.dat"
  current_deck = trim(scratch) // "/current.dat"
  seastate_deck = trim(scratch) // "/seastate.dat"
  call write_decks()

  call test_sampling_and_direct_abi()
  call test_host_current_settles_to_the_deck_current_statics()
  call test_refusals()

  call cd_md_delete_file(plain_deck)
  call cd_md_delete_file(current_deck)
  call finish("md_core_fluid_test")

contains

  function deck_text(option_rows) result(text)
    character(len=*), intent(in) :: option_rows
    character(len=:), allocatable :: text
    text = "--------------------- CableDyn Input File ---------------------" // newline // &
        "chain in a host-sampled fluid (OpenFAST adapter)" // newline // &
        "--------------------- LINE TYPES -------------------------------" // newline // &
        "TypeName Diam MassDenInAir EA BA/-zeta EI Cd_n Cd_t Ca_n Ca_t" // newline // &
        "(-) (m) (kg/m) (N) (N-s/-) (N-m^2) (-) (-) (-) (-)" // newline // &
        "chain 0.2 200.0 1.0e9 -1.0 0.0 1.2 0.4 1.0 0.0" // newline // &
        "--------------------- POINTS -----------------------------------" // newline // &
        "ID Type X Y Z Mass Vol CdA Ca" // newline // &
        "1 Fixed 300.0 0.0 -50.0 0 0 0 0" // newline // &
        "2 Coupled 0.0 0.0 -5.0 0 0 0 0" // newline // &
        "--------------------- LINES ------------------------------------" // newline // &
        "ID NodeA NodeB Outputs" // newline // &
        "1 2 1 -" // newline // &
        "--------------------- SECTIONS ---------------------------------" // newline // &
        "LineID LineType Length NumSegs" // newline // &
        "1 chain 320.0 32" // newline // &
        "--------------------- OPTIONS ----------------------------------" // newline // &
        "50.0 WtrDpth" // newline // &
        "0.1 dtM" // newline // "12.0 TMax" // newline // option_rows // &
        "--------------------- OUTPUTS ----------------------------------" // newline // &
        "FairTen1" // newline // &
        "--------------------- need this line ---------------------------" // newline
  end function

  subroutine write_decks()
    character(len=:), allocatable :: err_msg
    character(len=64) :: row
    call cd_md_write_text(plain_deck, deck_text(""), err_msg)
    call check(len(err_msg) == 0, "write the plain deck: " // err_msg)
    write (row, '("uniform 0.0 ", f4.1, " 0.0 current")') current_speed
    call cd_md_write_text(current_deck, deck_text(trim(row) // newline), err_msg)
    call check(len(err_msg) == 0, "write the current deck: " // err_msg)
  end subroutine

  function host_settings(t_max) result(host)
    real(dp), intent(in) :: t_max
    type(cd_md_host) :: host
    host%g = 9.80665_dp
    host%rho_w = 1025
    host%water_depth = 50
    host%dt_glue = dt
    host%t_max = t_max
    host%node_fluid = .true.
  end function

  !> The platform's surge for the replay (0.5 m at 12 s behind a half-cosine ramp) and a
  !> predictor's deliberately wrong version of it.
  function surge(t, predictor) result(m)
    real(dp), intent(in) :: t
    logical, intent(in) :: predictor
    type(cd_md_motion) :: m
    real(dp) :: w, ramp, dramp, ddramp, s, c
    w = 2 * acos(-1.0_dp) / 12
    ramp = 1; dramp = 0; ddramp = 0
    if (t < 12) then
      ramp = 0.5_dp * (1 - cos(w * t / 2))
      dramp = 0.25_dp * w * sin(w * t / 2)
      ddramp = 0.125_dp * w * w * cos(w * t / 2)
    end if
    s = sin(w * t); c = cos(w * t)
    m%r(1) = 0.5_dp * ramp * s
    m%v(1) = 0.5_dp * (dramp * s + ramp * w * c)
    m%a(1) = 0.5_dp * (ddramp * s + 2 * dramp * w * c - ramp * w * w * s)
    if (predictor) m%r(1) = m%r(1) + 0.05_dp
  end function

  real(dp) function fair_tension(core, t, u, state)
    type(cd_md_core), intent(inout) :: core
    real(dp), intent(in) :: t
    type(cd_md_motion), intent(in) :: u
    integer(c_int8_t), allocatable, intent(in) :: state(:)
    real(dp) :: force(3), moment(3), values(1)
    integer :: err_stat
    character(len=:), allocatable :: err_msg
    call cd_md_calc_output(core, t, u, state, force, moment, err_stat, err_msg)
    call check(err_stat == CD_MD_OK, "CalcOutput: " // err_msg)
    call cd_md_channel_values(core, values, err_stat, err_msg)
    fair_tension = values(1)
  end function

  ! ---- where and when the field is sampled; the adapter against the direct ABI ----------------
  subroutine test_sampling_and_direct_abi()
    integer, parameter :: n_steps = 120, restart_step = 60
    type(cd_md_core) :: core, restarted
    integer(c_int8_t), allocatable :: x(:), x_pred(:), x_saved(:), x_end(:)
    type(cd_md_motion) :: inputs(2)
    real(dp) :: times(2), tension(0:n_steps), direct_tension, node_error, worst_time_error
    real(dp), allocatable :: line_xyz(:), q(:), v(:), a(:)
    type(c_ptr) :: direct
    integer(c_int) :: status, n_dof, n_nodes, id, subtype, n_fluid, n_iter
    logical(c_bool) :: converged, stalled
    integer :: err_stat, n, k, fairlead
    character(len=:), allocatable :: err_msg
    logical :: same_as_direct, bit_exact_restart

    call cd_md_init(core, plain_deck, host_settings(n_steps * dt), x, err_stat, err_msg, wave_field)
    call check(err_stat == CD_MD_OK, "fluid replay: init: " // err_msg)
    if (err_stat /= CD_MD_OK) return
    ! The nodes are the line's: 33 for 32 elements, sampled at t = 0 at the static shape.
    call CableDyn_GetObjectInfo(core%handle, CD_C_OBJ_LINE, 0, id, n_nodes, subtype, status)
    call check(cd_md_fluid_node_count(core) == n_nodes, "one sampling node per line node")
    call check(sampled_t == 0 .and. n_samples == 1, "init samples the field once, at t = 0")
    allocate(line_xyz(3 * n_nodes))
    call CableDyn_GetLineValues(core%handle, 0, CD_C_LINE_POSITION, line_xyz, 3 * n_nodes, status)
    node_error = huge(1.0_dp)
    if (size(sampled_xyz, 2) == n_nodes) node_error = maxval(abs(reshape(line_xyz, [3, int(n_nodes)]) - sampled_xyz))
    call check(node_error == 0, "the sampler is asked at the line's node positions")

    direct = c_null_ptr
    call CableDyn_Create(direct, status)
    call cabledyn_init_deck(direct, plain_deck, status)
    call CableDyn_EnableNodeFluidFields(direct, n_fluid, status)
    call check(status == CD_C_OK .and. n_fluid == n_nodes, "direct ABI: enable node fluid fields: " // &
               cabledyn_last_error(direct))
    n_dof = CableDyn_NCoupledDOF(direct, status)
    allocate(q(n_dof), v(n_dof), a(n_dof))
    call CableDyn_GetCoupledMotion(direct, q, v, a, n_dof, status)
    ! The Coupled fairlead's block of the coupled vector (the anchor's holds still).
    fairlead = -1
    do k = 1, n_dof / 3
      if (all(q(3 * k - 2:3 * k) == [0.0_dp, 0.0_dp, -5.0_dp])) fairlead = 3 * k - 3
    end do
    call check(fairlead >= 0, "direct ABI: the fairlead's block")
    if (fairlead < 0) return
    call direct_fluid(direct, 0.0_dp, n_fluid)

    tension(0) = fair_tension(core, 0.0_dp, surge(0.0_dp, .false.), x)
    call CableDyn_EvalChannel(direct, "FairTen1", 8_c_int, direct_tension, status)
    same_as_direct = tension(0) == direct_tension
    worst_time_error = 0
    do n = 0, n_steps - 1
      if (n == restart_step) then
        x_saved = x
        restarted = core
        restarted%token = 0
      end if
      do k = 1, 2
        times(k) = (n + 2 - k) * dt
        inputs(k) = surge(times(k), k == 1)
      end do
      x_pred = x
      call cd_md_update_states(core, n * dt, n, inputs, times, x_pred, err_stat, err_msg, sampler=wave_field)
      call check(err_stat == CD_MD_OK, "fluid replay: predictor: " // err_msg)
      inputs(1) = surge(times(1), .false.)
      x_pred = x
      call cd_md_update_states(core, n * dt, n, inputs, times, x_pred, err_stat, err_msg, sampler=wave_field)
      call check(err_stat == CD_MD_OK, "fluid replay: correction: " // err_msg)
      worst_time_error = max(worst_time_error, abs(sampled_t - (n * dt + force_level * dt)))
      x = x_pred
      tension(n + 1) = fair_tension(core, times(1), inputs(1), x)
      ! The direct ABI: fluid at the committed nodes at the step's force level, then the step.
      call direct_fluid(direct, n * dt + force_level * dt, n_fluid)
      q(fairlead + 1:fairlead + 3) = [0.0_dp, 0.0_dp, -5.0_dp] + inputs(1)%r
      v(fairlead + 1:fairlead + 3) = inputs(1)%v
      a(fairlead + 1:fairlead + 3) = inputs(1)%a
      call CableDyn_Step(direct, dt, q, v, a, n_dof, converged, stalled, n_iter, status)
      call CableDyn_EvalChannel(direct, "FairTen1", 8_c_int, direct_tension, status)
      same_as_direct = same_as_direct .and. tension(n + 1) == direct_tension
    end do
    write (*, '("fluid replay: FairTen1 ", es15.8, " N at t0, ", es15.8, " N at ", f5.1, " s; range ", es11.4, &
              &" N under the wave")') tension(0), tension(n_steps), n_steps * dt, maxval(tension) - minval(tension)
    call check(worst_time_error <= 1.0e-12_dp, "each commit samples the field at the step's force level")
    call check(same_as_direct, "the adapter's FairTen1 equals the direct ABI's, bit for bit, at every commit")
    call check(maxval(tension) - minval(tension) > 1.0e-3_dp * tension(0), "the wave moves the tension")

    bit_exact_restart = .true.
    x_end = x
    x = x_saved
    do n = restart_step, n_steps - 1
      do k = 1, 2
        times(k) = (n + 2 - k) * dt
        inputs(k) = surge(times(k), .false.)
      end do
      call cd_md_update_states(restarted, n * dt, n, inputs, times, x, err_stat, err_msg, sampler=wave_field)
      call check(err_stat == CD_MD_OK, "fluid replay after the restart: " // err_msg)
      bit_exact_restart = bit_exact_restart .and. fair_tension(restarted, times(1), inputs(1), x) == tension(n + 1)
    end do
    call check(bit_exact_restart, "after the restart FairTen1 continues bit-identically")
    call check(size(x) == size(x_end), "state sizes after the restart")
    if (size(x) == size(x_end)) call check(all(x == x_end), "final state bit-identical after the restart")
    call cd_md_end(core)
    call cd_md_end(restarted)
    call CableDyn_Close(direct, status)

  end subroutine

  !> The direct ABI's fluid: the test's field at the published nodes at time t (the record of
  !> the adapter's calls left as it was).
  subroutine direct_fluid(direct, t, n_fluid)
    type(c_ptr), intent(in) :: direct
    real(dp), intent(in) :: t
    integer(c_int), intent(in) :: n_fluid
    real(dp) :: xyz(3, n_fluid), vel(3, n_fluid), acc(3, n_fluid), wl(n_fluid), keep_t
    real(dp), allocatable :: keep_xyz(:, :)
    integer(c_int) :: status
    integer :: stat, keep_n
    character(len=:), allocatable :: msg
    keep_t = sampled_t
    keep_xyz = sampled_xyz
    keep_n = n_samples
    call CableDyn_GetFluidNodeCoordinates(direct, xyz, n_fluid, status)
    call wave_field(t, xyz, vel, acc, wl, stat, msg)
    call CableDyn_UpdateNodeFluidFields(direct, vel, acc, wl, n_fluid, status)
    call check(status == CD_C_OK, "direct ABI: node fluid fields")
    sampled_t = keep_t
    sampled_xyz = keep_xyz
    n_samples = keep_n
  end subroutine

  ! ---- a host current settles to the library's own current statics ----------------------------
  subroutine test_host_current_settles_to_the_deck_current_statics()
    real(dp), parameter :: t_end = 120
    type(cd_md_core) :: core
    integer(c_int8_t), allocatable :: x(:)
    type(cd_md_motion) :: inputs(1), rest
    type(c_ptr) :: reference
    real(dp) :: static_tension, plain_tension, settled, previous
    integer(c_int) :: status
    integer :: err_stat, n, n_steps
    character(len=:), allocatable :: err_msg

    reference = c_null_ptr
    call CableDyn_Create(reference, status)
    call cabledyn_init_deck(reference, current_deck, status)
    call check(status == CD_C_OK, "the deck with its own current initialises: " // cabledyn_last_error(reference))
    call CableDyn_EvalChannel(reference, "FairTen1", 8_c_int, static_tension, status)
    call CableDyn_Close(reference, status)

    n_steps = nint(t_end / dt)
    call cd_md_init(core, plain_deck, host_settings(t_end), x, err_stat, err_msg, uniform_current)
    call check(err_stat == CD_MD_OK, "host current: init: " // err_msg)
    if (err_stat /= CD_MD_OK) return
    plain_tension = fair_tension(core, 0.0_dp, rest, x)
    previous = plain_tension
    do n = 0, n_steps - 1
      inputs(1) = rest
      if (n == n_steps - 11) previous = fair_tension(core, n * dt, rest, x)
      call cd_md_update_states(core, n * dt, n, inputs, [(n + 1) * dt], x, err_stat, err_msg, sampler=uniform_current)
      if (err_stat /= CD_MD_OK) exit
    end do
    call check(err_stat == CD_MD_OK, "host current: UpdateStates: " // err_msg)
    settled = fair_tension(core, t_end, rest, x)
    write (*, '("host current 1 m/s: FairTen1 ", es15.8, " N (still water statics) -> ", es15.8, &
              &" N after ", f5.1, " s; the deck-current statics ", es15.8, " N (", es10.3, " relative); ", &
              &"change over the last second ", es10.3, " relative")') plain_tension, settled, t_end, static_tension, &
        settled / static_tension - 1, settled / previous - 1
    call check(abs(settled / plain_tension - 1) > 1.0e-2_dp, "the current changes the tension by more than 1 %")
    call check(abs(settled / static_tension - 1) < 1.0e-3_dp, &
               "the host-sampled current settles to the library's current statics (1e-3)")
    call cd_md_end(core)
  end subroutine

  ! ---- refusals -------------------------------------------------------------------------------
  subroutine test_refusals()
    type(cd_md_core) :: core
    integer(c_int8_t), allocatable :: x(:), x_before(:)
    type(cd_md_motion) :: inputs(1)
    integer :: err_stat
    character(len=:), allocatable :: err_msg
    call cd_md_init(core, current_deck, host_settings(1.0_dp), x, err_stat, err_msg, uniform_current)
    call check(err_stat == CD_MD_FATAL .and. index(err_msg, current_deck // ":") > 0 .and. &
               index(err_msg, "current") > 0, "a deck current beside SeaState's field is refused by line: " // err_msg)
    call cd_md_init(core, plain_deck, host_settings(1.0_dp), x, err_stat, err_msg)
    call check(err_stat == CD_MD_FATAL .and. index(err_msg, "no sampler") > 0, &
               "host sampling without a sampler is refused: " // err_msg)
    ! MoorDyn-F's `SEASTATE WaterKin` row chooses SeaState's field: the adapter's own sampling.
    call cd_md_write_text(seastate_deck, deck_text("SEASTATE WaterKin" // newline), err_msg)
    call cd_md_init(core, seastate_deck, host_settings(1.0_dp), x, err_stat, err_msg, uniform_current)
    call check(err_stat == CD_MD_OK, "a deck with SEASTATE WaterKin takes the host's field: " // err_msg)
    if (err_stat == CD_MD_OK) call cd_md_end(core)
    call cd_md_delete_file(seastate_deck)
    call cd_md_init(core, plain_deck, host_settings(1.0_dp), x, err_stat, err_msg, wave_field)
    if (err_stat /= CD_MD_OK) return
    x_before = x
    sampler_fails = .true.
    call cd_md_update_states(core, 0.0_dp, 0, inputs, [dt], x, err_stat, err_msg, sampler=wave_field)
    sampler_fails = .false.
    call check(err_stat == CD_MD_FATAL .and. index(err_msg, "fails on purpose") > 0, &
               "a failing sampler stops the step with its message: " // err_msg)
    call check(size(x) == size(x_before), "a failed sampling leaves the state's size")
    if (size(x) == size(x_before)) call check(all(x == x_before), "a failed sampling commits nothing")
    call cd_md_update_states(core, 0.0_dp, 0, inputs, [dt], x, err_stat, err_msg)
    call check(err_stat == CD_MD_FATAL .and. index(err_msg, "no sampler") > 0, &
               "a step without the sampler is refused: " // err_msg)
    call cd_md_end(core)
  end subroutine

end program md_core_fluid_test
