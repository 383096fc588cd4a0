!> Explicit interfaces to the core C ABI of libcabledyn (include/cabledyn/CableDyn_CAPI.h,
!> docs/capi.md) for Fortran 2008 hosts: handles are type(c_ptr), arrays real(c_double) and
!> integer(c_int), flags logical(c_bool). Every procedure is the C function itself (bind(C)),
!> so the conventions are the C ones: interleaved xyz, 1-based indices in arrays, column-major
!> Jacobians, a status in err_stat. cabledyn_check turns a status into a message.
module cabledyn_capi
  use, intrinsic :: iso_c_binding, only: c_ptr, c_int, c_int64_t, c_int8_t, c_double, c_bool, &
                                         c_char, c_null_char, c_null_ptr
  implicit none
  private

  integer(c_int), parameter, public :: CD_C_OK = 0, CD_C_BAD_HANDLE = 1, CD_C_ALLOC_FAIL = 2, &
                                       CD_C_BAD_INPUT = 3, CD_C_SOLVE_FAIL = 4, &
                                       CD_C_NOT_INITIALIZED = 5
  integer(c_int), parameter, public :: CD_C_MESSAGE_MAX = 1024
  integer(c_int), parameter, public :: CD_C_OBJ_LINE = 1, CD_C_OBJ_POINT = 2, CD_C_OBJ_BODY = 3, &
                                       CD_C_OBJ_ROD = 4
  integer(c_int), parameter, public :: CD_C_LINE_POSITION = 1, CD_C_LINE_VELOCITY = 2, &
                                       CD_C_LINE_TENSION = 3, CD_C_LINE_ACCELERATION = 4, &
                                       CD_C_LINE_CURVATURE = 5, CD_C_LINE_BEND_MOMENT = 6, &
                                       CD_C_LINE_DECLINATION = 7, CD_C_LINE_AZIMUTH = 8, &
                                       CD_C_LINE_SEGMENT_TENSION = 9
  integer(c_int), parameter, public :: CABLEDYN_CAPI_ABI_VERSION = 1, CABLEDYN_CAPI_ABI_MINOR = 4

  public :: CableDyn_GetVersion, CableDyn_GetVersionString, CableDyn_GetAbiMinor
  public :: CableDyn_Create, CableDyn_Close, CableDyn_IsInitialized, CableDyn_GetLastError
  public :: CableDyn_InitDeck, CableDyn_InitLine, CableDyn_InitLines
  public :: CableDyn_UpdateStates, CableDyn_UpdatePointFluidFields, CableDyn_Step
  public :: CableDyn_CalcOutput, CableDyn_CalcOutputDerivatives, CableDyn_GetCoupledMotion
  public :: CableDyn_NCoupledDOF, CableDyn_NPoints, CableDyn_NLines, CableDyn_NObjects
  public :: CableDyn_GetObjectInfo, CableDyn_GetLineValues, CableDyn_GetPointState
  public :: CableDyn_GetBodyState, CableDyn_GetRodState, CableDyn_EvalChannel
  public :: CableDyn_CheckpointSize, CableDyn_Checkpoint, CableDyn_Restore
  public :: CableDyn_NOutputChannels, CableDyn_GetOutputChannelInfo, CableDyn_CalcOutputChannels
  public :: CableDyn_NControlChannels, CableDyn_SetLineControl
  public :: CableDyn_EnableNodeFluidFields, CableDyn_NFluidNodes, CableDyn_GetFluidNodeCoordinates
  public :: CableDyn_UpdateNodeFluidFields
  public :: cabledyn_last_error, cabledyn_check, cabledyn_init_deck

  interface
    subroutine CableDyn_GetVersion(major, minor, patch, abi_version) bind(C, name="CableDyn_GetVersion")
      import :: c_int
      integer(c_int), intent(out) :: major, minor, patch, abi_version
    end subroutine
    subroutine CableDyn_GetVersionString(version, version_len) bind(C, name="CableDyn_GetVersionString")
      import :: c_char, c_int
      character(kind=c_char), intent(out) :: version(*)
      integer(c_int), value :: version_len
    end subroutine
    integer(c_int) function CableDyn_GetAbiMinor() bind(C, name="CableDyn_GetAbiMinor")
      import :: c_int
    end function
    subroutine CableDyn_Create(handle, err_stat) bind(C, name="CableDyn_Create")
      import :: c_ptr, c_int
      type(c_ptr), intent(out) :: handle
      integer(c_int), intent(out) :: err_stat
    end subroutine
    subroutine CableDyn_Close(handle, err_stat) bind(C, name="CableDyn_Close")
      import :: c_ptr, c_int
      type(c_ptr), intent(inout) :: handle
      integer(c_int), intent(out) :: err_stat
    end subroutine
    logical(c_bool) function CableDyn_IsInitialized(handle) bind(C, name="CableDyn_IsInitialized")
      import :: c_ptr, c_bool
      type(c_ptr), value :: handle
    end function
    subroutine CableDyn_GetLastError(handle, message, message_len) bind(C, name="CableDyn_GetLastError")
      import :: c_ptr, c_char, c_int
      type(c_ptr), value :: handle
      character(kind=c_char), intent(out) :: message(*)
      integer(c_int), value :: message_len
    end subroutine
    subroutine CableDyn_InitDeck(handle, deck_path, deck_path_len, err_stat) bind(C, name="CableDyn_InitDeck")
      import :: c_ptr, c_char, c_int
      type(c_ptr), value :: handle
      character(kind=c_char), intent(in) :: deck_path(*)
      integer(c_int), value :: deck_path_len
      integer(c_int), intent(out) :: err_stat
    end subroutine
    subroutine CableDyn_InitLine(handle, n_nodes, n_elem, q0, v0, elem_conn, l0, ea, rho_a, fixed_dofs, &
                                 n_fixed, tension_only, rho_inf, err_stat) bind(C, name="CableDyn_InitLine")
      import :: c_ptr, c_int, c_double
      type(c_ptr), value :: handle
      integer(c_int), value :: n_nodes, n_elem, n_fixed, tension_only
      real(c_double), intent(in) :: q0(*), v0(*), l0(*), ea(*), rho_a(*)
      integer(c_int), intent(in) :: elem_conn(*), fixed_dofs(*)
      real(c_double), value :: rho_inf
      integer(c_int), intent(out) :: err_stat
    end subroutine
    subroutine CableDyn_InitLines(handle, n_lines, n_nodes, n_elem, n_fixed, q0, v0, elem_conn, l0, ea, rho_a, &
                                  fixed_dofs, coupled_map, n_coupled_map, tension_only, rho_inf, err_stat) &
        bind(C, name="CableDyn_InitLines")
      import :: c_ptr, c_int, c_double
      type(c_ptr), value :: handle
      integer(c_int), value :: n_lines, n_coupled_map, tension_only
      integer(c_int), intent(in) :: n_nodes(*), n_elem(*), n_fixed(*), elem_conn(*), fixed_dofs(*), coupled_map(*)
      real(c_double), intent(in) :: q0(*), v0(*), l0(*), ea(*), rho_a(*)
      real(c_double), value :: rho_inf
      integer(c_int), intent(out) :: err_stat
    end subroutine
    subroutine CableDyn_UpdateStates(handle, q, v, a, n_coupled_dof, err_stat) bind(C, name="CableDyn_UpdateStates")
      import :: c_ptr, c_int, c_double
      type(c_ptr), value :: handle
      real(c_double), intent(in) :: q(*), v(*), a(*)
      integer(c_int), value :: n_coupled_dof
      integer(c_int), intent(out) :: err_stat
    end subroutine
    subroutine CableDyn_UpdatePointFluidFields(handle, fluid_velocity, fluid_acceleration, waterline_z, n_point, &
                                               fluid_density, err_stat) bind(C, name="CableDyn_UpdatePointFluidFields")
      import :: c_ptr, c_int, c_double
      type(c_ptr), value :: handle
      real(c_double), intent(in) :: fluid_velocity(*), fluid_acceleration(*), waterline_z(*)
      integer(c_int), value :: n_point
      real(c_double), value :: fluid_density
      integer(c_int), intent(out) :: err_stat
    end subroutine
    subroutine CableDyn_Step(handle, dt, q, v, a, n_coupled_dof, converged, stalled, n_iter, err_stat) &
        bind(C, name="CableDyn_Step")
      import :: c_ptr, c_int, c_double, c_bool
      type(c_ptr), value :: handle
      real(c_double), value :: dt
      real(c_double), intent(in) :: q(*), v(*), a(*)
      integer(c_int), value :: n_coupled_dof
      logical(c_bool), intent(out) :: converged, stalled
      integer(c_int), intent(out) :: n_iter, err_stat
    end subroutine
    subroutine CableDyn_CalcOutput(handle, coupled_loads, n_coupled_dof, err_stat) bind(C, name="CableDyn_CalcOutput")
      import :: c_ptr, c_int, c_double
      type(c_ptr), value :: handle
      real(c_double), intent(out) :: coupled_loads(*)
      integer(c_int), value :: n_coupled_dof
      integer(c_int), intent(out) :: err_stat
    end subroutine
    subroutine CableDyn_CalcOutputDerivatives(handle, q, v, a, n_coupled_dof, eps_fd, coupled_loads, dload_dq, &
                                              dload_dv, dload_da, added_mass, err_stat) &
        bind(C, name="CableDyn_CalcOutputDerivatives")
      import :: c_ptr, c_int, c_double
      type(c_ptr), value :: handle
      real(c_double), intent(in) :: q(*), v(*), a(*)
      integer(c_int), value :: n_coupled_dof
      real(c_double), value :: eps_fd
      real(c_double), intent(out) :: coupled_loads(*), dload_dq(*), dload_dv(*), dload_da(*), added_mass(*)
      integer(c_int), intent(out) :: err_stat
    end subroutine
    subroutine CableDyn_GetCoupledMotion(handle, q, v, a, n_coupled_dof, err_stat) &
        bind(C, name="CableDyn_GetCoupledMotion")
      import :: c_ptr, c_int, c_double
      type(c_ptr), value :: handle
      real(c_double), intent(out) :: q(*), v(*), a(*)
      integer(c_int), value :: n_coupled_dof
      integer(c_int), intent(out) :: err_stat
    end subroutine
    integer(c_int) function CableDyn_NCoupledDOF(handle, err_stat) bind(C, name="CableDyn_NCoupledDOF")
      import :: c_ptr, c_int
      type(c_ptr), value :: handle
      integer(c_int), intent(out) :: err_stat
    end function
    integer(c_int) function CableDyn_NPoints(handle, err_stat) bind(C, name="CableDyn_NPoints")
      import :: c_ptr, c_int
      type(c_ptr), value :: handle
      integer(c_int), intent(out) :: err_stat
    end function
    integer(c_int) function CableDyn_NLines(handle, err_stat) bind(C, name="CableDyn_NLines")
      import :: c_ptr, c_int
      type(c_ptr), value :: handle
      integer(c_int), intent(out) :: err_stat
    end function
    integer(c_int) function CableDyn_NObjects(handle, kind, err_stat) bind(C, name="CableDyn_NObjects")
      import :: c_ptr, c_int
      type(c_ptr), value :: handle
      integer(c_int), value :: kind
      integer(c_int), intent(out) :: err_stat
    end function
    subroutine CableDyn_GetObjectInfo(handle, kind, index, id, n_nodes, subtype, err_stat) &
        bind(C, name="CableDyn_GetObjectInfo")
      import :: c_ptr, c_int
      type(c_ptr), value :: handle
      integer(c_int), value :: kind, index
      integer(c_int), intent(out) :: id, n_nodes, subtype, err_stat
    end subroutine
    subroutine CableDyn_GetLineValues(handle, index, quantity, out, n_out, err_stat) bind(C, name="CableDyn_GetLineValues")
      import :: c_ptr, c_int, c_double
      type(c_ptr), value :: handle
      integer(c_int), value :: index, quantity, n_out
      real(c_double), intent(out) :: out(*)
      integer(c_int), intent(out) :: err_stat
    end subroutine
    subroutine CableDyn_GetPointState(handle, index, pos, vel, force, err_stat) bind(C, name="CableDyn_GetPointState")
      import :: c_ptr, c_int, c_double
      type(c_ptr), value :: handle
      integer(c_int), value :: index
      real(c_double), intent(out) :: pos(3), vel(3), force(3)
      integer(c_int), intent(out) :: err_stat
    end subroutine
    subroutine CableDyn_GetBodyState(handle, index, pose, vel, acc, wrench, err_stat) bind(C, name="CableDyn_GetBodyState")
      import :: c_ptr, c_int, c_double
      type(c_ptr), value :: handle
      integer(c_int), value :: index
      real(c_double), intent(out) :: pose(6), vel(6), acc(6), wrench(6)
      integer(c_int), intent(out) :: err_stat
    end subroutine
    subroutine CableDyn_GetRodState(handle, index, nodes, n_nodes, pose, vel, wrench, err_stat) &
        bind(C, name="CableDyn_GetRodState")
      import :: c_ptr, c_int, c_double
      type(c_ptr), value :: handle
      integer(c_int), value :: index, n_nodes
      real(c_double), intent(out) :: nodes(*), pose(6), vel(6), wrench(6)
      integer(c_int), intent(out) :: err_stat
    end subroutine
    subroutine CableDyn_EvalChannel(handle, token, token_len, value, err_stat) bind(C, name="CableDyn_EvalChannel")
      import :: c_ptr, c_char, c_int, c_double
      type(c_ptr), value :: handle
      character(kind=c_char), intent(in) :: token(*)
      integer(c_int), value :: token_len
      real(c_double), intent(out) :: value
      integer(c_int), intent(out) :: err_stat
    end subroutine
    subroutine CableDyn_CheckpointSize(handle, n_bytes, err_stat) bind(C, name="CableDyn_CheckpointSize")
      import :: c_ptr, c_int, c_int64_t
      type(c_ptr), value :: handle
      integer(c_int64_t), intent(out) :: n_bytes
      integer(c_int), intent(out) :: err_stat
    end subroutine
    subroutine CableDyn_Checkpoint(handle, buffer, buffer_len, err_stat) bind(C, name="CableDyn_Checkpoint")
      import :: c_ptr, c_int, c_int8_t, c_int64_t
      type(c_ptr), value :: handle
      integer(c_int8_t), intent(out) :: buffer(*)
      integer(c_int64_t), value :: buffer_len
      integer(c_int), intent(out) :: err_stat
    end subroutine
    subroutine CableDyn_Restore(handle, buffer, buffer_len, err_stat) bind(C, name="CableDyn_Restore")
      import :: c_ptr, c_int, c_int8_t, c_int64_t
      type(c_ptr), value :: handle
      integer(c_int8_t), intent(in) :: buffer(*)
      integer(c_int64_t), value :: buffer_len
      integer(c_int), intent(out) :: err_stat
    end subroutine
    ! Output channels (ABI 1.3).
    function CableDyn_NOutputChannels(handle, err_stat) result(n) bind(C, name="CableDyn_NOutputChannels")
      import :: c_ptr, c_int
      type(c_ptr), value :: handle
      integer(c_int), intent(out) :: err_stat
      integer(c_int) :: n
    end function
    subroutine CableDyn_GetOutputChannelInfo(handle, index, name, name_len, unit, unit_len, err_stat) &
        bind(C, name="CableDyn_GetOutputChannelInfo")
      import :: c_ptr, c_char, c_int
      type(c_ptr), value :: handle
      integer(c_int), value :: index, name_len, unit_len
      character(kind=c_char), intent(out) :: name(*), unit(*)
      integer(c_int), intent(out) :: err_stat
    end subroutine
    subroutine CableDyn_CalcOutputChannels(handle, values, n_values, err_stat) bind(C, name="CableDyn_CalcOutputChannels")
      import :: c_ptr, c_int, c_double
      type(c_ptr), value :: handle
      real(c_double), intent(out) :: values(*)
      integer(c_int), value :: n_values
      integer(c_int), intent(out) :: err_stat
    end subroutine
    ! Active line control (ABI 1.3): ServoDyn's CableDeltaL / CableDeltaLdot by channel.
    subroutine CableDyn_NControlChannels(handle, n_channels, err_stat) bind(C, name="CableDyn_NControlChannels")
      import :: c_ptr, c_int
      type(c_ptr), value :: handle
      integer(c_int), intent(out) :: n_channels, err_stat
    end subroutine
    subroutine CableDyn_SetLineControl(handle, n_channels, delta_l, delta_l_dot, err_stat) &
        bind(C, name="CableDyn_SetLineControl")
      import :: c_ptr, c_int, c_double
      type(c_ptr), value :: handle
      integer(c_int), value :: n_channels
      real(c_double), intent(in) :: delta_l(*), delta_l_dot(*)
      integer(c_int), intent(out) :: err_stat
    end subroutine
    ! Host-sampled fluid at the line nodes (ABI 1.4): SeaState kinematics, held over a step.
    subroutine CableDyn_EnableNodeFluidFields(handle, n_nodes, err_stat) &
        bind(C, name="CableDyn_EnableNodeFluidFields")
      import :: c_ptr, c_int
      type(c_ptr), value :: handle
      integer(c_int), intent(out) :: n_nodes, err_stat
    end subroutine
    integer(c_int) function CableDyn_NFluidNodes(handle, err_stat) bind(C, name="CableDyn_NFluidNodes")
      import :: c_ptr, c_int
      type(c_ptr), value :: handle
      integer(c_int), intent(out) :: err_stat
    end function
    subroutine CableDyn_GetFluidNodeCoordinates(handle, r, n_nodes, err_stat) &
        bind(C, name="CableDyn_GetFluidNodeCoordinates")
      import :: c_ptr, c_int, c_double
      type(c_ptr), value :: handle
      real(c_double), intent(out) :: r(*)
      integer(c_int), value :: n_nodes
      integer(c_int), intent(out) :: err_stat
    end subroutine
    subroutine CableDyn_UpdateNodeFluidFields(handle, fluid_velocity, fluid_acceleration, waterline_z, &
        n_nodes, err_stat) bind(C, name="CableDyn_UpdateNodeFluidFields")
      import :: c_ptr, c_int, c_double
      type(c_ptr), value :: handle
      real(c_double), intent(in) :: fluid_velocity(*), fluid_acceleration(*), waterline_z(*)
      integer(c_int), value :: n_nodes
      integer(c_int), intent(out) :: err_stat
    end subroutine
  end interface

contains

  !> The last error text of handle (c_null_ptr: this thread's handle-less calls), trimmed.
  function cabledyn_last_error(handle) result(text)
    type(c_ptr), intent(in) :: handle
    character(len=:), allocatable :: text
    character(kind=c_char) :: buffer(CD_C_MESSAGE_MAX + 1)
    integer :: n
    call CableDyn_GetLastError(handle, buffer, CD_C_MESSAGE_MAX + 1)
    n = 0
    do while (n < CD_C_MESSAGE_MAX .and. buffer(n + 1) /= c_null_char)
      n = n + 1
    end do
    allocate(character(len=n) :: text)
    text = transfer(buffer(1:n), text)
  end function

  !> True if err_stat is CD_C_OK; otherwise writes "<where> failed (status s): <last error>" to
  !> the error unit and returns false.
  logical function cabledyn_check(err_stat, handle, where)
    use, intrinsic :: iso_fortran_env, only: error_unit
    integer(c_int), intent(in) :: err_stat
    type(c_ptr), intent(in) :: handle
    character(len=*), intent(in) :: where
    cabledyn_check = err_stat == CD_C_OK
    if (.not. cabledyn_check) write (error_unit, '(a, " failed (status ", i0, "): ", a)') &
        where, err_stat, cabledyn_last_error(handle)
  end function

  !> CableDyn_InitDeck with a Fortran string (trailing blanks are ignored by the library).
  subroutine cabledyn_init_deck(handle, path, err_stat)
    type(c_ptr), intent(in) :: handle
    character(len=*), intent(in) :: path
    integer(c_int), intent(out) :: err_stat
    call CableDyn_InitDeck(handle, path, int(len(path), c_int), err_stat)
  end subroutine

end module cabledyn_capi
