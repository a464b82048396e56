#include "tptdg/expression.hpp"

#include <mutex>

#include "expression_parser.hpp"
#include "tptdg/error.hpp"
#include "tptdg/format.hpp"
#include "tape.hpp"

namespace tptdg {

int expression_dimension(const std::string& text) { return detail::names_z(text) ? 3 : 2; }

template <int D>
ExpressionOf<D> ExpressionOf<D>::parse(const std::string& text) {
  // GiNaC is not thread-safe (shared, non-atomic reference counts and caches): every use of it
  // happens here, under one lock. The compiled tapes are plain data, free to share.
  static std::mutex ginac;
  std::lock_guard lock(ginac);
  // One set of symbols for the whole process, shared by the parser and the tape compiler.
  static const detail::Coordinates c;
  const GiNaC::ex h = detail::parse_expression(text, c);
  if (D == 2 && h.has(c.z)) {
    throw Error("target expression " + quote_input(text) +
                " uses z: it is a 3-D target h(x, y, z), which this takes 2-D ones only; give 3-D positions "
                "(X,Y,Z) to a command that plays in space, or write h(x, y)");
  }
  const GiNaC::realsymbol* const axes[] = {&c.x, &c.y, &c.z};
  ExpressionOf e;
  e.text_ = text;
  try {
    // h, then its gradient, then the Hessian's upper triangle row by row.
    std::vector<GiNaC::ex> first{h}, jet{h};
    std::vector<GiNaC::ex> gradient;
    for (int i = 0; i < D; ++i) gradient.push_back(h.diff(*axes[i]));
    first.insert(first.end(), gradient.begin(), gradient.end());
    jet = first;
    for (int i = 0; i < D; ++i) {
      for (int j = i; j < D; ++j) jet.push_back(gradient[i].diff(*axes[j]));
    }
    e.value_tape_ = std::make_shared<const Tape>(std::vector<GiNaC::ex>{h}, c, D);
    e.first_order_tape_ = std::make_shared<const Tape>(first, c, D);
    e.jet_tape_ = std::make_shared<const Tape>(jet, c, D);
  } catch (const Error&) {
    throw;
  } catch (const std::exception& failure) {
    // GiNaC refuses some derivatives (0^-x^2 divides by zero): still bad input, said as ours.
    throw Error("target expression " + quote_input(text) + ": " + failure.what() +
                " while differentiating it; write it without that term");
  }
  return e;
}

template <int D>
double ExpressionOf<D>::value(const Vec<D>& z) const {
  double v = 0.0;
  value_tape_->evaluate<D>(z, &v);
  return v;
}

template <int D>
JetOf<D> ExpressionOf<D>::jet(const Vec<D>& z) const {
  double v[1 + D + D * (D + 1) / 2];
  jet_tape_->evaluate<D>(z, v);
  JetOf<D> j;
  j.value = v[0];
  for (int i = 0; i < D; ++i) j.gradient[i] = v[1 + i];
  for (int i = 0, k = 1 + D; i < D; ++i) {
    for (int m = i; m < D; ++m, ++k) j.hessian(i, m) = j.hessian(m, i) = v[k];
  }
  return j;
}

template <int D>
FirstOrderJetOf<D> ExpressionOf<D>::first_order_jet(const Vec<D>& z) const {
  double v[1 + D];
  first_order_tape_->evaluate<D>(z, v);
  FirstOrderJetOf<D> j;
  j.value = v[0];
  for (int i = 0; i < D; ++i) j.gradient[i] = v[1 + i];
  return j;
}

template class ExpressionOf<2>;
template class ExpressionOf<3>;

}  // namespace tptdg
