#include "engine/cvode_stepper.h"

#include <cmath>
#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

#include "engine/error.h"

namespace skidflow {

struct CvodeStepper::Impl {
  SUNContext context = nullptr;
  N_Vector y = nullptr;
  SUNMatrix matrix = nullptr;
  SUNLinearSolver solver = nullptr;
  void* memory = nullptr;
  OdeSystem* system = nullptr;
  std::exception_ptr failure;  // an exception from the model, carried across the C library
  bool initialized = false;
  int size = 0;
};

namespace {

int Rhs(sunrealtype t, N_Vector y, N_Vector ydot, void* user_data) {
  auto* impl = static_cast<CvodeStepper::Impl*>(user_data);
  try {
    impl->system->Derivative(t, N_VGetArrayPointer(y), N_VGetArrayPointer(ydot));
  } catch (...) {
    impl->failure = std::current_exception();
    return -1;  // unrecoverable: CVode returns, and Step rethrows the model's own message
  }
  return 0;
}

long Counter(void* memory, int (*get)(void*, long*)) {
  long value = 0;
  get(memory, &value);
  return value;
}

}  // namespace

CvodeStepper::CvodeStepper(const StepperSettings& settings, int size)
    : impl_(std::make_unique<Impl>()), settings_(settings) {
  impl_->size = size;
  if (SUNContext_Create(nullptr, &impl_->context) != 0) throw std::runtime_error("cvode: cannot create a SUNDIALS context");
  impl_->y = N_VNew_Serial(size > 0 ? size : 1, impl_->context);
  impl_->memory = CVodeCreate(CV_BDF, impl_->context);
  impl_->matrix = SUNDenseMatrix(size > 0 ? size : 1, size > 0 ? size : 1, impl_->context);
  impl_->solver = SUNLinSol_Dense(impl_->y, impl_->matrix, impl_->context);
  if (!impl_->y || !impl_->memory || !impl_->matrix || !impl_->solver)
    throw std::runtime_error("cvode: cannot allocate the solver");
}

CvodeStepper::~CvodeStepper() {
  if (impl_->memory) CVodeFree(&impl_->memory);
  if (impl_->solver) SUNLinSolFree(impl_->solver);
  if (impl_->matrix) SUNMatDestroy(impl_->matrix);
  if (impl_->y) N_VDestroy(impl_->y);
  if (impl_->context) SUNContext_Free(&impl_->context);
}

void CvodeStepper::Step(OdeSystem& system, double& t, std::vector<double>& x, std::vector<double>& f,
                        double t_limit) {
  Impl& s = *impl_;
  s.system = &system;
  const std::size_t n = x.size();
  double* y = N_VGetArrayPointer(s.y);
  if (restart_) {
    // Counters restart with the solver: keep what the earlier segments counted.
    if (s.initialized) {
      base_steps_ += Counter(s.memory, CVodeGetNumSteps);
      base_failures_ += Counter(s.memory, CVodeGetNumErrTestFails) + Counter(s.memory, CVodeGetNumNonlinSolvConvFails);
      base_evaluations_ += Counter(s.memory, CVodeGetNumRhsEvals) + Counter(s.memory, CVodeGetNumLinRhsEvals);
    }
    for (std::size_t i = 0; i < n; ++i) y[i] = x[i];
    int status = s.initialized ? CVodeReInit(s.memory, t, s.y) : CVodeInit(s.memory, Rhs, t, s.y);
    if (!s.initialized && status == CV_SUCCESS) {
      CVodeSetUserData(s.memory, &s);
      CVodeSStolerances(s.memory, settings_.rtol, settings_.atol);
      CVodeSetLinearSolver(s.memory, s.solver, s.matrix);
      CVodeSetMaxNumSteps(s.memory, 1000000);
      if (settings_.max_step > 0.0) CVodeSetMaxStep(s.memory, settings_.max_step);
      if (settings_.dt > 0.0) CVodeSetInitStep(s.memory, settings_.dt);
      CVodeSetErrHandlerFn(s.memory, [](int, const char*, const char*, char*, void*) {}, nullptr);
    }
    if (status != CV_SUCCESS) throw SimulationError(t, "cvode: cannot (re)initialize the solver");
    s.initialized = true;
    restart_ = false;
  }
  CVodeSetStopTime(s.memory, t_limit);
  double t_reached = t;
  int status = CVode(s.memory, t_limit, s.y, &t_reached, CV_ONE_STEP);
  if (s.failure) {
    std::exception_ptr e = s.failure;
    s.failure = nullptr;
    std::rethrow_exception(e);
  }
  if (status < 0)
    throw SimulationError(t, std::string("cvode: ") + CVodeGetReturnFlagName(status) +
                                 " (rtol " + FormatNumber(settings_.rtol) + ", atol " + FormatNumber(settings_.atol) +
                                 "); the model may be discontinuous or ill-conditioned here");
  // Landing on the limit: CVODE may stop a rounding short of it.
  t = std::abs(t_limit - t_reached) <= 1e-12 * std::max(1.0, std::abs(t_limit)) ? t_limit : t_reached;
  for (std::size_t i = 0; i < n; ++i) x[i] = y[i];
  // The derivative at the new point, which also leaves the model's signals there.
  system.Derivative(t, x.data(), f.data());
  ++extra_evaluations_;
  stats_.steps = base_steps_ + Counter(s.memory, CVodeGetNumSteps);
  stats_.rejected = base_failures_ + Counter(s.memory, CVodeGetNumErrTestFails) +
                    Counter(s.memory, CVodeGetNumNonlinSolvConvFails);
  stats_.evaluations = base_evaluations_ + Counter(s.memory, CVodeGetNumRhsEvals) +
                       Counter(s.memory, CVodeGetNumLinRhsEvals) + extra_evaluations_;
}

}  // namespace skidflow
