#include "quadric/certificates/dual_certificate.h"

namespace regrasp {

DualCertificate dual_certificate(const std::vector<const FacetedVolume*>& volumes,
                                 const std::vector<std::vector<Rational>>& multipliers) {
  DualCertificate c;
  for (std::size_t i = 0; i < volumes.size(); ++i) {
    Vec3q w{};
    for (std::size_t h = 0; h < volumes[i]->halfspaces.size(); ++h)
      if (sgn(multipliers[i][h]) != 0) w = w - multipliers[i][h] * volumes[i]->halfspaces[h].normal;
    c.w.push_back(w);
  }
  return c;
}

}  // namespace regrasp
