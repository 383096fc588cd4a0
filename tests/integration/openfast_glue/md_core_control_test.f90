! ServoDyn's cable control through the OpenFAST adapter's core (openfast_glue/moordyn,
! docs/openfast.md "Cable control"): a deck with a CONTROL row, its End-A element paid out 2 m
! by DeltaL/DeltaLdot inputs under OpenFAST's calling sequence (InterpOrder 2, a predictor with
! wrong commands and a correction every step, a checkpoint and restart in the middle; and DT
! 0.05 with the deck's dtM 0.1, InterpOrder 1), against the independent standalone route: the
! cabledyn driver running the same deck with the same commands as a controlFile. The driver
! prints FairTen1 with 8 significant digits (ES15.7E3), so the two agree to that rounding; a
! run without the commands is checked to differ by far more.
! usage: md_core_control_test <cabledyn driver> <scratch directory of this test>
program md_core_control_test
  use md_test_checks, only: check, finish
  use, intrinsic :: iso_c_binding, only: c_int8_t, c_double
  use cabledyn_md_kinematics, only: cd_md_motion
  use cabledyn_md_deck, only: cd_md_write_text, cd_md_delete_file
  use cabledyn_md_core
  implicit none
  integer, parameter :: dp = c_double
  real(dp), parameter :: dt_cd = 0.1_dp, t_max = 6.0_dp, pay_out = 2.0_dp
  integer, parameter :: n_commits = 60, restart_commit = 30
  character(len=*), parameter :: newline = achar(10)
  character(len=1024) :: driver, scratch
  character(len=:), allocatable :: host_deck, file_deck
  real(dp) :: file_tension(0:n_commits)

  if (command_argument_count() /= 2) stop 2
  call get_command_argument(1, driver)
  call get_command_argument(2, scratch)
  host_deck = trim(scratch) // "/host.dat"
  file_deck = trim(scratch) // "/file.dat"

  call write_decks()
  call run_file_route(file_tension)
  call test_replay_with_corrections_and_restart()
  call test_commits_every_second_glue_step()
  call test_without_commands_differs()
  call test_refusals()
  call cleanup()

  call finish("md_core_control_test")

contains

  !> A 320 m chain from a Coupled fairlead (NodeA, so the End-A element is at the fairlead) to
  !> an anchor 300 m away in 50 m of water, its line on CONTROL channel 1.
  function deck_text(with_file) result(text)
    logical, intent(in) :: with_file
    character(len=:), allocatable :: text
    text = "--------------------- CableDyn Input File ---------------------" // newline // &
        "paid-out chain (ServoDyn cable control through the OpenFAST adapter)" // newline // &
        "--------------------- LINE TYPES -------------------------------" // newline // &
        "TypeName Diam MassDenInAir EA BA/-zeta EI Cd_n Cd_t Ca_n Ca_t" // newline // &
        "(-) (m) (kg/m) (N) (N-s/-) (N-m^2) (-) (-) (-) (-)" // newline // &
        "chain 0.2 200.0 1.0e9 -1.0 0.0 1.2 0.4 1.0 0.0" // newline // &
        "--------------------- POINTS -----------------------------------" // newline // &
        "ID Type X Y Z Mass Vol CdA Ca" // newline // &
        "1 Fixed 300.0 0.0 -50.0 0 0 0 0" // newline // &
        "2 Coupled 0.0 0.0 0.0 0 0 0 0" // newline // &
        "--------------------- LINES ------------------------------------" // newline // &
        "ID NodeA NodeB Outputs" // newline // &
        "1 2 1 -" // newline // &
        "--------------------- SECTIONS ---------------------------------" // newline // &
        "LineID LineType Length NumSegs" // newline // &
        "1 chain 320.0 32" // newline // &
        "--------------------- CONTROL ----------------------------------" // newline // &
        "ChannelID Line(s)" // newline // &
        "1 1" // newline // &
        "--------------------- OPTIONS ----------------------------------" // newline // &
        "50.0 WtrDpth" // newline // &
        "0.1 dtM" // newline
    if (with_file) text = text // "6.0 TMax" // newline // "control.txt controlFile" // newline
    text = text // "--------------------- OUTPUTS ----------------------------------" // newline // &
        "FairTen1" // newline // &
        "--------------------- need this line ---------------------------" // newline
  end function

  !> The commands: 2 m paid out over the 6 s (smoothstep), and its rate.
  pure real(dp) function delta_length(t)
    real(dp), intent(in) :: t
    real(dp) :: s
    s = min(t / t_max, 1.0_dp)
    delta_length = pay_out * s * s * (3 - 2 * s)
  end function

  pure real(dp) function delta_rate(t)
    real(dp), intent(in) :: t
    real(dp) :: s
    s = min(t / t_max, 1.0_dp)
    delta_rate = pay_out * 6 * s * (1 - s) / t_max
  end function

  !> The standalone model's clock after k steps (it accumulates dt_cd): the controlFile rows sit
  !> on it, so the driver reads each row unblended, the value the host sends at commit k.
  pure real(dp) function driver_clock(k)
    integer, intent(in) :: k
    integer :: j
    driver_clock = 0
    do j = 1, k
      driver_clock = driver_clock + dt_cd
    end do
  end function

  subroutine write_decks()
    character(len=:), allocatable :: rows, err_msg
    character(len=96) :: row
    integer :: k
    call cd_md_write_text(host_deck, deck_text(.false.), err_msg)
    call check(len(err_msg) == 0, "write the host deck: " // err_msg)
    call cd_md_write_text(file_deck, deck_text(.true.), err_msg)
    call check(len(err_msg) == 0, "write the controlFile deck: " // err_msg)
    rows = "# time channel DeltaL DeltaLdot" // newline
    do k = 0, n_commits
      write (row, '(es25.16e3, " 1 ", es25.16e3, " ", es25.16e3)') driver_clock(k), &
          delta_length(k * dt_cd), delta_rate(k * dt_cd)
      rows = rows // trim(adjustl(row)) // newline
    end do
    call cd_md_write_text(trim(scratch) // "/control.txt", rows, err_msg)
    call check(len(err_msg) == 0, "write the controlFile: " // err_msg)
  end subroutine

  !> The standalone route: FairTen1 at t = 0, 0.1, ..., 6 s from the driver's .out.
  subroutine run_file_route(tension)
    real(dp), intent(out) :: tension(0:)
    character(len=:), allocatable :: command
    character(len=512) :: line
    integer :: exit_code, unit, io, column, k, n_rows
    real(dp) :: values(8)
    tension = -1
    command = '"' // trim(driver) // '" "' // file_deck // '" "' // trim(scratch) // '/file" > "' // &
        trim(scratch) // '/file.log" 2>&1'
    call execute_command_line(command, exitstat=exit_code)
    call check(exit_code == 0, "the driver runs the controlFile deck (see " // trim(scratch) // "/file.log)")
    open (newunit=unit, file=trim(scratch) // "/file.out", status='old', action='read', iostat=io)
    call check(io == 0, "the driver wrote file.out")
    if (io /= 0) return
    ! Rows after the header and units rows: Time FairTen1.
    column = 0
    n_rows = 0
    do
      read (unit, '(a)', iostat=io) line
      if (io /= 0) exit
      if (column == 0) then
        if (index(line, "FairTen1") > 0) column = 2
        cycle
      end if
      read (line, *, iostat=io) values(1:column)
      if (io /= 0) cycle ! the units row
      k = nint(values(1) / dt_cd)
      if (k >= 0 .and. k <= n_commits .and. abs(values(1) - k * dt_cd) < 1.0e-9_dp) then
        tension(k) = values(column)
        n_rows = n_rows + 1
      end if
    end do
    close (unit)
    call check(n_rows == n_commits + 1 .and. all(tension > 0), "file.out has FairTen1 at every commit")
  end subroutine

  !> Does the adapter's FairTen1 round to the driver's 8 significant digits?
  logical function agrees_with_file(value, printed)
    real(dp), intent(in) :: value, printed
    real(dp) :: half_unit
    half_unit = 0.5e-7_dp * 10.0_dp**floor(log10(abs(printed)))
    agrees_with_file = abs(value - printed) <= half_unit * (1 + 1.0e-6_dp)
  end function

  function host_settings(dt_glue) result(host)
    real(dp), intent(in) :: dt_glue
    type(cd_md_host) :: host
    host%g = 9.80665_dp
    host%rho_w = 1025
    host%water_depth = 50
    host%dt_glue = dt_glue
    host%t_max = t_max
  end function

  !> OpenFAST's inputs for glue step n: the platform at rest, the commands at the input times
  !> (newest first); a predictor's newest commands are wrong by 0.3 m and 0.05 m/s.
  subroutine fill_inputs(n, dt_glue, order, inputs, times, dl, dl_dot, predictor)
    integer, intent(in) :: n, order
    real(dp), intent(in) :: dt_glue
    type(cd_md_motion), intent(out) :: inputs(order + 1)
    real(dp), intent(out) :: times(order + 1), dl(1, order + 1), dl_dot(1, order + 1)
    logical, intent(in) :: predictor
    integer :: k
    do k = 1, order + 1
      times(k) = (n + 2 - k) * dt_glue
      dl(1, k) = delta_length(times(k))
      dl_dot(1, k) = delta_rate(times(k))
    end do
    if (predictor) then
      dl(1, 1) = dl(1, 1) + 0.3_dp
      dl_dot(1, 1) = dl_dot(1, 1) + 0.05_dp
    end if
  end subroutine

  !> FairTen1 of the state at time t (CalcOutput, then the channel).
  real(dp) function fair_tension(core, t, state)
    type(cd_md_core), intent(inout) :: core
    real(dp), intent(in) :: t
    integer(c_int8_t), allocatable, intent(in) :: state(:)
    type(cd_md_motion) :: rest
    real(dp) :: force(3), moment(3), values(1)
    integer :: err_stat
    character(len=:), allocatable :: err_msg
    call cd_md_calc_output(core, t, rest, state, force, moment, err_stat, err_msg)
    call check(err_stat == CD_MD_OK, "CalcOutput: " // err_msg)
    call cd_md_channel_values(core, values, err_stat, err_msg)
    call check(err_stat == CD_MD_OK, "FairTen1: " // err_msg)
    fair_tension = values(1)
  end function

  ! ---- DT 0.1, InterpOrder 2, a correction every step, a restart at 3 s ------------------------
  subroutine test_replay_with_corrections_and_restart()
    integer, parameter :: order = 2
    type(cd_md_core) :: core, restarted
    integer(c_int8_t), allocatable :: x(:), x_pred(:), x_saved(:), x_end(:)
    type(cd_md_motion) :: inputs(order + 1)
    real(dp) :: times(order + 1), dl(1, order + 1), dl_dot(1, order + 1)
    real(dp) :: tension(0:n_commits), worst
    integer :: err_stat, n
    character(len=:), allocatable :: err_msg
    logical :: all_agree, bit_exact_restart

    call cd_md_init(core, host_deck, host_settings(dt_cd), x, err_stat, err_msg)
    call check(err_stat == CD_MD_OK, "control replay: init: " // err_msg)
    if (err_stat /= CD_MD_OK) return
    call check(cd_md_control_count(core) == 1, "the deck's CONTROL row uses one channel")
    call check(size(core%control_requested) == 1, "one requested channel flag")
    if (size(core%control_requested) == 1) call check(core%control_requested(1), "channel 1 is requested")
    tension(0) = fair_tension(core, 0.0_dp, x)
    do n = 0, n_commits - 1
      if (n == restart_commit) then
        ! A restart restores the adapter's data in a new process: the handle is not ours.
        x_saved = x
        restarted = core
        restarted%token = 0
      end if
      call fill_inputs(n, dt_cd, order, inputs, times, dl, dl_dot, predictor=.true.)
      x_pred = x
      call cd_md_update_states(core, n * dt_cd, n, inputs, times, x_pred, err_stat, err_msg, dl, dl_dot)
      call check(err_stat == CD_MD_OK, "control replay: predictor: " // err_msg)
      call fill_inputs(n, dt_cd, order, inputs, times, dl, dl_dot, predictor=.false.)
      x_pred = x
      call cd_md_update_states(core, n * dt_cd, n, inputs, times, x_pred, err_stat, err_msg, dl, dl_dot)
      call check(err_stat == CD_MD_OK, "control replay: correction: " // err_msg)
      x = x_pred
      tension(n + 1) = fair_tension(core, times(1), x)
    end do
    worst = maxval(abs(tension - file_tension) / file_tension)
    all_agree = all([(agrees_with_file(tension(n), file_tension(n)), n = 0, n_commits)])
    write (*, '("control replay: FairTen1 ", es15.8, " N -> ", es15.8, " N over the 2 m pay-out; ", &
              &"largest relative difference from the controlFile route ", es10.3, &
              &" (its 8 printed digits)")') tension(0), tension(n_commits), worst
    call check(all_agree, "FairTen1 through ServoDyn's inputs equals the controlFile route's to its printed digits")
    call check(tension(n_commits) < 0.98_dp * tension(0), "paying out slackens the line")

    bit_exact_restart = .true.
    x_end = x
    x = x_saved
    do n = restart_commit, n_commits - 1
      call fill_inputs(n, dt_cd, order, inputs, times, dl, dl_dot, predictor=.false.)
      call cd_md_update_states(restarted, n * dt_cd, n, inputs, times, x, err_stat, err_msg, dl, dl_dot)
      call check(err_stat == CD_MD_OK, "control replay after the restart: " // err_msg)
      bit_exact_restart = bit_exact_restart .and. fair_tension(restarted, times(1), x) == tension(n + 1)
    end do
    call check(bit_exact_restart, "after the restart FairTen1 continues bit-identically (the commands are state)")
    call check(size(x) == size(x_end), "state sizes after the restart")
    if (size(x) == size(x_end)) call check(all(x == x_end), "final state bit-identical after the restart")
    call cd_md_end(core)
    call cd_md_end(restarted)
  end subroutine

  ! ---- DT 0.05 with dtM 0.1: commits every second glue step, commands of the commit time ------
  subroutine test_commits_every_second_glue_step()
    integer, parameter :: order = 1
    real(dp), parameter :: dt_glue = 0.05_dp
    type(cd_md_core) :: core
    integer(c_int8_t), allocatable :: x(:)
    type(cd_md_motion) :: inputs(order + 1)
    real(dp) :: times(order + 1), dl(1, order + 1), dl_dot(1, order + 1), t
    integer :: err_stat, n
    character(len=:), allocatable :: err_msg
    logical :: all_agree

    call cd_md_init(core, host_deck, host_settings(dt_glue), x, err_stat, err_msg)
    call check(err_stat == CD_MD_OK .and. core%n_sub == 2, "DT 0.05: two glue steps per CableDyn step: " // err_msg)
    if (err_stat /= CD_MD_OK) return
    all_agree = .true.
    do n = 0, 2 * n_commits - 1
      call fill_inputs(n, dt_glue, order, inputs, times, dl, dl_dot, predictor=.false.)
      call cd_md_update_states(core, n * dt_glue, n, inputs, times, x, err_stat, err_msg, dl, dl_dot)
      call check(err_stat == CD_MD_OK, "DT 0.05 control UpdateStates: " // err_msg)
      if (mod(n + 1, 2) /= 0) cycle
      t = times(1)
      all_agree = all_agree .and. agrees_with_file(fair_tension(core, t, x), file_tension((n + 1) / 2))
    end do
    call check(all_agree, "DT 0.05 / dtM 0.1: FairTen1 at every commit equals the controlFile route's")
    call cd_md_end(core)
  end subroutine

  ! ---- the comparison can fail: without the commands the tension is the unpaid line's --------
  subroutine test_without_commands_differs()
    type(cd_md_core) :: core
    integer(c_int8_t), allocatable :: x(:)
    type(cd_md_motion) :: inputs(2)
    real(dp) :: times(2), dl(1, 2), dl_dot(1, 2), tension
    integer :: err_stat, n
    character(len=:), allocatable :: err_msg
    call cd_md_init(core, host_deck, host_settings(dt_cd), x, err_stat, err_msg)
    if (err_stat /= CD_MD_OK) return
    do n = 0, n_commits - 1
      call fill_inputs(n, dt_cd, 1, inputs, times, dl, dl_dot, predictor=.false.)
      call cd_md_update_states(core, n * dt_cd, n, inputs, times, x, err_stat, err_msg)
    end do
    tension = fair_tension(core, t_max, x)
    write (*, '("without the commands FairTen1 at 6 s is ", es15.8, " N (", f6.2, " % above the paid-out line)")') &
        tension, 100 * (tension / file_tension(n_commits) - 1)
    call check(.not. agrees_with_file(tension, file_tension(n_commits)), &
               "without the commands FairTen1 differs from the controlFile route")
    call cd_md_end(core)
  end subroutine

  ! ---- bad commands are refused by name, and nothing commits -------------------------------
  subroutine test_refusals()
    type(cd_md_core) :: core
    integer(c_int8_t), allocatable :: x(:), x_before(:)
    type(cd_md_motion) :: inputs(2)
    real(dp) :: times(2), dl(1, 2), dl_dot(1, 2), none(0, 2)
    integer :: err_stat
    character(len=:), allocatable :: err_msg
    call cd_md_init(core, host_deck, host_settings(dt_cd), x, err_stat, err_msg)
    if (err_stat /= CD_MD_OK) return
    call fill_inputs(0, dt_cd, 1, inputs, times, dl, dl_dot, predictor=.false.)
    x_before = x
    call cd_md_update_states(core, 0.0_dp, 0, inputs, times, x, err_stat, err_msg, none, none)
    call check(err_stat == CD_MD_FATAL .and. index(err_msg, "CONTROL rows use 1 channel(s)") > 0, &
               "too few DeltaL channels are refused by name: " // err_msg)
    dl(1, 1) = -10 ! the 10 m End-A element to zero length
    call cd_md_update_states(core, 0.0_dp, 0, inputs, times, x, err_stat, err_msg, dl, dl_dot)
    call check(err_stat == CD_MD_FATAL .and. index(err_msg, "line 1") > 0 .and. &
               index(err_msg, "channel 1") > 0 .and. index(err_msg, "non-positive") > 0, &
               "a DeltaL that makes the End-A element non-positive is refused by name: " // err_msg)
    call check(size(x) == size(x_before), "a refused command leaves the state's size")
    if (size(x) == size(x_before)) call check(all(x == x_before), "a refused command commits nothing")
    call cd_md_end(core)
  end subroutine

  subroutine cleanup()
    call cd_md_delete_file(host_deck)
    call cd_md_delete_file(file_deck)
    call cd_md_delete_file(trim(scratch) // "/control.txt")
  end subroutine

end program md_core_control_test
