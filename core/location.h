// Where a point lies with respect to a closed set: the three-valued answer of every membership predicate.
// `boundary` is exact: a point on a cone or strip, decided in rational arithmetic.
#pragma once

namespace regrasp {

enum class Location { outside, boundary, inside };

}  // namespace regrasp
