! What the adapter-core tests (md_core_*_test.f90) share: a failure count, a report line per
! failed check, and the program's verdict (stop 1 on any failure).
module md_test_checks
  implicit none
  private
  public :: check, finish
  integer :: failures = 0
contains

  subroutine check(ok, what)
    logical, intent(in) :: ok
    character(len=*), intent(in) :: what
    if (.not. ok) then
      failures = failures + 1
      write (*, '("FAIL: ", a)') what
    end if
  end subroutine

  subroutine finish(program_name)
    character(len=*), intent(in) :: program_name
    if (failures > 0) then
      write (*, '(i0, a)') failures, " check(s) failed"
      stop 1
    end if
    write (*, '(a)') program_name//": all checks passed"
  end subroutine

end module md_test_checks
