!> CableDyn as OpenFAST's mooring module, under the name OpenFAST's glue code already calls:
!> `module MoorDyn` with MoorDyn-F's routine signatures over the adapter core
!> (cabledyn_md_core.f90) and the types OpenFAST's registry tool generates from this folder's
!> MoorDyn_Registry.txt (docs/openfast.md). One interface node per turbine carries the deck's
!> Coupled points; x%states holds the whole CableDyn model as packed checkpoint bytes.
!> Built only inside an OpenFAST tree (this folder's CMakeLists.txt); not compiled by CableDyn's
!> own build, which tests the core below it.
module MoorDyn
  use MoorDyn_Types
  use NWTC_Library
  use SeaSt_WaveField, only: WaveField_GetNodeWaveKin
  use, intrinsic :: iso_c_binding, only: c_int8_t, c_int64_t, c_double
  use cabledyn_md_kinematics, only: cd_md_motion
  use cabledyn_md_core
  implicit none
  private

  type(ProgDesc), parameter :: MD_ProgDesc = ProgDesc('MoorDyn (CableDyn adapter)', 'v0.1.0', '2026-12-13')

  public :: MD_Init, MD_UpdateStates, MD_CalcOutput, MD_CalcContStateDeriv, MD_End
  public :: MD_JacobianPContState, MD_JacobianPInput, MD_JacobianPDiscState, MD_JacobianPConstrState

  ! The adapter cores of this process, each with the (session, slot) of the MD_Init that made
  ! it. A restart unpacks p in a new process without MD_Init: its (p%Session, p%Slot) is not
  ! here, and the core is rebuilt from p's plain data once, then found again.
  type(cd_md_core), allocatable, save :: cores(:)
  integer(IntKi), allocatable, save :: origin_session(:), origin_slot(:)
  integer(IntKi), save :: this_session = 0

  ! The SeaState field the sampler reads during one core call (the core calls it back; an
  ! internal procedure holding p and m would need an executable-stack trampoline). Per thread:
  ! FAST.Farm steps turbines in parallel.
  type(SeaSt_WaveFieldType), pointer, save :: sampling_field => null()
  type(GridInterp_MiscVarType), save :: sampling_workspace
  !$omp threadprivate(sampling_field, sampling_workspace)

contains

  subroutine MD_Init(InitInp, u, p, x, xd, z, other, y, m, DTcoupling, InitOut, ErrStat, ErrMsg)
    type(MD_InitInputType), intent(in) :: InitInp
    type(MD_InputType), intent(out) :: u
    type(MD_ParameterType), intent(out) :: p
    type(MD_ContinuousStateType), intent(out) :: x
    type(MD_DiscreteStateType), intent(out) :: xd
    type(MD_ConstraintStateType), intent(out) :: z
    type(MD_OtherStateType), intent(out) :: other
    type(MD_OutputType), intent(out) :: y
    type(MD_MiscVarType), intent(out) :: m
    real(DbKi), intent(inout) :: DTcoupling
    type(MD_InitOutputType), intent(out) :: InitOut
    integer(IntKi), intent(out) :: ErrStat
    character(*), intent(out) :: ErrMsg
    type(cd_md_core) :: core
    type(cd_md_host) :: host
    integer(c_int8_t), allocatable :: bytes(:)
    integer :: status, k, n_control
    character(len=:), allocatable :: message
    integer(IntKi) :: ErrStat2
    character(ErrMsgLen) :: ErrMsg2

    ErrStat = ErrID_None
    ErrMsg = ""
    InitOut%Ver = MD_ProgDesc
    call DispNVD(MD_ProgDesc)
    if (InitInp%FarmSize > 0) then
      call SetErrStat(ErrID_Fatal, "CableDyn does not carry FAST.Farm's farm-level mooring yet " // &
                      "(Mod_SharedMooring); use it per turbine (CompMooring = 3)", ErrStat, ErrMsg, "MD_Init")
      return
    end if
    if (.not. InitInp%UsePrimaryInputFile) then
      call SetErrStat(ErrID_Fatal, "CableDyn reads its deck from InitInp%FileName", ErrStat, ErrMsg, "MD_Init")
      return
    end if
    host%g = InitInp%g
    host%rho_w = InitInp%rhoW
    host%water_depth = InitInp%WtrDepth
    host%platform_init = InitInp%PtfmInit(:, 1)
    host%t_max = InitInp%Tmax
    host%dt_glue = DTcoupling
    host%t_start = 0
    ! SeaState's waves or current drive the line nodes' hydrodynamics (the original's default
    ! fluid source): sampled at the nodes the library publishes, every CableDyn step.
    host%node_fluid = sea_has_fluid(InitInp%WaveField)
    if (host%node_fluid) p%WaveField => InitInp%WaveField
    sampling_field => p%WaveField
    sampling_workspace = m%WaveField_m
    call cd_md_init(core, trim(InitInp%FileName), host, bytes, status, message, sample_sea_state)
    m%WaveField_m = sampling_workspace
    sampling_field => null()
    if (status >= CD_MD_SEVERE) then
      call SetErrStat(ErrID_Fatal, message, ErrStat, ErrMsg, "MD_Init")
      return
    end if
    call WrScr(" " // message)
    if (host%node_fluid) call WrScr(" CableDyn: SeaState wave/current kinematics drive the mooring hydro (" // &
        trim(Num2LStr(cd_md_fluid_node_count(core))) // " sampling nodes, refreshed every mooring step).")
    p%NodeFluid = host%node_fluid
    if (status == CD_MD_WARN) call SetErrStat(ErrID_Warn, message, ErrStat, ErrMsg, "MD_Init")

    call keep_core(core, p)
    call save_plain_data(core, p)
    p%RootName = trim(InitInp%RootName) // ".MD"
    p%VisMeshes = .false. ! no line meshes yet
    p%nTurbines = 1
    call AllocAry(p%nCpldPoints, 1, "p%nCpldPoints", ErrStat2, ErrMsg2); if (Failed()) return
    p%nCpldPoints(1) = size(core%driven_block)
    allocate(p%VisRodsDiam(0))
    call pack_words(bytes, x%states)

    call interface_meshes(core, u, y, ErrStat2, ErrMsg2); if (Failed()) return
    ! ServoDyn's cable control as MoorDyn-F sizes it: one DeltaL/DeltaLdot per channel up to the
    ! deck's highest CONTROL ChannelID, requested where a CONTROL row assigns the channel (the
    ! glue may enlarge the arrays to ServoDyn's channel count; the extra ones are ignored).
    n_control = cd_md_control_count(core)
    call AllocAry(u%DeltaL, n_control, "u%DeltaL", ErrStat2, ErrMsg2); if (Failed()) return
    call AllocAry(u%DeltaLdot, n_control, "u%DeltaLdot", ErrStat2, ErrMsg2); if (Failed()) return
    call AllocAry(InitOut%CableCChanRqst, n_control, "InitOut%CableCChanRqst", ErrStat2, ErrMsg2); if (Failed()) return
    u%DeltaL = 0
    u%DeltaLdot = 0
    InitOut%CableCChanRqst = core%control_requested
    if (n_control > 0 .and. InitInp%Linearize) then
      ! DeltaL is not registered as a linearization input (the original rejects CONTROL there).
      call SetErrStat(ErrID_Fatal, "CableDyn: OpenFAST linearization of a deck with CONTROL rows is not " // &
                      "supported (ServoDyn's DeltaL is not a linearization input)", ErrStat, ErrMsg, "MD_Init")
      return
    end if
    if (n_control > 0) call WrScr(" CableDyn: " // trim(Num2LStr(n_control)) // &
                                  " CONTROL channel(s) take ServoDyn's CableDeltaL / CableDeltaLdot")
    ! The deck's OUTPUTS channels are the module's WriteOutput, in deck order (OpenFAST writes
    ! them to its .out beside the other modules'); names and units as CableDyn reports them.
    p%NumOuts = cd_md_channel_count(core)
    allocate(y%WriteOutput(p%NumOuts), InitOut%WriteOutputHdr(p%NumOuts), InitOut%WriteOutputUnt(p%NumOuts))
    y%WriteOutput = 0.0_ReKi
    do k = 1, p%NumOuts
      call cd_md_channel_info(core, k, InitOut%WriteOutputHdr(k), InitOut%WriteOutputUnt(k), status, message)
      if (status /= CD_MD_OK) then
        call SetErrStat(ErrID_Fatal, message, ErrStat, ErrMsg, "MD_Init")
        return
      end if
    end do
    allocate(m%dxdt_lin%states(0))
    xd%dummy = 0
    z%dummy = 0
    other%dummy = 0
    call init_vars(InitOut%Vars, u, y, m, InitInp%Linearize, ErrStat2, ErrMsg2); if (Failed()) return

  contains
    logical function Failed()
      call SetErrStat(ErrStat2, ErrMsg2, ErrStat, ErrMsg, "MD_Init")
      Failed = ErrStat >= AbortErrLev
    end function
  end subroutine

  subroutine MD_UpdateStates(t, n, u, t_array, p, x, xd, z, other, m, ErrStat, ErrMsg)
    real(DbKi), intent(in) :: t
    integer(IntKi), intent(in) :: n
    type(MD_InputType), intent(inout) :: u(:)
    real(DbKi), intent(in) :: t_array(:)
    type(MD_ParameterType), intent(inout) :: p
    type(MD_ContinuousStateType), intent(inout) :: x
    type(MD_DiscreteStateType), intent(inout) :: xd
    type(MD_ConstraintStateType), intent(inout) :: z
    type(MD_OtherStateType), intent(inout) :: other
    type(MD_MiscVarType), intent(inout) :: m
    integer(IntKi), intent(out) :: ErrStat
    character(*), intent(out) :: ErrMsg
    type(cd_md_motion) :: motions(size(u))
    integer(c_int8_t), allocatable :: bytes(:)
    real(c_double), allocatable :: delta_l(:, :), delta_l_dot(:, :)
    integer :: k, status, slot, n_control
    character(len=:), allocatable :: message

    ErrStat = ErrID_None
    ErrMsg = ""
    slot = core_slot(p)
    do k = 1, size(u)
      motions(k) = interface_motion(u(k)%CoupledKinematics(1))
    end do
    ! Each input's first n_control DeltaL/DeltaLdot (the glue may send ServoDyn's longer arrays).
    n_control = cd_md_control_count(cores(slot))
    allocate(delta_l(n_control, size(u)), delta_l_dot(n_control, size(u)))
    do k = 1, size(u)
      if (n_control == 0) exit
      if (.not. (allocated(u(k)%DeltaL) .and. allocated(u(k)%DeltaLdot))) then
        call SetErrStat(ErrID_Fatal, "CableDyn: the deck has CONTROL rows, but u%DeltaL is not allocated", &
                        ErrStat, ErrMsg, "MD_UpdateStates")
        return
      end if
      if (size(u(k)%DeltaL) < n_control .or. size(u(k)%DeltaLdot) < n_control) then
        call SetErrStat(ErrID_Fatal, "CableDyn: the deck's CONTROL rows use " // trim(Num2LStr(n_control)) // &
                        " channel(s), but u%DeltaL carries " // trim(Num2LStr(size(u(k)%DeltaL))), &
                        ErrStat, ErrMsg, "MD_UpdateStates")
        return
      end if
      delta_l(:, k) = real(u(k)%DeltaL(1:n_control), c_double)
      delta_l_dot(:, k) = real(u(k)%DeltaLdot(1:n_control), c_double)
    end do
    call unpack_words(x%states, bytes)
    if (p%NodeFluid) then
      sampling_field => p%WaveField
      sampling_workspace = m%WaveField_m
      call cd_md_update_states(cores(slot), t, int(n), motions, real(t_array, c_double), bytes, status, message, &
                               delta_l, delta_l_dot, sample_sea_state)
      m%WaveField_m = sampling_workspace
      sampling_field => null()
    else
      call cd_md_update_states(cores(slot), t, int(n), motions, real(t_array, c_double), bytes, status, message, &
                               delta_l, delta_l_dot)
    end if
    if (status /= CD_MD_OK) call SetErrStat(status, message, ErrStat, ErrMsg, "MD_UpdateStates")
    if (status >= CD_MD_SEVERE) return
    call pack_words(bytes, x%states)
  end subroutine

  subroutine MD_CalcOutput(t, u, p, x, xd, z, other, y, m, ErrStat, ErrMsg)
    real(DbKi), intent(in) :: t
    type(MD_InputType), intent(in) :: u
    type(MD_ParameterType), intent(in) :: p
    type(MD_ContinuousStateType), intent(in) :: x
    type(MD_DiscreteStateType), intent(in) :: xd
    type(MD_ConstraintStateType), intent(in) :: z
    type(MD_OtherStateType), intent(in) :: other
    type(MD_OutputType), intent(inout) :: y
    type(MD_MiscVarType), intent(inout) :: m
    integer(IntKi), intent(inout) :: ErrStat
    character(*), intent(inout) :: ErrMsg
    integer(c_int8_t), allocatable :: bytes(:)
    real(c_double) :: force(3), moment(3)
    real(c_double), allocatable :: channels(:)
    integer :: status, slot
    character(len=:), allocatable :: message

    ErrStat = ErrID_None
    ErrMsg = ""
    slot = core_slot(p)
    call unpack_words(x%states, bytes)
    call cd_md_calc_output(cores(slot), t, interface_motion(u%CoupledKinematics(1)), bytes, force, moment, &
                           status, message)
    if (status /= CD_MD_OK) call SetErrStat(status, message, ErrStat, ErrMsg, "MD_CalcOutput")
    if (status >= CD_MD_SEVERE) return
    y%CoupledLoads(1)%Force(:, 1) = real(force, ReKi)
    y%CoupledLoads(1)%Moment(:, 1) = real(moment, ReKi)
    if (size(y%WriteOutput) > 0) then
      allocate(channels(size(y%WriteOutput)))
      call cd_md_channel_values(cores(slot), channels, status, message)
      if (status /= CD_MD_OK) then
        call SetErrStat(ErrID_Fatal, message, ErrStat, ErrMsg, "MD_CalcOutput")
        return
      end if
      y%WriteOutput = real(channels, ReKi)
    end if
  end subroutine

  !> CableDyn's state is not a vector of node positions and velocities: no continuous state is
  !> registered, and the derivative is empty.
  subroutine MD_CalcContStateDeriv(t, u, p, x, xd, z, other, m, dxdt, ErrStat, ErrMsg)
    real(DbKi), intent(in) :: t
    type(MD_InputType), intent(in) :: u
    type(MD_ParameterType), intent(in) :: p
    type(MD_ContinuousStateType), intent(in) :: x
    type(MD_DiscreteStateType), intent(in) :: xd
    type(MD_ConstraintStateType), intent(in) :: z
    type(MD_OtherStateType), intent(in) :: other
    type(MD_MiscVarType), intent(inout) :: m
    type(MD_ContinuousStateType), intent(inout) :: dxdt
    integer(IntKi), intent(out) :: ErrStat
    character(*), intent(out) :: ErrMsg
    ErrStat = ErrID_None
    ErrMsg = ""
    if (allocated(dxdt%states)) deallocate(dxdt%states)
    allocate(dxdt%states(0))
  end subroutine

  subroutine MD_End(u, p, x, xd, z, other, y, m, ErrStat, ErrMsg)
    type(MD_InputType), intent(inout) :: u
    type(MD_ParameterType), intent(inout) :: p
    type(MD_ContinuousStateType), intent(inout) :: x
    type(MD_DiscreteStateType), intent(inout) :: xd
    type(MD_ConstraintStateType), intent(inout) :: z
    type(MD_OtherStateType), intent(inout) :: other
    type(MD_OutputType), intent(inout) :: y
    type(MD_MiscVarType), intent(inout) :: m
    integer(IntKi), intent(out) :: ErrStat
    character(*), intent(out) :: ErrMsg
    integer(IntKi) :: ErrStat2
    character(ErrMsgLen) :: ErrMsg2
    ErrStat = ErrID_None
    ErrMsg = ""
    if (allocated(cores)) call cd_md_end(cores(core_slot(p)))
    call MD_DestroyInput(u, ErrStat2, ErrMsg2)
    call MD_DestroyParam(p, ErrStat2, ErrMsg2)
    call MD_DestroyContState(x, ErrStat2, ErrMsg2)
    call MD_DestroyDiscState(xd, ErrStat2, ErrMsg2)
    call MD_DestroyConstrState(z, ErrStat2, ErrMsg2)
    call MD_DestroyOtherState(other, ErrStat2, ErrMsg2)
    call MD_DestroyOutput(y, ErrStat2, ErrMsg2)
    call MD_DestroyMisc(m, ErrStat2, ErrMsg2)
  end subroutine

  !> dY/du from the library's analytic load derivatives (cd_md_jacobian_input): the rows are
  !> CoupledLoads' force and moment, the columns CoupledKinematics' six motion fields in
  !> OpenFAST's MotionFields order. No continuous state is registered, so dX/du is 0 x Nu.
  subroutine MD_JacobianPInput(Vars, t, u, p, x, xd, z, OtherState, y, m, ErrStat, ErrMsg, dYdu, dXdu, dXddu, dZdu)
    type(ModVarsType), intent(in) :: Vars
    real(DbKi), intent(in) :: t
    type(MD_InputType), intent(inout) :: u
    type(MD_ParameterType), intent(in) :: p
    type(MD_ContinuousStateType), intent(in) :: x
    type(MD_DiscreteStateType), intent(in) :: xd
    type(MD_ConstraintStateType), intent(in) :: z
    type(MD_OtherStateType), intent(in) :: OtherState
    type(MD_OutputType), intent(inout) :: y
    type(MD_MiscVarType), intent(inout) :: m
    integer(IntKi), intent(out) :: ErrStat
    character(*), intent(out) :: ErrMsg
    real(R8Ki), allocatable, optional, intent(inout) :: dYdu(:, :), dXdu(:, :), dXddu(:, :), dZdu(:, :)
    integer(c_int8_t), allocatable :: bytes(:)
    real(c_double) :: jacobian(6, 18), force(3), moment(3)
    integer :: status, slot
    character(len=:), allocatable :: message

    ErrStat = ErrID_None
    ErrMsg = ""
    if (present(dYdu)) then
      slot = core_slot(p)
      call unpack_words(x%states, bytes)
      call cd_md_jacobian_input(cores(slot), t, interface_motion(u%CoupledKinematics(1)), bytes, jacobian, &
                                force, moment, status, message)
      if (status /= CD_MD_OK) call SetErrStat(status, message, ErrStat, ErrMsg, "MD_JacobianPInput")
      if (status >= CD_MD_SEVERE) return
      if (.not. allocated(dYdu)) allocate(dYdu(m%Jac%Ny, m%Jac%Nu))
      dYdu = 0
      ! CoupledLoads then WriteOutput (none) in the rows; CoupledKinematics first in the columns.
      dYdu(1:6, 1:18) = jacobian
    end if
    if (present(dXdu)) then
      if (.not. allocated(dXdu)) allocate(dXdu(0, m%Jac%Nu))
    end if
    if (present(dXddu)) then
      if (allocated(dXddu)) deallocate(dXddu)
    end if
    if (present(dZdu)) then
      if (allocated(dZdu)) deallocate(dZdu)
    end if
  end subroutine

  subroutine MD_JacobianPContState(Vars, t, u, p, x, xd, z, OtherState, y, m, ErrStat, ErrMsg, dYdx, dXdx, dXddx, dZdx)
    type(ModVarsType), intent(in) :: Vars
    real(DbKi), intent(in) :: t
    type(MD_InputType), intent(inout) :: u
    type(MD_ParameterType), intent(in) :: p
    type(MD_ContinuousStateType), intent(in) :: x
    type(MD_DiscreteStateType), intent(in) :: xd
    type(MD_ConstraintStateType), intent(in) :: z
    type(MD_OtherStateType), intent(in) :: OtherState
    type(MD_OutputType), intent(inout) :: y
    type(MD_MiscVarType), intent(inout) :: m
    integer(IntKi), intent(out) :: ErrStat
    character(*), intent(out) :: ErrMsg
    real(R8Ki), allocatable, optional, intent(inout) :: dYdx(:, :), dXdx(:, :), dXddx(:, :), dZdx(:, :)
    ErrStat = ErrID_None
    ErrMsg = ""
    if (present(dYdx)) then
      if (.not. allocated(dYdx)) allocate(dYdx(m%Jac%Ny, 0))
    end if
    if (present(dXdx)) then
      if (.not. allocated(dXdx)) allocate(dXdx(0, 0))
    end if
    if (present(dXddx)) then
      if (allocated(dXddx)) deallocate(dXddx)
    end if
    if (present(dZdx)) then
      if (allocated(dZdx)) deallocate(dZdx)
    end if
  end subroutine

  subroutine MD_JacobianPDiscState(t, u, p, x, xd, z, OtherState, y, m, ErrStat, ErrMsg, dYdxd, dXdxd, dXddxd, dZdxd)
    real(DbKi), intent(in) :: t
    type(MD_InputType), intent(in) :: u
    type(MD_ParameterType), intent(in) :: p
    type(MD_ContinuousStateType), intent(in) :: x
    type(MD_DiscreteStateType), intent(in) :: xd
    type(MD_ConstraintStateType), intent(in) :: z
    type(MD_OtherStateType), intent(in) :: OtherState
    type(MD_OutputType), intent(inout) :: y
    type(MD_MiscVarType), intent(inout) :: m
    integer(IntKi), intent(out) :: ErrStat
    character(*), intent(out) :: ErrMsg
    real(R8Ki), allocatable, optional, intent(inout) :: dYdxd(:, :), dXdxd(:, :), dXddxd(:, :), dZdxd(:, :)
    ErrStat = ErrID_None
    ErrMsg = ""
    if (present(dYdxd)) then
      if (allocated(dYdxd)) deallocate(dYdxd)
    end if
    if (present(dXdxd)) then
      if (allocated(dXdxd)) deallocate(dXdxd)
    end if
    if (present(dXddxd)) then
      if (allocated(dXddxd)) deallocate(dXddxd)
    end if
    if (present(dZdxd)) then
      if (allocated(dZdxd)) deallocate(dZdxd)
    end if
  end subroutine

  subroutine MD_JacobianPConstrState(t, u, p, x, xd, z, OtherState, y, m, ErrStat, ErrMsg, dYdz, dXdz, dXddz, dZdz)
    real(DbKi), intent(in) :: t
    type(MD_InputType), intent(in) :: u
    type(MD_ParameterType), intent(in) :: p
    type(MD_ContinuousStateType), intent(in) :: x
    type(MD_DiscreteStateType), intent(in) :: xd
    type(MD_ConstraintStateType), intent(in) :: z
    type(MD_OtherStateType), intent(in) :: OtherState
    type(MD_OutputType), intent(inout) :: y
    type(MD_MiscVarType), intent(inout) :: m
    integer(IntKi), intent(out) :: ErrStat
    character(*), intent(out) :: ErrMsg
    real(R8Ki), allocatable, optional, intent(inout) :: dYdz(:, :), dXdz(:, :), dXddz(:, :), dZdz(:, :)
    ErrStat = ErrID_None
    ErrMsg = ""
    if (present(dYdz)) then
      if (allocated(dYdz)) deallocate(dYdz)
    end if
    if (present(dXdz)) then
      if (allocated(dXdz)) deallocate(dXdz)
    end if
    if (present(dXddz)) then
      if (allocated(dXddz)) deallocate(dXddz)
    end if
    if (present(dZdz)) then
      if (allocated(dZdz)) deallocate(dZdz)
    end if
  end subroutine

  ! ---- internals ------------------------------------------------------------------------------

  !> Does SeaState carry waves or a current (the original samples its field then)?
  logical function sea_has_fluid(field)
    type(SeaSt_WaveFieldType), pointer, intent(in) :: field
    sea_has_fluid = .false.
    if (.not. associated(field)) return
    sea_has_fluid = field%WaveMod /= WaveMod_None .or. field%Current_InitInput%CurrMod /= 0 .or. field%hasCurrField
  end function

  !> The core's sampler: SeaState's field of this core call (sampling_field).
  subroutine sample_sea_state(t, xyz, velocity, acceleration, waterline_z, err_stat, err_msg)
    real(c_double), intent(in) :: t, xyz(:, :)
    real(c_double), intent(out) :: velocity(:, :), acceleration(:, :), waterline_z(:)
    integer, intent(out) :: err_stat
    character(len=:), allocatable, intent(out) :: err_msg
    call sample_wave_field(sampling_field, sampling_workspace, t, xyz, velocity, acceleration, waterline_z, &
                           err_stat, err_msg)
  end subroutine

  !> SeaState's wave field at the nodes xyz(:, k) at time t, as MoorDyn-F samples it
  !> (WaveField_GetNodeWaveKin with the node forced into the water and the dynamic current):
  !> velocity, acceleration and the free-surface elevation above each node.
  subroutine sample_wave_field(field, field_m, t, xyz, velocity, acceleration, waterline_z, err_stat, err_msg)
    type(SeaSt_WaveFieldType), pointer, intent(in) :: field
    type(GridInterp_MiscVarType), intent(inout) :: field_m
    real(c_double), intent(in) :: t, xyz(:, :)
    real(c_double), intent(out) :: velocity(:, :), acceleration(:, :), waterline_z(:)
    integer, intent(out) :: err_stat
    character(len=:), allocatable, intent(out) :: err_msg
    real(ReKi) :: position(3)
    real(SiKi) :: elev1, elev2, elev, dyn_p, fv(3), fa(3), famcf(3)
    integer(IntKi) :: in_water, ErrStat2
    character(ErrMsgLen) :: ErrMsg2
    integer :: k
    err_stat = ErrID_None
    err_msg = ""
    velocity = 0
    acceleration = 0
    waterline_z = 0
    if (.not. associated(field)) then
      err_stat = ErrID_Fatal
      err_msg = "SeaState's wave field is not associated (restart without SeaState?)"
      return
    end if
    do k = 1, size(xyz, 2)
      position = real(xyz(:, k), ReKi)
      call WaveField_GetNodeWaveKin(field, field_m, real(t, DbKi), position, .true., .true., in_water, elev1, elev2, &
                                    elev, dyn_p, fv, fa, famcf, ErrStat2, ErrMsg2)
      if (ErrStat2 >= AbortErrLev) then
        err_stat = ErrStat2
        err_msg = trim(ErrMsg2)
        return
      end if
      velocity(:, k) = real(fv, c_double)
      acceleration(:, k) = real(fa, c_double)
      waterline_z(k) = real(elev, c_double)
    end do
  end subroutine

  !> The interface node's motion from a CoupledKinematics mesh node (Orientation is OpenFAST's
  !> global-to-local DCM: the rotation is its transpose).
  function interface_motion(mesh) result(motion)
    type(MeshType), intent(in) :: mesh
    type(cd_md_motion) :: motion
    motion%r = real(mesh%Position(:, 1), c_double) + real(mesh%TranslationDisp(:, 1), c_double)
    motion%rot = transpose(real(mesh%Orientation(:, :, 1), c_double))
    motion%v = real(mesh%TranslationVel(:, 1), c_double)
    motion%omega = real(mesh%RotationVel(:, 1), c_double)
    motion%a = real(mesh%TranslationAcc(:, 1), c_double)
    motion%alpha = real(mesh%RotationAcc(:, 1), c_double)
  end function

  !> One motion node at the platform reference point (the origin of the deck's platform axes),
  !> at PtfmInit, and its sibling load mesh.
  subroutine interface_meshes(core, u, y, ErrStat, ErrMsg)
    type(cd_md_core), intent(in) :: core
    type(MD_InputType), intent(inout) :: u
    type(MD_OutputType), intent(inout) :: y
    integer(IntKi), intent(out) :: ErrStat
    character(*), intent(out) :: ErrMsg
    real(R8Ki) :: identity(3, 3)
    identity = 0
    identity(1, 1) = 1; identity(2, 2) = 1; identity(3, 3) = 1
    allocate(u%CoupledKinematics(1), y%CoupledLoads(1))
    call MeshCreate(BlankMesh=u%CoupledKinematics(1), IOS=COMPONENT_INPUT, Nnodes=1, &
                    TranslationDisp=.true., TranslationVel=.true., Orientation=.true., RotationVel=.true., &
                    TranslationAcc=.true., RotationAcc=.true., ErrStat=ErrStat, ErrMess=ErrMsg)
    if (ErrStat >= AbortErrLev) return
    call MeshPositionNode(u%CoupledKinematics(1), 1, [0.0_ReKi, 0.0_ReKi, 0.0_ReKi], ErrStat, ErrMsg, identity)
    if (ErrStat >= AbortErrLev) return
    call MeshConstructElement(u%CoupledKinematics(1), ELEMENT_POINT, ErrStat, ErrMsg, 1)
    if (ErrStat >= AbortErrLev) return
    call MeshCommit(u%CoupledKinematics(1), ErrStat, ErrMsg)
    if (ErrStat >= AbortErrLev) return
    u%CoupledKinematics(1)%TranslationDisp(:, 1) = real(core%initial_pose%r, ReKi)
    u%CoupledKinematics(1)%Orientation(:, :, 1) = transpose(real(core%initial_pose%rot, R8Ki))
    u%CoupledKinematics(1)%TranslationVel = 0
    u%CoupledKinematics(1)%RotationVel = 0
    u%CoupledKinematics(1)%TranslationAcc = 0
    u%CoupledKinematics(1)%RotationAcc = 0
    call MeshCopy(SrcMesh=u%CoupledKinematics(1), DestMesh=y%CoupledLoads(1), CtrlCode=MESH_SIBLING, &
                  IOS=COMPONENT_OUTPUT, Force=.true., Moment=.true., ErrStat=ErrStat, ErrMess=ErrMsg)
  end subroutine

  !> The module variables: CoupledKinematics (motion fields) in u, CoupledLoads (load fields)
  !> in y, no continuous state (OpenFAST's mappings need the two mesh variables).
  subroutine init_vars(Vars, u, y, m, Linearize, ErrStat, ErrMsg)
    type(ModVarsType), intent(out) :: Vars
    type(MD_InputType), intent(inout) :: u
    type(MD_OutputType), intent(inout) :: y
    type(MD_MiscVarType), intent(inout) :: m
    logical, intent(in) :: Linearize
    integer(IntKi), intent(out) :: ErrStat
    character(*), intent(out) :: ErrMsg
    allocate(Vars%x(0), Vars%u(0), Vars%y(0))
    call MV_AddMeshVar(Vars%u, "CoupledKinematics", MotionFields, DatLoc(MD_u_CoupledKinematics, 1), &
                       Mesh=u%CoupledKinematics(1), &
                       Perturbs=[0.01_R8Ki, 0.01_R8Ki, 0.1_R8Ki, 0.1_R8Ki, 0.1_R8Ki, 0.1_R8Ki])
    call MV_AddMeshVar(Vars%y, "CoupledLoads", LoadFields, DatLoc(MD_y_CoupledLoads, 1), Mesh=y%CoupledLoads(1))
    call MV_InitVarsJac(Vars, m%Jac, Linearize, ErrStat, ErrMsg)
  end subroutine

  !> The slot of p's core in this process, rebuilt from p's plain data when p comes from
  !> another session (a restart).
  integer function core_slot(p)
    type(MD_ParameterType), intent(in) :: p
    type(cd_md_core) :: core
    integer :: k
    if (.not. allocated(cores)) allocate(cores(0), origin_session(0), origin_slot(0))
    do k = 1, size(cores)
      if (origin_session(k) == p%Session .and. origin_slot(k) == p%Slot) then
        core_slot = k
        return
      end if
    end do
    core%n_dof = p%nDOF
    core%n_sub = p%nSub
    core%n_commits = p%nCommits
    core%dt_glue = p%DTglue
    core%dt_cd = p%DTcd
    core%t_start = p%Tstart
    core%driven_block = p%DrivenBlock
    core%arm = real(p%Arm, c_double)
    core%q_rest = real(p%QRest, c_double)
    core%initial_pose%r = p%InitialPose(1:3)
    core%initial_pose%rot = reshape(p%InitialPose(4:12), [3, 3])
    core%run_deck = trim(p%RunDeck)
    allocate(character(len=size(p%RunDeckText)) :: core%run_deck_text)
    do k = 1, size(p%RunDeckText)
      core%run_deck_text(k:k) = achar(p%RunDeckText(k))
    end do
    core%step_note = ""
    core%node_fluid = p%NodeFluid
    core%fluid_level = p%FluidLevel
    ! token 0: the first call rebuilds the library handle from the run deck.
    cores = [cores, core]
    origin_session = [origin_session, p%Session]
    origin_slot = [origin_slot, p%Slot]
    core_slot = size(cores)
  end function

  subroutine keep_core(core, p)
    type(cd_md_core), intent(in) :: core
    type(MD_ParameterType), intent(inout) :: p
    integer :: clock
    if (this_session == 0) then
      call system_clock(clock)
      this_session = max(1, mod(abs(clock), huge(clock) - 1) + 1)
    end if
    if (.not. allocated(cores)) allocate(cores(0), origin_session(0), origin_slot(0))
    cores = [cores, core]
    p%Session = this_session
    p%Slot = size(cores)
    origin_session = [origin_session, p%Session]
    origin_slot = [origin_slot, p%Slot]
  end subroutine

  subroutine save_plain_data(core, p)
    type(cd_md_core), intent(in) :: core
    type(MD_ParameterType), intent(inout) :: p
    integer :: k
    p%nDOF = core%n_dof
    p%nSub = core%n_sub
    p%nCommits = core%n_commits
    p%DTglue = core%dt_glue
    p%DTcd = core%dt_cd
    p%Tstart = core%t_start
    p%FluidLevel = core%fluid_level
    p%DrivenBlock = core%driven_block
    p%Arm = core%arm
    p%QRest = core%q_rest
    p%InitialPose(1:3) = core%initial_pose%r
    p%InitialPose(4:12) = reshape(core%initial_pose%rot, [9])
    p%RunDeck = core%run_deck
    allocate(p%RunDeckText(len(core%run_deck_text)))
    do k = 1, len(core%run_deck_text)
      p%RunDeckText(k) = iachar(core%run_deck_text(k:k))
    end do
  end subroutine

  subroutine pack_words(bytes, words)
    integer(c_int8_t), intent(in) :: bytes(:)
    real(R8Ki), allocatable, intent(inout) :: words(:)
    call cd_md_state_to_values(bytes, words)
  end subroutine

  subroutine unpack_words(words, bytes)
    real(R8Ki), intent(in) :: words(:)
    integer(c_int8_t), allocatable, intent(out) :: bytes(:)
    call cd_md_values_to_state(words, bytes)
  end subroutine

end module MoorDyn
