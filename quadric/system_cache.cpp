#include "quadric/system_cache.h"

#include <sstream>

namespace regrasp {

Quadric normalised(const Quadric& q) {
  std::vector<const Rational*> c;
  for (const auto& row : q.A)
    for (const Rational& a : row) c.push_back(&a);
  for (const Rational* b : {&q.b.x, &q.b.y, &q.b.z, &q.c}) c.push_back(b);
  for (const Rational* a : c)
    if (sgn(*a) != 0) return Rational(1) / *a * q;
  return q;
}

std::string quadric_key(const Quadric& q) {
  std::ostringstream s;
  for (const auto& row : q.A)
    for (const Rational& a : row) s << a << ',';
  s << q.b.x << ',' << q.b.y << ',' << q.b.z << ',' << q.c;
  return s.str();
}

}  // namespace regrasp
