#include "muscle_emg/scenario/petsc_options.hpp"

#include <cctype>
#include <cstdio>
#include <sstream>
#include <vector>

#include "muscle_emg/scenario/scenario.hpp"
#include "muscle_emg/util/error.hpp"
#include "muscle_emg/util/petsc.hpp"

namespace muscle_emg {

namespace {

// "-ksp_type" starts an option; "-1e-3" and "gmres" are values.
bool starts_option(const std::string& word) {
  return word.size() > 1 && word[0] == '-' && std::isalpha(static_cast<unsigned char>(word[1]));
}

std::vector<std::string> words_of(const std::string& text) {
  std::istringstream in(text);
  std::vector<std::string> words;
  for (std::string w; in >> w;) words.push_back(w);
  return words;
}

PetscErrorCode quiet_printf(FILE*, const char[], va_list) { return 0; }

// The trial solve with PETSc's errors returned (not printed) and its output swallowed.
class QuietPetsc {
 public:
  QuietPetsc() : saved_(PetscVFPrintf) {
    PetscPushErrorHandler(PetscReturnErrorHandler, nullptr);
    PetscVFPrintf = quiet_printf;
  }
  ~QuietPetsc() {
    PetscVFPrintf = saved_;
    PetscPopErrorHandler();
  }
  QuietPetsc(const QuietPetsc&) = delete;
  QuietPetsc& operator=(const QuietPetsc&) = delete;

 private:
  PetscErrorCode (*saved_)(FILE*, const char[], va_list);
};

// Runs the trial solve; returns PETSc's message of the first failure, or "".
std::string trial_solve(const std::string& prefix, const std::string& options,
                        const std::function<void(KSP)>& configure) {
  constexpr PetscInt n = 100;
  Mat A = nullptr;
  Vec b = nullptr, x = nullptr;
  KSP ksp = nullptr;
  PetscErrorCode code = 0;
  std::string failure;
  {
    QuietPetsc quiet;
    auto step = [&](PetscErrorCode c) {
      if (code == 0 && c != 0) code = c;
      return code == 0;
    };
    if (step(MatCreateSeqAIJ(PETSC_COMM_SELF, n, n, 3, nullptr, &A))) {
      for (PetscInt i = 0; i < n && code == 0; ++i) {
        const PetscInt cols[3] = {i - 1, i, i + 1};
        const PetscScalar vals[3] = {-1.0, 2.0, -1.0};
        if (i == 0)
          step(MatSetValues(A, 1, &i, 2, cols + 1, vals + 1, INSERT_VALUES));
        else if (i == n - 1)
          step(MatSetValues(A, 1, &i, 2, cols, vals, INSERT_VALUES));
        else
          step(MatSetValues(A, 1, &i, 3, cols, vals, INSERT_VALUES));
      }
    }
    step(MatAssemblyBegin(A, MAT_FINAL_ASSEMBLY)) && step(MatAssemblyEnd(A, MAT_FINAL_ASSEMBLY)) &&
        step(MatCreateVecs(A, &x, &b)) && step(VecSet(b, 1.0)) && step(VecSet(x, 0.0)) &&
        step(KSPCreate(PETSC_COMM_SELF, &ksp)) && step(KSPSetOptionsPrefix(ksp, prefix.c_str())) &&
        step(KSPSetOperators(ksp, A, A));
    if (code == 0) {
      try {
        configure(ksp);
      } catch (const std::exception& e) {
        failure = e.what();
        code = PETSC_ERR_ARG_WRONG;
      }
    }
    if (code == 0) insert_prefixed_options(prefix, options);
    step(KSPSetFromOptions(ksp)) && step(KSPSetUp(ksp)) && step(KSPSolve(ksp, b, x));
    if (code != 0 && failure.empty()) {
      const char* text = nullptr;
      char* specific = nullptr;
      PetscErrorMessage(code, &text, &specific);
      failure = specific && *specific ? specific : (text ? text : "PETSc error " + std::to_string(code));
      while (!failure.empty() && std::isspace(static_cast<unsigned char>(failure.back()))) failure.pop_back();
    }
    KSPDestroy(&ksp);
    VecDestroy(&x);
    VecDestroy(&b);
    MatDestroy(&A);
  }
  return failure;
}

}  // namespace

void insert_prefixed_options(const std::string& prefix, const std::string& options) {
  std::string text;
  for (const auto& word : words_of(options)) {
    text += (starts_option(word) ? "-" + prefix + word.substr(1) : word) + " ";
  }
  if (!text.empty()) MUSCLE_EMG_PETSC(PetscOptionsInsertString(nullptr, text.c_str()));
}

void check_petsc_options(const ScenarioView& s, const std::string& key, const std::string& prefix,
                         const std::function<void(KSP)>& configure) {
  const std::string options = s.string(key);
  const auto words = words_of(options);
  if (words.empty()) return;
  if (!starts_option(words.front())) {
    s.fail(key, "'" + words.front() + "' is not an option",
           "PETSc options that start with '-', e.g. -ksp_monitor");
  }
  std::vector<std::string> names;  // with the prefix, as PETSc stores them
  for (const auto& w : words) {
    if (starts_option(w)) names.push_back("-" + prefix + w.substr(1));
  }
  const std::string failure = trial_solve(prefix, options, configure);
  std::string unused;
  for (const auto& name : names) {
    PetscBool used = PETSC_FALSE;
    if (failure.empty() && PetscOptionsUsed(nullptr, name.c_str() + 1, &used) == 0 && !used &&
        unused.empty()) {
      unused = "-" + name.substr(1 + prefix.size());
    }
  }
  for (const auto& name : names) PetscOptionsClearValue(nullptr, name.c_str());
  if (!failure.empty()) {
    s.fail(key, "PETSc refuses '" + options + "': " + failure,
           "options and values this solver takes (PETSc's KSP and PC manual pages)");
  }
  if (!unused.empty()) {
    s.fail(key, "'" + unused + "' is not an option of this solver (PETSc did not use it in a trial solve)",
           "an option of the solver's KSP or PC, without the prefix " + prefix);
  }
}

}  // namespace muscle_emg
