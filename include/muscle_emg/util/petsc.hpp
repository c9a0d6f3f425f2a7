#pragma once
/// @file
/// PETSc error checking that throws, and RAII owners for PETSc objects.

#include <petscdm.h>
#include <petscksp.h>
#include <petscmat.h>
#include <petscvec.h>

#include <utility>

namespace muscle_emg {

/// Throws RuntimeError with PETSc's message, the call and its place when `ierr` is nonzero.
void check_petsc(PetscErrorCode ierr, const char* call, const char* file, int line);

/// An owning handle for a PETSc object (Vec, Mat, KSP, DM, IS, VecScatter ...).
/// Move-only; destroys the object with its PETSc destroy function.
template <typename T, PetscErrorCode (*Destroy)(T*)>
class PetscHandle {
 public:
  PetscHandle() = default;
  explicit PetscHandle(T object) : object_(object) {}
  PetscHandle(const PetscHandle&) = delete;
  PetscHandle& operator=(const PetscHandle&) = delete;
  PetscHandle(PetscHandle&& other) noexcept : object_(std::exchange(other.object_, nullptr)) {}
  PetscHandle& operator=(PetscHandle&& other) noexcept {
    if (this != &other) {
      reset();
      object_ = std::exchange(other.object_, nullptr);
    }
    return *this;
  }
  ~PetscHandle() { reset(); }

  void reset() {
    if (object_) Destroy(&object_);
    object_ = nullptr;
  }
  T get() const { return object_; }
  operator T() const { return object_; }  // NOLINT: handles pass straight into PETSc calls
  /// For PETSc's create functions: `XCreate(..., handle.out())`.
  T* out() {
    reset();
    return &object_;
  }

 private:
  T object_ = nullptr;
};

using PetscVec = PetscHandle<Vec, VecDestroy>;
using PetscMat = PetscHandle<Mat, MatDestroy>;
using PetscKsp = PetscHandle<KSP, KSPDestroy>;
using PetscDm = PetscHandle<DM, DMDestroy>;
using PetscIs = PetscHandle<IS, ISDestroy>;
using PetscScatter = PetscHandle<VecScatter, VecScatterDestroy>;

/// Read access to a Vec's local array for the lifetime of the object.
class VecReadView {
 public:
  explicit VecReadView(Vec v);
  ~VecReadView();
  VecReadView(const VecReadView&) = delete;
  VecReadView& operator=(const VecReadView&) = delete;
  const PetscScalar* data() const { return data_; }
  const PetscScalar& operator[](PetscInt i) const { return data_[i]; }
  PetscInt size() const { return size_; }

 private:
  Vec vec_;
  const PetscScalar* data_ = nullptr;
  PetscInt size_ = 0;
};

/// Write access to a Vec's local array for the lifetime of the object.
class VecWriteView {
 public:
  explicit VecWriteView(Vec v);
  ~VecWriteView();
  VecWriteView(const VecWriteView&) = delete;
  VecWriteView& operator=(const VecWriteView&) = delete;
  PetscScalar* data() { return data_; }
  PetscScalar& operator[](PetscInt i) { return data_[i]; }
  PetscInt size() const { return size_; }

 private:
  Vec vec_;
  PetscScalar* data_ = nullptr;
  PetscInt size_ = 0;
};

}  // namespace muscle_emg

/// Checked PETSc call for C++ code: throws muscle_emg::RuntimeError on failure.
#define MUSCLE_EMG_PETSC(call) ::muscle_emg::check_petsc((call), #call, __FILE__, __LINE__)
