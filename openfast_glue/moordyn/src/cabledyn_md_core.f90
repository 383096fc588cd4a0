!> The OpenFAST mooring adapter's logic below OpenFAST's types (docs/openfast.md): a CableDyn
!> model driven through the core C ABI as OpenFAST drives MoorDyn-F. The platform's interface
!> node (one 6-DOF motion) carries the deck's Coupled points rigidly; the committed state is
!> the whole model as checkpoint bytes in one allocatable array (OpenFAST keeps it in
!> x%states), so a correction re-runs a step from the bytes and a restart continues from them.
!>
!> - cd_md_init: the deck with the host's g, rhoW, WtrDepth, PtfmInit and TMax; the CableDyn
!>   step (the largest multiple of the glue DT not above the deck's dtM, 0.1 s by default).
!> - cd_md_update_states(t, n, inputs, times, state[, delta_l, delta_l_dot]): the state from t
!>   to t + DT. At a CableDyn commit the model steps from the committed state with the inputs
!>   interpolated in time to the commit (InterpOrder 1 and 2), the CONTROL channels' commands
!>   (ServoDyn's CableDeltaL / CableDeltaLdot) with them; between commits nothing moves and the
!>   loads are held.
!> - cd_md_calc_output(t, u, state): force and moment on the platform about the interface node,
!>   a function of (t, u, state) only.
!> - cd_md_jacobian_input: dY/du (6 x 18) from the library's analytic load derivatives.
!>
!> The library handle is scratch: every call restores the state bytes first. A core whose
!> handle this process did not create (OpenFAST restores the adapter's data from a checkpoint
!> file without calling Init) rebuilds it from the run deck it keeps.
module cabledyn_md_core
  use, intrinsic :: iso_c_binding, only: c_ptr, c_null_ptr, c_int, c_int8_t, c_int64_t, c_double, &
                                         c_bool, c_associated, c_char, c_null_char
  use, intrinsic :: ieee_arithmetic, only: ieee_is_finite
  use cabledyn_capi
  use cabledyn_md_kinematics
  use cabledyn_md_deck
  implicit none
  private

  integer, parameter :: dp = c_double

  !> Status values, those of OpenFAST's NWTC library (ErrID_None ... ErrID_Fatal).
  integer, parameter, public :: CD_MD_OK = 0, CD_MD_INFO = 1, CD_MD_WARN = 2, CD_MD_SEVERE = 3, &
                                CD_MD_FATAL = 4
  !> Bytes of the adapter's header in front of the library's checkpoint record (then the host's
  !> node fluid samples the last step held, which the record does not carry).
  integer, parameter, public :: CD_MD_HEADER_BYTES = 128

  !> What the host owns (OpenFAST's MD_InitInputType values).
  type, public :: cd_md_host
    real(dp) :: g = 9.80665_dp, rho_w = 1025, water_depth = 0
    real(dp) :: platform_init(6) = 0 ! PtfmInit: surge, sway, heave (m), roll, pitch, yaw (rad)
    real(dp) :: t_max = 0, dt_glue = 0, t_start = 0
    logical :: node_fluid = .false. ! the host samples its wave/current field at the line nodes
  end type

  type, public :: cd_md_core
    type(c_ptr) :: handle = c_null_ptr
    integer(c_int64_t) :: token = 0 ! this process's registry token for handle (0: none)
    integer :: n_dof = 0, n_sub = 0, n_commits = 0
    integer :: n_control = 0 ! CONTROL channels (the highest ChannelID; 0: none)
    logical :: node_fluid = .false. ! host-sampled fluid at the line nodes (a sampler every step)
    integer :: n_fluid_nodes = 0
    real(dp) :: fluid_level = 1 ! when in a step the fluid is sampled: t + fluid_level dt
    real(dp), allocatable :: fluid_samples(:) ! (7 n): velocity, acceleration (3 n each), waterline
    logical, allocatable :: control_requested(:) ! (n_control): a CONTROL row assigns the channel
    real(dp) :: dt_glue = 0, dt_cd = 0, t_start = 0
    integer, allocatable :: driven_block(:) ! coupled-vector blocks the platform carries
    real(dp), allocatable :: arm(:, :) ! (3, n driven): those points in platform axes (m)
    real(dp), allocatable :: q_rest(:) ! the coupled vector at rest (anchors' positions)
    character(len=:), allocatable :: run_deck, run_deck_text, step_note
    type(cd_md_motion) :: initial_pose
  end type

  !> What the adapter's header says of a state: its CableDyn step count and the interface pose
  !> it was committed at.
  type :: cd_md_pose_record
    integer :: step = -1
    real(dp) :: r(3) = 0, rot(3, 3) = 0
  end type

  public :: cd_md_init, cd_md_update_states, cd_md_calc_output, cd_md_jacobian_input, cd_md_end
  public :: cd_md_committed_step, cd_md_state_to_values, cd_md_values_to_state
  public :: cd_md_channel_count, cd_md_channel_info, cd_md_channel_values
  public :: cd_md_control_count, cd_md_fluid_node_count

  !> The host's fluid at points xyz(:, k) (global, m) at time t (s): velocity and acceleration
  !> (m/s, m/s^2) and the free-surface height z above each point's x, y (m). err_stat one of
  !> CD_MD_*; from CD_MD_SEVERE on the step stops with err_msg.
  abstract interface
    subroutine cd_md_fluid_sampler(t, xyz, velocity, acceleration, waterline_z, err_stat, err_msg)
      import :: dp
      real(dp), intent(in) :: t, xyz(:, :)
      real(dp), intent(out) :: velocity(:, :), acceleration(:, :), waterline_z(:)
      integer, intent(out) :: err_stat
      character(len=:), allocatable, intent(out) :: err_msg
    end subroutine
  end interface
  public :: cd_md_fluid_sampler

  ! The handles this process created, with their tokens: a core restored from a checkpoint file
  ! carries a handle value from another process, which must never be used.
  type(c_ptr), allocatable, save :: owned_handles(:)
  integer(c_int64_t), allocatable, save :: owned_tokens(:)
  integer(c_int64_t), save :: last_token = 0

contains

  !> Reads the deck, applies the host's values, solves the statics with the platform at
  !> PtfmInit and writes the initial state. err_stat CD_MD_WARN carries the step note when the
  !> deck's dtM was changed.
  subroutine cd_md_init(core, deck_path, host, state, err_stat, err_msg, sampler)
    type(cd_md_core), intent(out) :: core
    character(len=*), intent(in) :: deck_path
    type(cd_md_host), intent(in) :: host
    integer(c_int8_t), allocatable, intent(out) :: state(:)
    integer, intent(out) :: err_stat
    character(len=:), allocatable, intent(out) :: err_msg
    procedure(cd_md_fluid_sampler), optional :: sampler
    type(cd_md_deck_info) :: deck
    logical :: warn, ok
    integer :: n_glue, clock
    character(len=48) :: count_text

    err_stat = CD_MD_FATAL
    if (.not. all(ieee_is_finite([host%g, host%rho_w, host%water_depth, host%t_max, host%dt_glue, &
                               host%t_start, host%platform_init]))) then
      err_msg = "CableDyn: the host's g, rhoW, WtrDepth, TMax, DT and PtfmInit must be finite"
      return
    end if
    call cd_md_read_deck(deck_path, deck, err_msg)
    if (len(err_msg) > 0) return
    core%node_fluid = host%node_fluid
    ! The step evaluates its loads at the generalised-alpha force level t + (1 - alpha_f) dt,
    ! alpha_f = rhoInf / (1 + rhoInf): the held samples are closest to the field there
    ! (docs/capi.md, "Host-sampled fluid at the nodes").
    core%fluid_level = 1 - deck%rho_inf / (1 + deck%rho_inf)
    if (core%node_fluid .and. deck%own_fluid_line > 0) then
      err_msg = "CableDyn: " // deck_path // ":" // int_text(deck%own_fluid_line) // " gives the deck its own " // &
          deck%own_fluid_key // ", but SeaState's waves/current already drive the mooring's hydrodynamics " // &
          "(sampled at the line nodes); remove the row or SeaState's waves and current (docs/openfast.md)"
      return
    end if
    if (core%node_fluid .and. .not. present(sampler)) then
      err_msg = "CableDyn Init: the host samples the fluid at the line nodes but gave no sampler"
      return
    end if
    call cd_md_choose_step(host%dt_glue, deck%has_dtm, deck%dtm, core%n_sub, core%dt_cd, &
                           core%step_note, warn, ok)
    if (.not. ok) then
      err_msg = "CableDyn: " // core%step_note
      return
    end if
    core%dt_glue = host%dt_glue
    core%t_start = host%t_start
    ! OpenFAST's last glue step ends at ceiling((TMax - t_initial) / DT) DT; it must commit.
    n_glue = ceiling((host%t_max - host%t_start) / host%dt_glue)
    if (host%t_max < host%t_start .or. mod(n_glue, core%n_sub) /= 0) then
      write (count_text, '(i0, " glue steps")') n_glue
      err_msg = "CableDyn: TMax = " // real_text(host%t_max) // " s (" // trim(count_text) // &
          ") does not end on a CableDyn step boundary: " // core%step_note // &
          "; choose TMax as a whole number of CableDyn steps"
      return
    end if
    core%n_commits = n_glue / core%n_sub
    core%initial_pose%r = host%platform_init(1:3)
    core%initial_pose%rot = rotation_from_platform_angles(host%platform_init(4:6))
    core%run_deck_text = cd_md_run_copy(deck, host%g, host%rho_w, host%water_depth, core%dt_cd, &
                                        core%n_commits * core%dt_cd, core%initial_pose)
    call next_token(core)
    ! The clock keeps two processes that read one deck at once from sharing a copy's name.
    call system_clock(clock)
    write (count_text, '(i0, "-", i0)') clock, core%token
    core%run_deck = deck_path // ".CableDyn-run-" // trim(count_text) // ".dat"
    call build_model(core, err_msg)
    if (len(err_msg) > 0) return
    call map_coupled_points(core, deck, err_msg)
    if (len(err_msg) > 0) return
    call list_control_channels(core, deck)
    if (core%node_fluid) then
      ! The initial state carries the host's fluid at t_start: its outputs see it.
      call refresh_fluid(core, core%t_start, sampler, err_msg)
      if (len(err_msg) > 0) return
    end if
    call pack_state(core, 0, core%initial_pose, state, err_msg)
    if (len(err_msg) > 0) return
    err_stat = CD_MD_OK
    err_msg = core%step_note
    if (warn) err_stat = CD_MD_WARN
  end subroutine

  !> OpenFAST's UpdateStates for glue step n (t = t_start + n DT): advances state from t to
  !> t + DT. inputs(k) is the interface motion at times(k) (InterpOrder + 1 of them);
  !> delta_l(:, k) and delta_l_dot(:, k) the CONTROL channels' commands at times(k) (m, m/s;
  !> channel c in row c, rows past cd_md_control_count ignored), interpolated to the commit as
  !> the motion is. Without them a deck with CONTROL rows holds its last commands.
  subroutine cd_md_update_states(core, t, n, inputs, times, state, err_stat, err_msg, delta_l, delta_l_dot, sampler)
    type(cd_md_core), intent(inout) :: core
    real(dp), intent(in) :: t
    integer, intent(in) :: n
    type(cd_md_motion), intent(in) :: inputs(:)
    real(dp), intent(in) :: times(:)
    integer(c_int8_t), allocatable, intent(inout) :: state(:)
    integer, intent(out) :: err_stat
    character(len=:), allocatable, intent(out) :: err_msg
    real(dp), intent(in), optional :: delta_l(:, :), delta_l_dot(:, :)
    procedure(cd_md_fluid_sampler), optional :: sampler
    type(cd_md_motion) :: target
    type(cd_md_pose_record) :: committed
    real(dp) :: t_target, weights(size(times))
    real(dp), allocatable :: q(:), v(:), a(:), command(:), command_rate(:)
    logical(c_bool) :: converged, stalled
    integer(c_int) :: status, n_iter
    logical :: ok
    integer :: commit, k

    err_stat = CD_MD_FATAL
    call read_header(state, committed, err_msg)
    if (len(err_msg) > 0) return
    if (n < 0) then
      err_msg = "CableDyn UpdateStates: the glue step index must be >= 0 (value: " // int_text(n) // ")"
      return
    end if
    err_stat = CD_MD_OK
    err_msg = ""
    ! Between commits the model does not move: its loads are held (docs/openfast.md).
    if (mod(n + 1, core%n_sub) /= 0) return
    err_stat = CD_MD_FATAL
    commit = (n + 1) / core%n_sub
    t_target = core%t_start + commit * core%dt_cd
    if (committed%step /= commit - 1) then
      err_msg = "CableDyn UpdateStates at t = " // real_text(t) // " s (glue step " // int_text(n) // &
          ") steps from the CableDyn state of t = " // real_text(core%t_start + (commit - 1) * core%dt_cd) // &
          " s, but the state it was given is that of t = " // &
          real_text(core%t_start + committed%step * core%dt_cd) // " s"
      return
    end if
    if (abs(t + core%dt_glue - t_target) > 1.0e-6_dp * core%dt_glue) then
      err_msg = "CableDyn UpdateStates: t = " // real_text(t) // " s is not glue step " // int_text(n) // &
          " of DT = " // real_text(core%dt_glue) // " s"
      return
    end if
    ! OpenFAST's input times are t_initial + k DT; the commit time computed here may differ
    ! from them in the last bit, and the model is sensitive enough to show it: an input time
    ! within rounding of the commit is the commit.
    do k = 1, size(times)
      if (abs(times(k) - t_target) <= 1.0e-6_dp * core%dt_glue) t_target = times(k)
    end do
    call interpolate_motion(inputs, times, t_target, target, ok)
    if (.not. ok) then
      err_msg = "CableDyn UpdateStates: the inputs need 1 to 3 distinct times, one motion each"
      return
    end if
    if (present(delta_l) .neqv. present(delta_l_dot)) then
      err_msg = "CableDyn UpdateStates: DeltaL and DeltaLdot come together"
      return
    end if
    if (present(delta_l) .and. core%n_control > 0) then
      if (size(delta_l, 1) < core%n_control .or. size(delta_l_dot, 1) < core%n_control .or. &
          size(delta_l, 2) /= size(times) .or. size(delta_l_dot, 2) /= size(times)) then
        err_msg = "CableDyn UpdateStates: the deck's CONTROL rows use " // int_text(core%n_control) // &
            " channel(s), but the inputs carry " // int_text(size(delta_l, 1)) // " DeltaL and " // &
            int_text(size(delta_l_dot, 1)) // " DeltaLdot value(s) at " // int_text(size(delta_l, 2)) // &
            " time(s) for " // int_text(size(times)) // " input time(s)"
        return
      end if
      ! The motion's Lagrange weights: at an input time exactly that input's commands.
      call lagrange_weights(times, t_target, weights, ok)
      command = matmul(delta_l(1:core%n_control, :), weights)
      command_rate = matmul(delta_l_dot(1:core%n_control, :), weights)
    end if
    if (core%node_fluid .and. .not. present(sampler)) then
      err_msg = "CableDyn UpdateStates: the model takes the host's fluid at its line nodes, but no sampler was given"
      return
    end if
    call attach(core, state, err_msg)
    if (len(err_msg) > 0) return
    if (core%node_fluid) then
      ! The fluid at the committed node positions at the step's force level, held over it.
      call refresh_fluid(core, t_target - core%dt_cd + core%fluid_level * core%dt_cd, sampler, err_msg)
      if (len(err_msg) > 0) return
    end if
    if (allocated(command)) then
      call CableDyn_SetLineControl(core%handle, int(core%n_control, c_int), command, command_rate, status)
      if (status /= CD_C_OK) then
        err_msg = "CableDyn UpdateStates: ServoDyn's cable control at t = " // real_text(t_target) // " s: " // &
            cabledyn_last_error(core%handle)
        return
      end if
    end if
    allocate(q(core%n_dof), v(core%n_dof), a(core%n_dof))
    call coupled_motion(core, target, q, v, a)
    call CableDyn_Step(core%handle, core%dt_cd, q, v, a, core%n_dof, converged, stalled, n_iter, status)
    if (status /= CD_C_OK) then
      err_msg = "CableDyn step to t = " // real_text(t_target) // " s failed: " // &
          cabledyn_last_error(core%handle)
      return
    end if
    call pack_state(core, commit, target, state, err_msg)
    if (len(err_msg) > 0) return
    err_stat = CD_MD_OK
    if (.not. converged) then
      err_stat = CD_MD_WARN
      err_msg = "CableDyn step to t = " // real_text(t_target) // &
          " s did not converge; the model advanced with its best iterate (" // int_text(int(n_iter)) // &
          " Newton iterations)"
    end if
  end subroutine

  !> OpenFAST's CalcOutput: the cables' force (N) and moment (N m, about the interface node) on
  !> the platform. At the committed time, the loads of the committed state with the Coupled
  !> points at u's motion (the interior accelerations re-solved unless u is the committed
  !> motion itself); between commits the committed loads, held.
  subroutine cd_md_calc_output(core, t, u, state, force, moment, err_stat, err_msg)
    type(cd_md_core), intent(inout) :: core
    real(dp), intent(in) :: t
    type(cd_md_motion), intent(in) :: u
    integer(c_int8_t), allocatable, intent(in) :: state(:)
    real(dp), intent(out) :: force(3), moment(3)
    integer, intent(out) :: err_stat
    character(len=:), allocatable, intent(out) :: err_msg
    real(dp), allocatable :: loads(:)
    real(dp) :: rot(3, 3)
    integer(c_int) :: status

    force = 0
    moment = 0
    err_stat = CD_MD_FATAL
    allocate(loads(core%n_dof))
    call evaluate(core, t, u, state, rot, loads, err_msg)
    if (len(err_msg) > 0) return
    call CableDyn_CalcOutput(core%handle, loads, core%n_dof, status)
    if (status /= CD_C_OK) then
      err_msg = "CableDyn CalcOutput: " // cabledyn_last_error(core%handle)
      return
    end if
    call platform_loads(core, rot, loads, force, moment)
    err_stat = CD_MD_OK
  end subroutine

  !> The deck's CONTROL channels (OpenFAST's DeltaL / DeltaLdot arrays): the highest ChannelID.
  integer function cd_md_control_count(core)
    type(cd_md_core), intent(in) :: core
    cd_md_control_count = core%n_control
  end function

  !> Line nodes at which the host samples its fluid (0 unless the host said it samples them).
  integer function cd_md_fluid_node_count(core)
    type(cd_md_core), intent(in) :: core
    cd_md_fluid_node_count = core%n_fluid_nodes
  end function

  !> The deck's OUTPUTS channels (OpenFAST's WriteOutput): how many.
  integer function cd_md_channel_count(core)
    type(cd_md_core), intent(in) :: core
    integer(c_int) :: status
    cd_md_channel_count = CableDyn_NOutputChannels(core%handle, status)
    if (status /= CD_C_OK) cd_md_channel_count = 0
  end function

  !> Channel k (1-based): its deck token and OpenFAST unit label, blank-padded to the lengths of
  !> name and unit (truncated if longer: OpenFAST's ChanLen is 20).
  subroutine cd_md_channel_info(core, k, name, unit, err_stat, err_msg)
    type(cd_md_core), intent(in) :: core
    integer, intent(in) :: k
    character(len=*), intent(out) :: name, unit
    integer, intent(out) :: err_stat
    character(len=:), allocatable, intent(out) :: err_msg
    character(kind=c_char) :: name_c(65), unit_c(17)
    integer(c_int) :: status
    err_stat = CD_MD_FATAL
    err_msg = ""
    call CableDyn_GetOutputChannelInfo(core%handle, int(k - 1, c_int), name_c, 65_c_int, unit_c, 17_c_int, status)
    if (status /= CD_C_OK) then
      err_msg = "CableDyn output channel " // int_text(k) // ": " // cabledyn_last_error(core%handle)
      return
    end if
    name = c_text(name_c)
    unit = c_text(unit_c)
    err_stat = CD_MD_OK
  contains
    function c_text(buffer) result(text)
      character(kind=c_char), intent(in) :: buffer(:)
      character(len=:), allocatable :: text
      integer :: n
      n = 0
      do while (n < size(buffer))
        if (buffer(n + 1) == c_null_char) exit
        n = n + 1
      end do
      allocate(character(len=n) :: text)
      text = transfer(buffer(1:n), text)
    end function
  end subroutine

  !> Every channel's value at the state the last cd_md_calc_output evaluated (call it first).
  subroutine cd_md_channel_values(core, values, err_stat, err_msg)
    type(cd_md_core), intent(in) :: core
    real(dp), intent(out) :: values(:)
    integer, intent(out) :: err_stat
    character(len=:), allocatable, intent(out) :: err_msg
    real(c_double), allocatable :: buffer(:)
    integer(c_int) :: status
    err_stat = CD_MD_FATAL
    err_msg = ""
    values = 0
    allocate(buffer(size(values)))
    call CableDyn_CalcOutputChannels(core%handle, buffer, int(size(values), c_int), status)
    if (status /= CD_C_OK) then
      err_msg = "CableDyn output channels: " // cabledyn_last_error(core%handle)
      return
    end if
    values = buffer
    err_stat = CD_MD_OK
  end subroutine

  !> dY/du of cd_md_calc_output: rows Fx Fy Fz Mx My Mz; columns the interface motion as
  !> OpenFAST orders a motion mesh node: translation (3), rotation (3: a small rotation dtheta
  !> in global axes, rot -> exp([dtheta]x) rot), velocity, angular velocity, acceleration,
  !> angular acceleration. From the library's analytic derivatives through the rigid carriage;
  !> zero between commits (the loads are held). force and moment are the loads at u.
  subroutine cd_md_jacobian_input(core, t, u, state, dydu, force, moment, err_stat, err_msg)
    type(cd_md_core), intent(inout) :: core
    real(dp), intent(in) :: t
    type(cd_md_motion), intent(in) :: u
    integer(c_int8_t), allocatable, intent(in) :: state(:)
    real(dp), intent(out) :: dydu(6, 18), force(3), moment(3)
    integer, intent(out) :: err_stat
    character(len=:), allocatable, intent(out) :: err_msg
    real(dp), allocatable :: q(:), v(:), a(:), loads(:), jq(:, :), jv(:, :), ja(:, :), added(:, :)
    real(dp) :: rot(3, 3), g(3, 18), s(3, 3), w(3, 3), al(3, 3), arm_i(3), arm_j(3)
    real(dp) :: kq(3, 3), kv(3, 3), ka(3, 3)
    integer(c_int) :: status
    integer :: i, j, b, c, n

    dydu = 0
    force = 0
    moment = 0
    err_stat = CD_MD_FATAL
    n = core%n_dof
    allocate(loads(n))
    if (.not. at_commit(core, t, state, err_msg)) then
      if (len(err_msg) > 0) return
      call cd_md_calc_output(core, t, u, state, force, moment, err_stat, err_msg)
      return
    end if
    call evaluate(core, t, u, state, rot, loads, err_msg)
    if (len(err_msg) > 0) return
    allocate(q(n), v(n), a(n), jq(n, n), jv(n, n), ja(n, n), added(n, n))
    call coupled_motion(core, u, q, v, a)
    call CableDyn_CalcOutputDerivatives(core%handle, q, v, a, n, 0.0_dp, loads, jq, jv, ja, added, status)
    if (status /= CD_C_OK) then
      err_msg = "CableDyn JacobianPInput: " // cabledyn_last_error(core%handle)
      return
    end if
    w = skew(u%omega)
    al = skew(u%alpha)
    do i = 1, size(core%driven_block)
      b = core%driven_block(i)
      arm_i = matmul(rot, core%arm(:, i))
      g = 0
      do j = 1, size(core%driven_block)
        c = core%driven_block(j)
        arm_j = matmul(rot, core%arm(:, j))
        s = skew(arm_j)
        kq = jq(3 * b - 2:3 * b, 3 * c - 2:3 * c)
        kv = jv(3 * b - 2:3 * b, 3 * c - 2:3 * c)
        ka = ja(3 * b - 2:3 * b, 3 * c - 2:3 * c)
        ! Point j: dx = dr - S dtheta; dv = dv0 - W S dtheta - S domega;
        ! da = da0 - (Al + W W) S dtheta - (skew(omega x s) + W S) domega - S dalpha.
        g(:, 1:3) = g(:, 1:3) + kq
        g(:, 4:6) = g(:, 4:6) - matmul(kq, s) - matmul(kv, matmul(w, s)) &
            - matmul(ka, matmul(al + matmul(w, w), s))
        g(:, 7:9) = g(:, 7:9) + kv
        g(:, 10:12) = g(:, 10:12) - matmul(kv, s) - matmul(ka, skew(cross(u%omega, arm_j)) + matmul(w, s))
        g(:, 13:15) = g(:, 13:15) + ka
        g(:, 16:18) = g(:, 16:18) - matmul(ka, s)
      end do
      dydu(1:3, :) = dydu(1:3, :) + g
      dydu(4:6, :) = dydu(4:6, :) + matmul(skew(arm_i), g)
      ! The arm turns with the platform: d(s x L) includes (dtheta x s) x L = [L]x [s]x dtheta.
      dydu(4:6, 4:6) = dydu(4:6, 4:6) + matmul(skew(loads(3 * b - 2:3 * b)), skew(arm_i))
    end do
    call platform_loads(core, rot, loads, force, moment)
    err_stat = CD_MD_OK
  end subroutine

  !> Releases the library handle (the state bytes stay the caller's).
  subroutine cd_md_end(core)
    type(cd_md_core), intent(inout) :: core
    integer(c_int) :: status
    integer :: i
    if (owns(core)) then
      call CableDyn_Close(core%handle, status)
      do i = 1, size(owned_tokens)
        if (owned_tokens(i) == core%token) owned_tokens(i) = 0
      end do
    end if
    core%handle = c_null_ptr
    core%token = 0
  end subroutine

  !> The CableDyn step count of a state (its time is t_start + count dt_cd); -1 if the bytes are
  !> not a state.
  integer function cd_md_committed_step(state)
    integer(c_int8_t), allocatable, intent(in) :: state(:)
    type(cd_md_pose_record) :: committed
    character(len=:), allocatable :: err_msg
    call read_header(state, committed, err_msg)
    cd_md_committed_step = committed%step
    if (len(err_msg) > 0) cd_md_committed_step = -1
  end function

  !> The state bytes as reals, for a host whose state arrays are real (OpenFAST's registry
  !> allows only reals in x): six bytes to a value, the exact integer sum b_k 256^k (bytes
  !> unsigned, k = 0..5) below 2^48, never a NaN pattern, so any copy keeps it bit for bit.
  subroutine cd_md_state_to_values(state, values)
    integer(c_int8_t), intent(in) :: state(:)
    real(dp), allocatable, intent(inout) :: values(:)
    integer :: n_values, w, k, i
    integer(c_int64_t) :: word
    n_values = (size(state) + 5) / 6
    if (allocated(values)) then
      if (size(values) /= n_values) deallocate(values)
    end if
    if (.not. allocated(values)) allocate(values(n_values))
    do w = 1, n_values
      word = 0
      do k = 5, 0, -1
        i = 6 * (w - 1) + k + 1
        word = 256 * word
        if (i <= size(state)) word = word + iand(int(state(i), c_int64_t), 255_c_int64_t)
      end do
      values(w) = real(word, dp)
    end do
  end subroutine

  !> The inverse of cd_md_state_to_values; the header's record size gives the true length
  !> (a value array that is not a state gives bytes that read_header refuses).
  subroutine cd_md_values_to_state(values, state)
    real(dp), intent(in) :: values(:)
    integer(c_int8_t), allocatable, intent(out) :: state(:)
    integer(c_int8_t) :: all_bytes(6 * size(values))
    integer(c_int64_t) :: word, byte
    integer :: n, w, k
    do w = 1, size(values)
      word = 0
      if (values(w) >= 0 .and. values(w) < 2.0_dp**48) word = int(values(w), c_int64_t)
      do k = 1, 6
        byte = iand(word, 255_c_int64_t)
        if (byte > 127) byte = byte - 256
        all_bytes(6 * (w - 1) + k) = int(byte, c_int8_t)
        word = word / 256
      end do
    end do
    n = size(all_bytes)
    if (n >= CD_MD_HEADER_BYTES) &
        n = int(max(0_c_int64_t, min(int(n, c_int64_t), CD_MD_HEADER_BYTES + &
                max(0_c_int64_t, transfer(all_bytes(113:120), 1_c_int64_t)) + &
                max(0_c_int64_t, transfer(all_bytes(121:128), 1_c_int64_t)))))
    allocate(state(n))
    state = all_bytes(1:n)
  end subroutine

  ! ---- internals ------------------------------------------------------------------------------

  !> Restores state into the handle and, at the committed time, moves the Coupled points to
  !> u's motion (unless it is the committed motion, whose loads are the step's own). rot is the
  !> platform rotation the loads' arms turn with.
  subroutine evaluate(core, t, u, state, rot, loads, err_msg)
    type(cd_md_core), intent(inout) :: core
    real(dp), intent(in) :: t
    type(cd_md_motion), intent(in) :: u
    integer(c_int8_t), allocatable, intent(in) :: state(:)
    real(dp), intent(out) :: rot(3, 3), loads(:)
    character(len=:), allocatable, intent(out) :: err_msg
    type(cd_md_pose_record) :: committed
    real(dp), allocatable :: q(:), v(:), a(:), qc(:), vc(:), ac(:)
    integer(c_int) :: status
    logical :: commit_time

    loads = 0
    commit_time = at_commit(core, t, state, err_msg)
    if (len(err_msg) > 0) return
    call read_header(state, committed, err_msg)
    if (len(err_msg) > 0) return
    call attach(core, state, err_msg)
    if (len(err_msg) > 0) return
    rot = committed%rot
    if (.not. commit_time) return
    rot = u%rot
    allocate(q(core%n_dof), v(core%n_dof), a(core%n_dof), qc(core%n_dof), vc(core%n_dof), ac(core%n_dof))
    call coupled_motion(core, u, q, v, a)
    call CableDyn_GetCoupledMotion(core%handle, qc, vc, ac, core%n_dof, status)
    if (status == CD_C_OK .and. all(q == qc) .and. all(v == vc) .and. all(a == ac)) return
    call CableDyn_UpdateStates(core%handle, q, v, a, core%n_dof, status)
    if (status /= CD_C_OK) err_msg = "CableDyn CalcOutput: " // cabledyn_last_error(core%handle)
  end subroutine

  !> True if t is the state's committed time; false between commits. err_msg is set for a t
  !> outside [committed time, next commit).
  logical function at_commit(core, t, state, err_msg)
    type(cd_md_core), intent(in) :: core
    real(dp), intent(in) :: t
    integer(c_int8_t), allocatable, intent(in) :: state(:)
    character(len=:), allocatable, intent(out) :: err_msg
    type(cd_md_pose_record) :: committed
    real(dp) :: t_c, slack
    at_commit = .false.
    call read_header(state, committed, err_msg)
    if (len(err_msg) > 0) return
    t_c = core%t_start + committed%step * core%dt_cd
    slack = 1.0e-6_dp * core%dt_glue
    at_commit = abs(t - t_c) <= slack
    if (t < t_c - slack .or. t > t_c + core%dt_cd - slack) then
      if (.not. at_commit) err_msg = "CableDyn CalcOutput at t = " // real_text(t) // &
          " s was given the CableDyn state of t = " // real_text(t_c) // " s (its step is " // &
          real_text(core%dt_cd) // " s)"
    end if
  end function

  !> The whole coupled vector for interface motion m: carried points, others at rest.
  subroutine coupled_motion(core, m, q, v, a)
    type(cd_md_core), intent(in) :: core
    type(cd_md_motion), intent(in) :: m
    real(dp), intent(out) :: q(:), v(:), a(:)
    integer :: i, b
    q = core%q_rest
    v = 0
    a = 0
    do i = 1, size(core%driven_block)
      b = core%driven_block(i)
      call carry_point(m, core%arm(:, i), q(3 * b - 2:3 * b), v(3 * b - 2:3 * b), a(3 * b - 2:3 * b))
    end do
  end subroutine

  !> Sum of the carried points' loads, and their moment about the interface node.
  subroutine platform_loads(core, rot, loads, force, moment)
    type(cd_md_core), intent(in) :: core
    real(dp), intent(in) :: rot(3, 3), loads(:)
    real(dp), intent(out) :: force(3), moment(3)
    integer :: i, b
    force = 0
    moment = 0
    do i = 1, size(core%driven_block)
      b = core%driven_block(i)
      force = force + loads(3 * b - 2:3 * b)
      moment = moment + cross(matmul(rot, core%arm(:, i)), loads(3 * b - 2:3 * b))
    end do
  end subroutine

  !> Creates the handle and builds the model from the run deck (written, read, removed).
  subroutine build_model(core, err_msg)
    type(cd_md_core), intent(inout) :: core
    character(len=:), allocatable, intent(out) :: err_msg
    integer(c_int) :: status, n_control, n_fluid
    call cd_md_write_text(core%run_deck, core%run_deck_text, err_msg)
    if (len(err_msg) > 0) return
    call CableDyn_Create(core%handle, status)
    if (status == CD_C_OK) call cabledyn_init_deck(core%handle, core%run_deck, status)
    call cd_md_delete_file(core%run_deck)
    if (status /= CD_C_OK) then
      err_msg = "CableDyn Init: " // cabledyn_last_error(core%handle) // &
          " (the run copy of the MooringFile carries the host's values; docs/openfast.md)"
      call CableDyn_Close(core%handle, status)
      return
    end if
    core%n_dof = CableDyn_NCoupledDOF(core%handle, status)
    call CableDyn_NControlChannels(core%handle, n_control, status)
    core%n_control = 0
    if (status == CD_C_OK) core%n_control = n_control
    core%n_fluid_nodes = 0
    if (core%node_fluid) then
      ! The host's field replaces the deck's fluid at the line nodes (docs/capi.md).
      call CableDyn_EnableNodeFluidFields(core%handle, n_fluid, status)
      if (status /= CD_C_OK) then
        err_msg = "CableDyn Init: the line nodes cannot take the host's fluid: " // cabledyn_last_error(core%handle)
        call CableDyn_Close(core%handle, status)
        return
      end if
      core%n_fluid_nodes = n_fluid
    end if
    call register(core)
  end subroutine

  !> Samples the host's fluid at the line nodes the library publishes (the restored state's)
  !> at time t and hands it to the library, which holds it over the next step.
  subroutine refresh_fluid(core, t, sampler, err_msg)
    type(cd_md_core), intent(inout) :: core
    real(dp), intent(in) :: t
    procedure(cd_md_fluid_sampler) :: sampler
    character(len=:), allocatable, intent(out) :: err_msg
    real(dp), allocatable :: xyz(:, :), velocity(:, :), acceleration(:, :), waterline_z(:)
    integer(c_int) :: status
    integer :: n, sample_stat
    character(len=:), allocatable :: sample_msg
    err_msg = ""
    n = core%n_fluid_nodes
    allocate(xyz(3, n), velocity(3, n), acceleration(3, n), waterline_z(n))
    call CableDyn_GetFluidNodeCoordinates(core%handle, xyz, int(n, c_int), status)
    if (status /= CD_C_OK) then
      err_msg = "CableDyn: the fluid sampling nodes: " // cabledyn_last_error(core%handle)
      return
    end if
    call sampler(t, xyz, velocity, acceleration, waterline_z, sample_stat, sample_msg)
    if (.not. allocated(sample_msg)) sample_msg = ""
    if (sample_stat >= CD_MD_SEVERE) then
      err_msg = "CableDyn: sampling the host's fluid at t = " // real_text(t) // " s: " // sample_msg
      return
    end if
    call send_fluid(core, [reshape(velocity, [3 * n]), reshape(acceleration, [3 * n]), waterline_z], err_msg)
    if (len(err_msg) > 0) err_msg = "CableDyn: the host's fluid at t = " // real_text(t) // " s: " // err_msg
  end subroutine

  !> Hands samples (velocity, acceleration, waterline as in fluid_samples) to the library and
  !> keeps them for the state bytes.
  subroutine send_fluid(core, samples, err_msg)
    type(cd_md_core), intent(inout) :: core
    real(dp), intent(in) :: samples(:)
    character(len=:), allocatable, intent(out) :: err_msg
    integer(c_int) :: status
    integer :: n
    err_msg = ""
    n = core%n_fluid_nodes
    call CableDyn_UpdateNodeFluidFields(core%handle, samples(1:3 * n), samples(3 * n + 1:6 * n), &
                                        samples(6 * n + 1:7 * n), int(n, c_int), status)
    if (status /= CD_C_OK) then
      err_msg = cabledyn_last_error(core%handle)
      return
    end if
    core%fluid_samples = samples
  end subroutine

  !> Which CONTROL channels a row assigns (MoorDyn-F's CableCChanRqst): the channel ids of the
  !> deck's CONTROL rows, up to the library's channel count.
  subroutine list_control_channels(core, deck)
    type(cd_md_core), intent(inout) :: core
    type(cd_md_deck_info), intent(in) :: deck
    integer :: k
    allocate(core%control_requested(core%n_control))
    core%control_requested = .false.
    do k = 1, size(deck%control_ids)
      if (deck%control_ids(k) >= 1 .and. deck%control_ids(k) <= core%n_control) &
          core%control_requested(deck%control_ids(k)) = .true.
    end do
  end subroutine

  !> The coupled-vector blocks of the deck's attached points (POINTS order), which of them the
  !> platform carries, and their arms in platform axes as the deck writes them.
  subroutine map_coupled_points(core, deck, err_msg)
    type(cd_md_core), intent(inout) :: core
    type(cd_md_deck_info), intent(in) :: deck
    character(len=:), allocatable, intent(out) :: err_msg
    real(dp), allocatable :: v(:), a(:)
    real(dp) :: position(3)
    integer(c_int) :: status, n_points, id, n_nodes, subtype
    integer :: k, b, n_blocks
    integer, allocatable :: driven(:)
    real(dp), allocatable :: arms(:, :)

    err_msg = ""
    n_points = CableDyn_NPoints(core%handle, status)
    if (n_points /= size(deck%points)) then
      err_msg = "CableDyn Init: the library reads " // int_text(int(n_points)) // " POINTS rows in " // &
          deck%path // ", the adapter " // int_text(size(deck%points))
      return
    end if
    allocate(core%q_rest(core%n_dof), v(core%n_dof), a(core%n_dof))
    call CableDyn_GetCoupledMotion(core%handle, core%q_rest, v, a, core%n_dof, status)
    n_blocks = core%n_dof / 3
    allocate(driven(0), arms(3, 0))
    b = 1
    do k = 1, n_points
      call CableDyn_GetObjectInfo(core%handle, CD_C_OBJ_POINT, k - 1, id, n_nodes, subtype, status)
      call CableDyn_GetPointState(core%handle, k - 1, position, v(1:3), a(1:3), status)
      if (deck%points(k)%coupled .neqv. (subtype == 2)) then
        err_msg = "CableDyn Init: POINT " // int_text(int(id)) // " of type " // deck%points(k)%type_name // &
            " is read differently by the adapter and the library"
        return
      end if
      ! Blocks follow the attached points in POINTS order; an attached point's block holds its
      ! position (docs/capi.md, "Coupled DOF layout").
      if (b > n_blocks) cycle
      if (n_blocks /= n_points .and. any(core%q_rest(3 * b - 2:3 * b) /= position)) cycle
      if (deck%points(k)%coupled) then
        driven = [driven, b]
        arms = reshape([arms, deck%points(k)%position], [3, size(driven)])
      end if
      b = b + 1
    end do
    if (b /= n_blocks + 1) then
      err_msg = "CableDyn Init: the coupled points of " // deck%path // " could not be matched to the library's layout"
      return
    end if
    if (size(driven) == 0) then
      err_msg = "CableDyn Init: " // deck%path // " has no Coupled or Vessel point attached to a line: " // &
          "nothing connects the mooring to the platform"
      return
    end if
    core%driven_block = driven
    core%arm = arms
  end subroutine

  !> Makes the handle hold state: rebuilds the model if this process did not create the handle
  !> (a core restored from a checkpoint file), then restores the bytes.
  subroutine attach(core, state, err_msg)
    type(cd_md_core), intent(inout) :: core
    integer(c_int8_t), allocatable, intent(in) :: state(:)
    character(len=:), allocatable, intent(out) :: err_msg
    integer(c_int) :: status, n_dof
    integer(c_int64_t) :: n_record
    err_msg = ""
    if (.not. owns(core)) then
      n_dof = core%n_dof
      call next_token(core)
      call build_model(core, err_msg)
      if (len(err_msg) > 0) return
      if (core%n_dof /= n_dof) then
        err_msg = "CableDyn: the rebuilt model has " // int_text(core%n_dof) // " coupled DOFs, the state " // &
            int_text(int(n_dof))
        return
      end if
    end if
    n_record = transfer(state(113:120), 1_c_int64_t)
    call CableDyn_Restore(core%handle, state(CD_MD_HEADER_BYTES + 1:CD_MD_HEADER_BYTES + n_record), n_record, status)
    if (status /= CD_C_OK) then
      err_msg = "CableDyn: the state cannot be restored: " // cabledyn_last_error(core%handle)
      return
    end if
    ! The library's record does not hold the host's node samples: the state's are re-sent, so
    ! every evaluation of the state sees the fluid its step held.
    if (core%node_fluid) then
      if (size(state) - CD_MD_HEADER_BYTES - n_record /= 56 * core%n_fluid_nodes) then
        err_msg = "CableDyn: the state carries " // int_text(int(size(state) - CD_MD_HEADER_BYTES - n_record)) // &
            " bytes of node fluid samples for " // int_text(core%n_fluid_nodes) // " nodes"
        return
      end if
      call send_fluid(core, transfer(state(CD_MD_HEADER_BYTES + n_record + 1:), [0.0_dp], 7 * core%n_fluid_nodes), &
                      err_msg)
      if (len(err_msg) > 0) err_msg = "CableDyn: the state's node fluid samples: " // err_msg
    end if
  end subroutine

  !> state = header (magic "CDOF", version 2, committed step, committed pose, record size, node
  !> fluid bytes), the library's checkpoint record and the node fluid samples the library holds
  !> (host-sampled fluid only), reusing state's storage when its size fits.
  subroutine pack_state(core, step, pose, state, err_msg)
    type(cd_md_core), intent(in) :: core
    integer, intent(in) :: step
    type(cd_md_motion), intent(in) :: pose
    integer(c_int8_t), allocatable, intent(inout) :: state(:)
    character(len=:), allocatable, intent(out) :: err_msg
    integer(c_int64_t) :: n_bytes, n_fluid
    integer(c_int) :: status
    integer(c_int8_t) :: mold(1)
    err_msg = ""
    call CableDyn_CheckpointSize(core%handle, n_bytes, status)
    if (status /= CD_C_OK) then
      err_msg = "CableDyn checkpoint: " // cabledyn_last_error(core%handle)
      return
    end if
    n_fluid = 0
    if (core%node_fluid) n_fluid = 8 * size(core%fluid_samples)
    if (allocated(state)) then
      if (size(state, kind=c_int64_t) /= CD_MD_HEADER_BYTES + n_bytes + n_fluid) deallocate(state)
    end if
    if (.not. allocated(state)) allocate(state(CD_MD_HEADER_BYTES + n_bytes + n_fluid))
    state(1:4) = transfer("CDOF", mold, 4)
    state(5:8) = transfer(2_c_int, mold, 4)
    state(9:16) = transfer(int(step, c_int64_t), mold, 8)
    state(17:40) = transfer(pose%r, mold, 24)
    state(41:112) = transfer(pose%rot, mold, 72)
    state(113:120) = transfer(n_bytes, mold, 8)
    state(121:128) = transfer(n_fluid, mold, 8)
    call CableDyn_Checkpoint(core%handle, state(CD_MD_HEADER_BYTES + 1:CD_MD_HEADER_BYTES + n_bytes), n_bytes, status)
    if (status /= CD_C_OK) err_msg = "CableDyn checkpoint: " // cabledyn_last_error(core%handle)
    if (n_fluid > 0) state(CD_MD_HEADER_BYTES + n_bytes + 1:) = transfer(core%fluid_samples, mold, int(n_fluid))
  end subroutine

  subroutine read_header(state, committed, err_msg)
    integer(c_int8_t), allocatable, intent(in) :: state(:)
    type(cd_md_pose_record), intent(out) :: committed
    character(len=:), allocatable, intent(out) :: err_msg
    integer(c_int8_t) :: mold(1)
    err_msg = ""
    committed%step = -1
    if (allocated(state)) then
      if (size(state) > CD_MD_HEADER_BYTES) then
        if (all(state(1:4) == transfer("CDOF", mold, 4)) .and. transfer(state(5:8), 1_c_int) == 2 .and. &
            transfer(state(113:120), 1_c_int64_t) >= 0 .and. transfer(state(121:128), 1_c_int64_t) >= 0 .and. &
            transfer(state(113:120), 1_c_int64_t) + transfer(state(121:128), 1_c_int64_t) == &
            size(state, kind=c_int64_t) - CD_MD_HEADER_BYTES) then
          committed%step = int(transfer(state(9:16), 1_c_int64_t))
          committed%r = transfer(state(17:40), committed%r)
          committed%rot = reshape(transfer(state(41:112), [0.0_dp], 9), [3, 3])
          return
        end if
      end if
    end if
    err_msg = "CableDyn: the state array is not a CableDyn adapter state (header CDOF, version 2)"
  end subroutine

  logical function owns(core)
    type(cd_md_core), intent(in) :: core
    integer :: i
    owns = .false.
    if (core%token == 0 .or. .not. allocated(owned_tokens)) return
    do i = 1, size(owned_tokens)
      if (owned_tokens(i) == core%token) owns = c_associated(owned_handles(i), core%handle)
    end do
  end function

  subroutine next_token(core)
    type(cd_md_core), intent(inout) :: core
    !$omp critical (cabledyn_md_registry)
    last_token = last_token + 1
    core%token = last_token
    !$omp end critical (cabledyn_md_registry)
  end subroutine

  subroutine register(core)
    type(cd_md_core), intent(in) :: core
    !$omp critical (cabledyn_md_registry)
    if (.not. allocated(owned_tokens)) then
      allocate(owned_tokens(0), owned_handles(0))
    end if
    owned_tokens = [owned_tokens, core%token]
    owned_handles = [owned_handles, core%handle]
    !$omp end critical (cabledyn_md_registry)
  end subroutine

  function int_text(i) result(text)
    integer, intent(in) :: i
    character(len=:), allocatable :: text
    character(len=16) :: buffer
    write (buffer, '(i0)') i
    text = trim(buffer)
  end function

  function real_text(x) result(text)
    real(dp), intent(in) :: x
    character(len=:), allocatable :: text
    character(len=32) :: buffer
    write (buffer, '(g0.6)') x
    text = trim(adjustl(buffer))
  end function

end module cabledyn_md_core
