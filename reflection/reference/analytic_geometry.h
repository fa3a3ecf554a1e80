#pragma once
// An analytic sphere or ellipsoid reflector as an Embree user geometry: one
// primitive whose bounds, intersection and occlusion callbacks use the exact
// surface of reflection/shape/reflector_surface.h (double-precision roots).
#include <embree3/rtcore.h>

#include "reflection/shape/reflector_surface.h"

namespace spec::reference {

// A committed user geometry for `ellipsoid`, which must outlive the geometry.
// The hit's Ng is the outward surface normal; u = v = 0.
RTCGeometry newEllipsoidGeometry(RTCDevice device, const reflection::Ellipsoid* ellipsoid);

}  // namespace spec::reference
