#pragma once
/// \file
/// A target function h(x, y), or h(x, y, z) in space, given as text, with exact first and second
/// derivatives: parsed and differentiated once symbolically (GiNaC), then compiled to a flat
/// instruction tape with shared subexpressions, so each evaluation costs tens of nanoseconds.

#include <memory>
#include <string>

#include "tptdg/jet.hpp"

namespace tptdg {

class Tape;

/// 3 when `text` names the coordinate z (an expression h(x, y, z): a 3-D target), else 2. Reads
/// the names only (no parsing): `0*z` counts.
int expression_dimension(const std::string& text);

/// h(x, y) (D = 2) or h(x, y, z) (D = 3) from text: numbers, x, y, z (D = 3), pi, + - * / ^,
/// parentheses and the functions sqrt exp log sin cos tan abs, atan2(y, x), hypot(a, b),
/// min(a, ...) and max(a, ...). Immutable and safe to share between threads.
template <int D>
class ExpressionOf {
 public:
  /// Parses and differentiates `text`. Throws tptdg::Error naming the column of a syntax error or
  /// an unknown symbol, and listing what is allowed (z in a 2-D expression too). Safe to call
  /// from several threads (calls are serialised: GiNaC is not thread-safe).
  static ExpressionOf parse(const std::string& text);

  /// h at z.
  double value(const Vec<D>& z) const;
  /// h, its gradient and its Hessian at z (exact, from the symbolic derivatives).
  JetOf<D> jet(const Vec<D>& z) const;
  /// h and its gradient at z, without the Hessian.
  FirstOrderJetOf<D> first_order_jet(const Vec<D>& z) const;

  /// The text as given.
  const std::string& text() const { return text_; }

 private:
  ExpressionOf() = default;
  std::string text_;
  std::shared_ptr<const Tape> value_tape_;
  std::shared_ptr<const Tape> first_order_tape_;
  std::shared_ptr<const Tape> jet_tape_;
};

using Expression = ExpressionOf<2>;
extern template class ExpressionOf<2>;
extern template class ExpressionOf<3>;

}  // namespace tptdg
