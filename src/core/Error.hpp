// Errors in three tiers: InputError (the user's mistake: names the file, the key or element, and
// the fix; exit code 2), NumericalError (a computation that cannot go on; exit code 3; trouble a
// computation survives is a status in its result summary), and InternalError, thrown by the
// always-on FLEXWAVE_CHECK for broken internal contracts (sizes that do not match, invariants):
// a bug of ours, reported with the file and line of the code (exit code 4).
#pragma once

#include <stdexcept>
#include <string>

namespace flexwave {

// Bad input from a user: a case file, a mesh, a parameter. The message is complete on its own and
// is printed as it is by the command line (exit code 2).
class InputError : public std::runtime_error {
 public:
  // where: "cases/barge/case.toml:12" or "mesh.inp, element 42"; what: the problem; fix: what to
  // do.
  InputError(const std::string& where, const std::string& what, const std::string& fix = {});
  const std::string& where() const { return where_; }

 private:
  std::string where_;
};

// A numerical failure that stops a computation (a factorisation that fails, an eigen solver that
// does not converge). Printed by the command line with exit code 3.
class NumericalError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A broken internal contract: a bug, not the user's input. what(): "internal error at
// FILE:LINE: condition: message".
class InternalError : public std::logic_error {
 public:
  InternalError(const char* file, int line, const char* condition, const std::string& message);
};

}  // namespace flexwave

// Always on (also in Release): throws flexwave::InternalError naming this file and line when
// `condition` is false. For contracts between our own functions, never for user input.
#define FLEXWAVE_CHECK(condition, message)                                                      \
  do {                                                                                          \
    if (!(condition)) throw ::flexwave::InternalError(__FILE__, __LINE__, #condition, message); \
  } while (false)
