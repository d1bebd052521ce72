#pragma once
// The three tiers of errors (DESIGN section 9, after Drake's DRAKE_ASSERT / DRAKE_DEMAND / DRAKE_THROW_UNLESS):
//  - LEMMM_ASSERT(cond): an internal invariant of the core's own code; checked in Debug builds only.
//  - LEMMM_DEMAND(cond, why): a precondition a caller of the library can break (a Data built for another
//    Model, a problem larger than the fixed workspaces); always checked, throws InternalError (a 500 at the
//    server: a bug, never the user's fault).
//  - ModelError / TrialError: bad user input, found when a model file or a trial is read, with a JSON
//    pointer to the offending field.
// Numerical outcomes of a frame (an unconverged equilibrium, an infeasible optimization) are none of these:
// they are data, reported in the frame's results.
#include <stdexcept>
#include <string>

namespace lemmm {

// what() says what broke, for people (a 500's detail); where() names the source file, line and condition,
// for the log only: a response never carries a source path.
class InternalError : public std::logic_error {
 public:
  explicit InternalError(const std::string& why, std::string where = {}) : std::logic_error(why), where_(std::move(where)) {}
  [[nodiscard]] const std::string& where() const noexcept { return where_; }

 private:
  std::string where_;
};

// LEMMM_DEMAND's failure (errors.cpp): throws InternalError. The const char* overload keeps the call at a
// site with a literal reason as small as it always was (no std::string is built in the kernels' code).
[[noreturn]] void failDemand(const char* condition, const char* why, const char* file, int line);
[[noreturn]] void failDemand(const char* condition, const std::string& why, const char* file, int line);

// Bad user input, with a JSON pointer to the offending field; what() reads "<pointer>: <message>".
template <class Base>
class PointerError : public Base {
 public:
  PointerError(std::string pointer, const std::string& message) : Base(pointer + ": " + message), pointer_(std::move(pointer)) {}
  [[nodiscard]] const std::string& pointer() const noexcept { return pointer_; }

 private:
  std::string pointer_;
};

// A model file that breaks a rule of docs/model-format.md (or a model transform's argument).
class ModelError : public PointerError<std::runtime_error> {
 public:
  using PointerError::PointerError;
};

// A trial that breaks a precondition of prepareTrial (the server's decoder reports these as 422s before
// they reach the core); the pointer is into the trial's request form (e.g. "/time/3").
class TrialError : public PointerError<std::invalid_argument> {
 public:
  using PointerError::PointerError;
};

}  // namespace lemmm

#define LEMMM_DEMAND(cond, why)                                         \
  do {                                                                  \
    if (!(cond)) ::lemmm::failDemand(#cond, (why), __FILE__, __LINE__); \
  } while (false)

#ifdef NDEBUG
#define LEMMM_ASSERT(cond) static_cast<void>(0)
#else
#define LEMMM_ASSERT(cond) LEMMM_DEMAND(cond, "internal invariant")
#endif
