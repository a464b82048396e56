#pragma once
/// \file
/// A target function h(x, y) given as text, with exact first and second derivatives: parsed and
/// differentiated once symbolically (GiNaC), then compiled to a flat instruction tape with shared
/// subexpressions, so each evaluation costs tens of nanoseconds.

#include <memory>
#include <string>

#include "tptdg/jet.hpp"

namespace tptdg {

class Tape;

/// h(x, y) from text: numbers, x, y, pi, + - * / ^, parentheses and the functions
/// sqrt exp log sin cos tan abs, atan2(y, x), hypot(a, b), min(a, ...) and max(a, ...).
/// Immutable and safe to share between threads.
class Expression {
 public:
  /// Parses and differentiates `text`. Throws tptdg::Error naming the column of a syntax error or
  /// an unknown symbol, and listing what is allowed. Safe to call from several threads (calls
  /// are serialised: GiNaC is not thread-safe).
  static Expression parse(const std::string& text);

  /// h at z.
  double value(const Vec2& z) const;
  /// h, its gradient and its Hessian at z (exact, from the symbolic derivatives).
  Jet jet(const Vec2& z) const;
  /// h and its gradient at z, without the Hessian.
  FirstOrderJet first_order_jet(const Vec2& z) const;

  /// The text as given.
  const std::string& text() const { return text_; }

 private:
  Expression() = default;
  std::string text_;
  std::shared_ptr<const Tape> value_tape_;
  std::shared_ptr<const Tape> first_order_tape_;
  std::shared_ptr<const Tape> jet_tape_;
};

}  // namespace tptdg
