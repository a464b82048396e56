#include "tptdg/expression.hpp"

#include <mutex>

#include "expression_parser.hpp"
#include "tptdg/error.hpp"
#include "tptdg/format.hpp"
#include "tape.hpp"

namespace tptdg {

Expression Expression::parse(const std::string& text) {
  // GiNaC is not thread-safe (shared, non-atomic reference counts and caches): every use of it
  // happens here, under one lock. The compiled tapes are plain data, free to share.
  static std::mutex ginac;
  std::lock_guard lock(ginac);
  // One pair of symbols for the whole process, shared by the parser and the tape compiler.
  static const detail::Coordinates c;
  const GiNaC::ex h = detail::parse_expression(text, c);
  Expression e;
  e.text_ = text;
  try {
    const GiNaC::ex hx = h.diff(c.x), hy = h.diff(c.y);
    const GiNaC::ex hxx = hx.diff(c.x), hxy = hx.diff(c.y), hyy = hy.diff(c.y);
    e.value_tape_ = std::make_shared<const Tape>(std::vector<GiNaC::ex>{h}, c);
    e.first_order_tape_ = std::make_shared<const Tape>(std::vector<GiNaC::ex>{h, hx, hy}, c);
    e.jet_tape_ = std::make_shared<const Tape>(std::vector<GiNaC::ex>{h, hx, hy, hxx, hxy, hyy}, c);
  } catch (const Error&) {
    throw;
  } catch (const std::exception& failure) {
    // GiNaC refuses some derivatives (0^-x^2 divides by zero): still bad input, said as ours.
    throw Error("target expression " + quote_input(text) + ": " + failure.what() +
                " while differentiating it; write it without that term");
  }
  return e;
}

double Expression::value(const Vec2& z) const {
  double v = 0.0;
  value_tape_->evaluate(z.x(), z.y(), &v);
  return v;
}

Jet Expression::jet(const Vec2& z) const {
  double v[6];
  jet_tape_->evaluate(z.x(), z.y(), v);
  Jet j;
  j.value = v[0];
  j.gradient = {v[1], v[2]};
  j.hessian << v[3], v[4], v[4], v[5];
  return j;
}

FirstOrderJet Expression::first_order_jet(const Vec2& z) const {
  double v[3];
  first_order_tape_->evaluate(z.x(), z.y(), v);
  return {v[0], {v[1], v[2]}};
}

}  // namespace tptdg
