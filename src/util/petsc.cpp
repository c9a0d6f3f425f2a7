#include "muscle_emg/util/petsc.hpp"

#include <sstream>

#include "muscle_emg/util/error.hpp"

namespace muscle_emg {

void check_petsc(PetscErrorCode ierr, const char* call, const char* file, int line) {
  if (ierr == 0) return;
  const char* text = nullptr;
  PetscErrorMessage(ierr, &text, nullptr);
  std::ostringstream os;
  os << "PETSc error " << ierr << " (" << (text ? text : "unknown") << ") in " << call << " at " << file
     << ':' << line;
  throw RuntimeError(os.str());
}

VecReadView::VecReadView(Vec v) : vec_(v) {
  MUSCLE_EMG_PETSC(VecGetLocalSize(v, &size_));
  MUSCLE_EMG_PETSC(VecGetArrayRead(v, &data_));
}
VecReadView::~VecReadView() { VecRestoreArrayRead(vec_, &data_); }

VecWriteView::VecWriteView(Vec v) : vec_(v) {
  MUSCLE_EMG_PETSC(VecGetLocalSize(v, &size_));
  MUSCLE_EMG_PETSC(VecGetArray(v, &data_));
}
VecWriteView::~VecWriteView() { VecRestoreArray(vec_, &data_); }

}  // namespace muscle_emg
