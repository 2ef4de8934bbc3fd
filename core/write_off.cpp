#include "core/write_off.h"

namespace regrasp {

std::string exact_off_number(const Rational& q) {
  Integer den = q.get_den();
  int twos = 0, fives = 0;
  while (mpz_divisible_ui_p(den.get_mpz_t(), 2)) den /= 2, ++twos;
  while (mpz_divisible_ui_p(den.get_mpz_t(), 5)) den /= 5, ++fives;
  if (den != 1) return to_string(q);
  // q = n / (2^a 5^b) = (n 10^d / q.den) / 10^d with d = max(a, b): d fraction digits, exactly.
  const int digits = std::max(twos, fives);
  Integer ten_power;
  mpz_ui_pow_ui(ten_power.get_mpz_t(), 10, static_cast<unsigned long>(digits));
  const Integer scaled = abs(q.get_num()) * ten_power / q.get_den();
  std::string text = scaled.get_str();
  if (digits > 0) {
    if (text.size() <= static_cast<std::size_t>(digits)) text.insert(0, digits + 1 - text.size(), '0');
    const std::string fraction = text.substr(text.size() - digits);
    text.resize(text.size() - digits);
    text += '.';
    text += fraction;
  }
  if (sgn(q) < 0) text.insert(0, 1, '-');
  return text;
}

void write_off(std::ostream& out, const Polyhedron& p) {
  out << "OFF\n" << p.vertices.size() << ' ' << p.faces.size() << " 0\n";
  for (const Vec3q& v : p.vertices)
    out << exact_off_number(v.x) << ' ' << exact_off_number(v.y) << ' ' << exact_off_number(v.z) << '\n';
  for (const Face& face : p.faces) {
    out << face.vertices.size();
    for (std::size_t v : face.vertices) out << ' ' << v;
    out << '\n';
  }
}

}  // namespace regrasp
