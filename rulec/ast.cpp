#include "rulec/ast.h"

#include <algorithm>

namespace rulec {

ExprPtr make_number(double v, SrcLoc loc) {
  auto e = std::make_shared<Expr>();
  e->kind = Expr::Number;
  e->value = v;
  e->loc = loc;
  return e;
}

ExprPtr make_name(std::string n, SrcLoc loc) {
  auto e = std::make_shared<Expr>();
  e->kind = Expr::Name;
  e->name = std::move(n);
  e->loc = loc;
  return e;
}

ExprPtr make_unary(Expr::Kind k, ExprPtr a, SrcLoc loc) {
  auto e = std::make_shared<Expr>();
  e->kind = k;
  e->a = std::move(a);
  e->depth = 1 + e->a->depth;
  e->loc = loc;
  return e;
}

ExprPtr make_binary(Expr::Kind k, ExprPtr a, ExprPtr b, SrcLoc loc) {
  auto e = std::make_shared<Expr>();
  e->kind = k;
  e->a = std::move(a);
  e->b = std::move(b);
  e->depth = 1 + std::max(e->a->depth, e->b->depth);
  e->loc = loc;
  return e;
}

ExprPtr make_call(std::string fn, ExprPtr a, SrcLoc loc) {
  auto e = std::make_shared<Expr>();
  e->kind = Expr::Call;
  e->name = std::move(fn);
  e->a = std::move(a);
  e->depth = 1 + e->a->depth;
  e->loc = loc;
  return e;
}

}  // namespace rulec
