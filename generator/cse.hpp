// Common-subexpression elimination and C++ printing of GiNaC expressions.
//
// All outputs of one kernel are walked as one expression DAG; every compound node (sum,
// product, power, function call) reached more than once becomes a named `const double`
// temporary, computed once, in dependency order. Sines and cosines of a single symbol are named
// after it (`s_a2`, `c_a2`) so the kernels read like the hand derivation. All sines and cosines
// of a kernel whose arguments do not themselves need one are evaluated together, once per
// distinct argument, by one vectorisable call (trig_batch.hpp), after the temporaries their
// arguments need and before those that use them. The printer counts the floating-point
// operations it emits, which the banner of each kernel reports (a batched sine-cosine pair
// counts as one call).
#pragma once
#include <ginac/ginac.h>

#include <string>
#include <vector>

namespace gaitgen {

struct OpCount {
  int add = 0, mul = 0, div = 0, calls = 0;  // +/-, *, /, math-library calls (sin, cos, sqrt, ...)
  int total() const { return add + mul + div + calls; }
  std::string str() const;
};

struct Assignment {
  std::string target;  // e.g. "M[3]"
  GiNaC::ex value;
};

struct CodeBlock {
  std::vector<std::pair<std::string, std::string>> temporaries;  // name, C++ expression
  // The distinct arguments of the block's sines and cosines, computed in one batched call
  // (sincos_batch, trig_batch.hpp) placed before temporaries[trig_position]: the sine and cosine
  // of trig_arguments[i] are printed as sin_of[i] and cos_of[i].
  std::vector<std::string> trig_arguments;
  std::size_t trig_position = 0;
  std::vector<std::pair<std::string, std::string>> outputs;      // target, C++ expression
  std::vector<std::string> symbols_used;                         // leaf symbols, sorted
  OpCount ops;
};

CodeBlock eliminate_common_subexpressions(const std::vector<Assignment>& outputs);

}  // namespace gaitgen
