!> What the OpenFAST adapter needs from the MooringFile before the library reads it: the deck's
!> dtM (the library ignores time-step options), its POINTS rows (the Coupled points' arms in
!> platform axes), and the run copy of the deck that carries the host's g, rhoW, WtrDpth, the
!> CableDyn step and duration, and the Coupled points moved by PtfmInit. The library parses
!> the copy under its own rules; this module only reads what it must (docs/openfast.md,
!> "How the MooringFile is used").
module cabledyn_md_deck
  use, intrinsic :: iso_c_binding, only: c_double
  use cabledyn_md_kinematics, only: cd_md_motion
  implicit none
  private

  integer, parameter :: dp = c_double
  character(len=*), parameter :: newline = achar(10)

  type :: text_line
    character(len=:), allocatable :: text
  end type

  !> One POINTS data row: its position in POINTS order, id, type as written, coordinates.
  type, public :: cd_md_point_row
    integer :: id = 0
    character(len=:), allocatable :: type_name
    real(dp) :: position(3) = 0
    logical :: coupled = .false.
    integer :: deck_line = 0
  end type

  !> The deck as the adapter sees it.
  type, public :: cd_md_deck_info
    character(len=:), allocatable :: path
    type(text_line), allocatable :: lines(:)
    type(cd_md_point_row), allocatable :: points(:)
    logical :: has_dtm = .false.
    real(dp) :: dtm = 0
    logical :: has_bathymetry = .false.
    real(dp) :: rho_inf = 0.4_dp ! generalised-alpha rhoInf (docs/options.md; the library checks it)
    integer :: options_end = 0 ! last line of the OPTIONS section (0: none)
    integer, allocatable :: control_ids(:) ! ChannelID of each CONTROL row (ServoDyn's channels)
    integer :: own_fluid_line = 0 ! an OPTIONS row giving the deck its own current or waves (0: none)
    integer :: seastate_line = 0 ! MoorDyn-F's `SEASTATE WaterKin` row (0: none)
    character(len=:), allocatable :: own_fluid_key
  end type

  public :: cd_md_read_deck, cd_md_run_copy, cd_md_choose_step, cd_md_write_text, cd_md_delete_file

contains

  !> Reads the deck's lines, its OPTIONS dtM and bathymetry switch, and its POINTS rows.
  subroutine cd_md_read_deck(path, deck, err_msg)
    character(len=*), intent(in) :: path
    type(cd_md_deck_info), intent(out) :: deck
    character(len=:), allocatable, intent(out) :: err_msg
    character(len=:), allocatable :: section, record
    character(len=256) :: token1, token2
    integer :: k, n_tok, io, channel
    character(len=256) :: tokens(32)
    logical :: numeric
    real(dp), allocatable :: dynamic_rho_inf

    err_msg = ""
    deck%path = path
    call read_lines(path, deck%lines, err_msg)
    if (len(err_msg) > 0) return
    allocate(deck%points(0), deck%control_ids(0))
    section = ""
    do k = 1, size(deck%lines)
      record = strip_comment(deck%lines(k)%text)
      if (index(record, "---") > 0) then
        section = section_name(record)
        cycle
      end if
      call split(record, tokens, n_tok)
      if (n_tok == 0) cycle
      select case (section)
      case ("OPTIONS")
        deck%options_end = k
        if (n_tok < 2) cycle
        token1 = trim(tokens(1))
        token2 = lower(trim(tokens(2)))
        call note_own_fluid(deck, k, tokens, n_tok)
        if (trim(token2) == "dtm" .or. trim(token2) == "dt") then
          read (token1, *, iostat=io) deck%dtm
          if (io /= 0 .or. .not. (deck%dtm > 0 .and. deck%dtm < huge(1.0_dp))) then
            err_msg = deck_where(deck, k) // ": OPTION dtM value """ // trim(token1) // &
                """ must be a positive number"
            return
          end if
          deck%has_dtm = .true.
        else if (token2 == "rhoinf" .or. token2 == "rho_inf") then
          call read_rho_inf(token1)
        else if (lower(trim(tokens(1))) == "dynamic_solver" .and. n_tok >= 6) then
          ! keyword first; its optional sixth token overrides every rhoInf row
          call read_rho_inf(tokens(6))
        else if (token2 == "bathymetryfile" .or. token2 == "seafloorfile") then
          deck%has_bathymetry = lower(token1) /= "0" .and. lower(token1) /= "none"
        end if
      case ("POINTS")
        numeric = is_number(tokens(1))
        if (.not. numeric) cycle ! a column-name or units row
        if (n_tok < 5) then
          err_msg = deck_where(deck, k) // ": a POINTS row needs ID Type X Y Z"
          return
        end if
        call add_point(deck, k, tokens, err_msg)
        if (len(err_msg) > 0) return
      case ("CONTROL")
        ! ChannelID Line(s); the library validates the rows, the adapter only lists the channels
        ! it asks ServoDyn for (InitOut%CableCChanRqst).
        if (.not. is_number(tokens(1))) cycle
        read (tokens(1), *, iostat=io) channel
        if (io == 0) deck%control_ids = [deck%control_ids, channel]
      end select
    end do
    if (allocated(dynamic_rho_inf)) deck%rho_inf = dynamic_rho_inf
  contains
    subroutine read_rho_inf(text)
      character(len=*), intent(in) :: text
      real(dp) :: value
      read (text, *, iostat=io) value
      if (io /= 0) return ! the library names a bad value
      if (lower(trim(tokens(1))) == "dynamic_solver") then
        dynamic_rho_inf = value
      else
        deck%rho_inf = value
      end if
    end subroutine
  end subroutine

  !> The text of the run copy: the deck with the host's environment, the CableDyn step and a
  !> duration on whole steps as the last OPTIONS rows (the deck reader keeps the last row of a
  !> keyword), and every Coupled/Vessel point placed at platform pose `pose` (the deck gives
  !> them in platform axes). WtrDpth is not written beside a bathymetry file, which then sets
  !> the seabed.
  function cd_md_run_copy(deck, g, rho_w, water_depth, dt_cd, duration, pose) result(text)
    type(cd_md_deck_info), intent(in) :: deck
    real(dp), intent(in) :: g, rho_w, water_depth, dt_cd, duration
    type(cd_md_motion), intent(in) :: pose
    character(len=:), allocatable :: text
    character(len=:), allocatable :: host_rows
    integer :: k, row
    host_rows = "-- OpenFAST host values (CableDyn OpenFAST adapter): " // newline // &
        real_text(g) // " g" // newline // real_text(rho_w) // " rhoW" // newline
    if (.not. deck%has_bathymetry) host_rows = host_rows // real_text(water_depth) // " WtrDpth" // newline
    host_rows = host_rows // real_text(dt_cd) // " dtM" // newline // real_text(duration) // " TMax" // newline
    text = ""
    row = 0
    do k = 1, size(deck%lines)
      if (point_row_index(deck, k) > 0) then
        row = point_row_index(deck, k)
        text = text // placed_point_row(deck%lines(k)%text, deck%points(row), pose) // newline
      else if (k == deck%seastate_line) then
        ! MoorDyn-F's choice of SeaState's field: the adapter samples it at the nodes itself.
        text = text // "# " // deck%lines(k)%text // " (the OpenFAST adapter samples SeaState)" // newline
      else
        text = text // deck%lines(k)%text // newline
      end if
      if (k == deck%options_end) text = text // host_rows
    end do
    if (deck%options_end == 0) text = text // &
        "--------------------- OPTIONS ------------------------------------------" // newline // host_rows
  end function

  !> The CableDyn step: the largest multiple of the glue DT not above the deck's dtM (0.1 s
  !> when the deck has none), at least one glue DT. note says which rule applied; warn is true
  !> when the deck's dtM was changed. ok is false for a DT that is not a positive number.
  subroutine cd_md_choose_step(dt_glue, has_dtm, dtm, n_sub, dt_cd, note, warn, ok)
    real(dp), intent(in) :: dt_glue, dtm
    logical, intent(in) :: has_dtm
    integer, intent(out) :: n_sub
    real(dp), intent(out) :: dt_cd
    character(len=:), allocatable, intent(out) :: note
    logical, intent(out) :: warn, ok
    real(dp), parameter :: default_dtm = 0.1_dp, tolerance = 1.0e-9_dp
    real(dp) :: target, ratio
    character(len=64) :: buffer
    warn = .false.
    n_sub = 0
    dt_cd = 0
    ok = dt_glue > 0 .and. dt_glue < huge(1.0_dp)
    if (.not. ok) then
      note = "the glue DT must be a positive number"
      return
    end if
    target = default_dtm
    if (has_dtm) target = dtm
    ratio = target / dt_glue
    n_sub = max(1, int(ratio * (1 + tolerance)))
    dt_cd = n_sub * dt_glue
    write (buffer, '(es12.5, " s (", i0, " x glue DT;")') dt_cd, n_sub
    note = "CableDyn time step dtM = " // trim(adjustl(buffer)) // " "
    if (.not. has_dtm) then
      note = note // "the default )"
    else if (abs(ratio - nint(ratio)) <= tolerance * max(1.0_dp, ratio)) then
      note = note // "deck dtM )"
    else if (ratio < 1) then
      write (buffer, '(es12.5)') dtm
      note = note // "deck dtM " // trim(adjustl(buffer)) // " s is below the glue DT )"
    else
      write (buffer, '(es12.5)') dtm
      note = note // "deck dtM " // trim(adjustl(buffer)) // &
          " s is not a multiple of the glue DT: the largest multiple below it )"
      warn = .true.
    end if
  end subroutine

  !> Writes text to path (replacing it); err_msg names the path on failure.
  subroutine cd_md_write_text(path, text, err_msg)
    character(len=*), intent(in) :: path, text
    character(len=:), allocatable, intent(out) :: err_msg
    integer :: unit, io
    character(len=256) :: message
    err_msg = ""
    open (newunit=unit, file=path, access='stream', form='unformatted', status='replace', &
          action='write', iostat=io, iomsg=message)
    if (io == 0) write (unit, iostat=io, iomsg=message) text
    if (io /= 0) then
      err_msg = "cannot write the deck copy " // path // " (check that its folder is writable): " // &
          trim(message)
      return
    end if
    close (unit)
  end subroutine

  subroutine cd_md_delete_file(path)
    character(len=*), intent(in) :: path
    integer :: unit, io
    open (newunit=unit, file=path, status='old', iostat=io)
    if (io == 0) close (unit, status='delete')
  end subroutine

  ! ---- helpers -------------------------------------------------------------------------------

  subroutine read_lines(path, lines, err_msg)
    character(len=*), intent(in) :: path
    type(text_line), allocatable, intent(out) :: lines(:)
    character(len=:), allocatable, intent(inout) :: err_msg
    type(text_line), allocatable :: grown(:)
    character(len=512) :: chunk
    character(len=256) :: message
    character(len=:), allocatable :: line
    integer :: unit, io, n, got
    open (newunit=unit, file=path, status='old', action='read', iostat=io, iomsg=message)
    if (io /= 0) then
      err_msg = "cannot open the MooringFile " // path // ": " // trim(message)
      return
    end if
    allocate(lines(64))
    n = 0
    do
      line = ""
      do
        read (unit, '(a)', advance='no', size=got, iostat=io) chunk
        line = line // chunk(1:got)
        if (io /= 0) exit
      end do
      if (is_iostat_end(io) .and. len(line) == 0) exit
      if (io /= 0 .and. .not. is_iostat_eor(io) .and. .not. is_iostat_end(io)) then
        err_msg = "cannot read the MooringFile " // path
        close (unit)
        return
      end if
      n = n + 1
      if (n > size(lines)) then
        allocate(grown(2 * size(lines)))
        grown(1:size(lines)) = lines
        call move_alloc(grown, lines)
      end if
      lines(n)%text = line
      if (is_iostat_end(io)) exit
    end do
    close (unit)
    lines = lines(1:n)
  end subroutine

  !> Records the first OPTIONS row that gives the deck a fluid of its own (a current, waves, a
  !> WaterKin file or MoorDyn's Currents table): with SeaState's field at the nodes it would
  !> count twice. `none` and 0 are no fluid; WaterKin SEASTATE is SeaState's own.
  subroutine note_own_fluid(deck, k, tokens, n_tok)
    type(cd_md_deck_info), intent(inout) :: deck
    integer, intent(in) :: k, n_tok
    character(len=*), intent(in) :: tokens(:)
    character(len=:), allocatable :: key, value
    if (deck%own_fluid_line > 0 .or. n_tok < 2) return
    value = trim(lower(tokens(1)))
    key = trim(lower(tokens(min(n_tok, size(tokens)))))
    if (key == "current" .or. key == "waves" .or. key == "wavetrain") then
      if (value == "none") return
    else
      key = trim(lower(tokens(2)))
      if (key /= "waterkin" .and. key /= "wavekin" .and. key /= "currents") return
      if (value == "seastate" .and. key /= "currents") deck%seastate_line = k
      if (value == "0" .or. value == "none" .or. value == "seastate") return
    end if
    deck%own_fluid_line = k
    deck%own_fluid_key = trim(tokens(merge(2, n_tok, key == "waterkin" .or. key == "wavekin" .or. key == "currents")))
  end subroutine

  subroutine add_point(deck, k, tokens, err_msg)
    type(cd_md_deck_info), intent(inout) :: deck
    integer, intent(in) :: k
    character(len=*), intent(in) :: tokens(:)
    character(len=:), allocatable, intent(inout) :: err_msg
    type(cd_md_point_row) :: row
    integer :: io, c
    character(len=:), allocatable :: kind
    read (tokens(1), *, iostat=io) row%id
    do c = 1, 3
      if (io == 0) read (tokens(2 + c), *, iostat=io) row%position(c)
    end do
    if (io /= 0) then
      err_msg = deck_where(deck, k) // ": POINTS row ID and X Y Z must be numbers"
      return
    end if
    row%type_name = trim(tokens(2))
    row%deck_line = k
    kind = lower(row%type_name)
    ! MoorDyn v2's words for a host-driven point too (docs/deck_format.md, POINTS).
    row%coupled = kind == "coupled" .or. kind == "vessel" .or. kind == "fairlead" .or. &
        kind == "ves" .or. kind == "cpld"
    deck%points = [deck%points, row]
  end subroutine

  !> The POINTS row on deck line k (0: none).
  integer function point_row_index(deck, k)
    type(cd_md_deck_info), intent(in) :: deck
    integer, intent(in) :: k
    integer :: i
    point_row_index = 0
    do i = 1, size(deck%points)
      if (deck%points(i)%deck_line == k) point_row_index = i
    end do
  end function

  !> A Coupled/Vessel row with its X Y Z moved to pose (comments dropped); others unchanged.
  function placed_point_row(text, row, pose) result(placed)
    character(len=*), intent(in) :: text
    type(cd_md_point_row), intent(in) :: row
    type(cd_md_motion), intent(in) :: pose
    character(len=:), allocatable :: placed
    character(len=256) :: tokens(64)
    real(dp) :: x(3)
    integer :: n, c
    if (.not. row%coupled) then
      placed = text
      return
    end if
    call split(strip_comment(text), tokens, n)
    x = pose%r + matmul(pose%rot, row%position)
    placed = trim(tokens(1)) // " " // trim(tokens(2))
    do c = 1, 3
      placed = placed // " " // real_text(x(c))
    end do
    do c = 6, n
      placed = placed // " " // trim(tokens(c))
    end do
  end function

  !> The record without its comment: # and ! anywhere; -- at the start or after whitespace in
  !> a record with no --- (docs/deck_format.md, "Records, comments and tokens").
  function strip_comment(text) result(record)
    character(len=*), intent(in) :: text
    character(len=:), allocatable :: record
    integer :: cut, k
    cut = len(text) + 1
    k = scan(text, "#!")
    if (k > 0) cut = k
    if (index(text, "---") == 0) then
      do k = 1, len(text) - 1
        if (text(k:k + 1) /= "--") cycle
        if (k == 1) then
          cut = min(cut, k)
          exit
        end if
        if (is_space(text(k - 1:k - 1))) then
          cut = min(cut, k)
          exit
        end if
      end do
    end if
    record = text(1:cut - 1)
  end function

  !> A header's section: its non-dash text, whitespace collapsed, upper-cased, reduced to
  !> "OPTIONS", "POINTS" or the name itself; a name followed by a description counts.
  function section_name(record) result(name)
    character(len=*), intent(in) :: record
    character(len=:), allocatable :: name
    character(len=256) :: tokens(32)
    character(len=*), parameter :: point_names(6) = [character(len=21) :: "POINTS", &
        "CONNECTION PROPERTIES", "POINT PROPERTIES", "CONNECTS", "POINT LIST", "NODE PROPERTIES"]
    integer :: n, i
    character(len=:), allocatable :: bare
    bare = record
    do i = 1, len(bare)
      if (bare(i:i) == "-") bare(i:i) = " "
    end do
    call split(bare, tokens, n)
    name = ""
    do i = 1, n
      name = name // " " // upper(trim(tokens(i)))
    end do
    name = name(min(2, len(name) + 1):)
    if (starts_with_name(name, "OPTIONS") .or. starts_with_name(name, "SOLVER OPTIONS")) then
      name = "OPTIONS"
      return
    end if
    do i = 1, size(point_names)
      if (starts_with_name(name, trim(point_names(i)))) then
        name = "POINTS"
        return
      end if
    end do
  end function

  logical function starts_with_name(name, section)
    character(len=*), intent(in) :: name, section
    starts_with_name = name == section
    if (len(name) > len(section)) starts_with_name = name(1:len(section) + 1) == section // " "
  end function

  subroutine split(text, tokens, n)
    character(len=*), intent(in) :: text
    character(len=*), intent(out) :: tokens(:)
    integer, intent(out) :: n
    integer :: i, start
    n = 0
    tokens = ""
    i = 1
    do while (i <= len(text))
      if (is_space(text(i:i))) then
        i = i + 1
        cycle
      end if
      start = i
      do while (i <= len(text))
        if (is_space(text(i:i))) exit
        i = i + 1
      end do
      if (n < size(tokens)) then
        n = n + 1
        tokens(n) = text(start:i - 1)
      end if
    end do
  end subroutine

  logical function is_space(c)
    character, intent(in) :: c
    is_space = c == " " .or. iachar(c) == 9 .or. iachar(c) == 13 .or. iachar(c) == 10 .or. &
        iachar(c) == 11 .or. iachar(c) == 12
  end function

  logical function is_number(token)
    character(len=*), intent(in) :: token
    real(dp) :: x
    integer :: io
    is_number = verify(trim(token), "0123456789+-.eEdD") == 0 .and. len_trim(token) > 0
    if (is_number) then
      read (token, *, iostat=io) x
      is_number = io == 0
    end if
  end function

  function lower(text) result(out)
    character(len=*), intent(in) :: text
    character(len=len(text)) :: out
    integer :: i
    out = text
    do i = 1, len(out)
      if (out(i:i) >= "A" .and. out(i:i) <= "Z") out(i:i) = achar(iachar(out(i:i)) + 32)
    end do
  end function

  function upper(text) result(out)
    character(len=*), intent(in) :: text
    character(len=len(text)) :: out
    integer :: i
    out = text
    do i = 1, len(out)
      if (out(i:i) >= "a" .and. out(i:i) <= "z") out(i:i) = achar(iachar(out(i:i)) - 32)
    end do
  end function

  !> A real with 17 significant digits: read back, it is the same double.
  function real_text(x) result(text)
    real(dp), intent(in) :: x
    character(len=:), allocatable :: text
    character(len=32) :: buffer
    write (buffer, '(es25.16e3)') x
    text = trim(adjustl(buffer))
  end function

  function deck_where(deck, k) result(text)
    type(cd_md_deck_info), intent(in) :: deck
    integer, intent(in) :: k
    character(len=:), allocatable :: text
    character(len=16) :: buffer
    write (buffer, '(i0)') k
    text = deck%path // ":" // trim(buffer)
  end function

end module cabledyn_md_deck
